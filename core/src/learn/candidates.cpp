#include "lnslab/learn/candidates.hpp"

#include <algorithm>

#include "lnslab/neighborhood/strategy_registry.hpp"

namespace lnslab {

namespace {

constexpr int kMaxCandidateSize = 1000000;
// The reference's bound on base-strategy calls per state, as a multiple of the candidates wanted.
constexpr int kTriesPerCandidate = 3;

}  // namespace

void CandidateSet::clear() {
    agents_.clear();
    offsets_.resize(1);
    heuristics_.clear();
}

bool CandidateSet::add(std::span<const int> sorted_agents, std::string_view heuristic) {
    for (int k = 0; k < size(); ++k) {
        const std::span<const int> other = agents(k);
        if (std::equal(other.begin(), other.end(), sorted_agents.begin(), sorted_agents.end())) return false;
    }
    agents_.insert(agents_.end(), sorted_agents.begin(), sorted_agents.end());
    offsets_.push_back(static_cast<int>(agents_.size()));
    heuristics_.push_back(heuristic);
    return true;
}

Result<CandidateProposer> CandidateProposer::create(const Instance& instance, CandidateSource source,
                                                    const OptionValues& base_options) {
    if (source.strategies.empty()) return Status::error("candidates need at least one base strategy");
    if (source.min_size < 1 || source.max_size > kMaxCandidateSize || source.min_size > source.max_size) {
        return Status::error("candidate sizes must satisfy 1 <= min <= max <= 1000000, got " +
                             std::to_string(source.min_size) + ".." + std::to_string(source.max_size));
    }
    if (source.count < 1) return Status::error("the number of candidates must be at least 1");
    std::vector<std::unique_ptr<NeighborhoodStrategy>> strategies;
    for (const std::string& name : source.strategies) {
        const StrategyEntry* entry = find_strategy(name);
        if (entry != nullptr && entry->learned) {
            return Status::error("base strategy '" + name + "' is itself learned; candidates come from rule-based ones");
        }
        Result<std::unique_ptr<NeighborhoodStrategy>> made = make_strategy(name, instance, base_options);
        if (!made.is_ok()) return Status::error("base strategy: " + made.message());
        strategies.push_back(std::move(made).value());
    }
    return CandidateProposer(std::move(source), std::move(strategies));
}

CandidateProposer::CandidateProposer(CandidateSource source, std::vector<std::unique_ptr<NeighborhoodStrategy>> strategies)
    : source_(std::move(source)), strategies_(std::move(strategies)) {}

void CandidateProposer::propose(const SearchView& view, Rng& rng, CandidateSet& out) {
    out.clear();
    const int tries = kTriesPerCandidate * source_.count;
    for (int t = 0; t < tries && out.size() < source_.count; ++t) {
        NeighborhoodStrategy& strategy =
            strategies_.size() == 1 ? *strategies_.front()
                                    : *strategies_[rng.below(static_cast<std::uint32_t>(strategies_.size()))];
        const int size = source_.min_size == source_.max_size ? source_.min_size
                                                              : rng.between(source_.min_size, source_.max_size);
        if (!strategy.select(view, size, rng, scratch_) || scratch_.empty()) continue;
        std::sort(scratch_.begin(), scratch_.end());
        out.add(scratch_, strategy.last_choice());
    }
}

}  // namespace lnslab
