#include "learn/diversity_filter.hpp"

#include <limits>

namespace lnslab {

DiversityFilter::DiversityFilter(int agents, NnsDiversity mode)
    : mode_(mode), counts_(static_cast<std::size_t>(agents), 0) {}

void DiversityFilter::apply(const CandidateSet& candidates, Rng& rng, std::span<double> scores) {
    if (candidates.empty() || mode_ == NnsDiversity::kNone) return;
    sums_.resize(static_cast<std::size_t>(candidates.size()));
    for (int k = 0; k < candidates.size(); ++k) {
        std::int64_t sum = 0;
        for (const int a : candidates.agents(k)) sum += counts_[static_cast<std::size_t>(a)];
        sums_[static_cast<std::size_t>(k)] = sum;
    }
    const std::int64_t threshold = sums_[rng.below(static_cast<std::uint32_t>(candidates.size()))];
    for (std::size_t k = 0; k < sums_.size(); ++k) {
        const bool kept = mode_ == NnsDiversity::kAtMost ? sums_[k] <= threshold : sums_[k] < threshold;
        if (!kept) scores[k] = -std::numeric_limits<double>::infinity();
    }
}

void DiversityFilter::accept(std::span<const int> agents) {
    for (const int a : agents) ++counts_[static_cast<std::size_t>(a)];
}

}  // namespace lnslab
