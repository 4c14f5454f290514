#include "learn/ranked_strategy.hpp"

#include <cassert>
#include <utility>

#include "lnslab/learn/ranking.hpp"

namespace lnslab {

OptionValues candidate_walk_values(const OptionReader& options) {
    OptionValues values;
    for (const OptionSpec& spec : kCandidateWalkOptions) {
        const Status set = values.set(spec, options.text(spec.name));
        assert(set.is_ok());  // the reader's row declares the same option
        (void)set;
    }
    return values;
}

RankedStrategy::RankedStrategy(CandidateProposer proposer, const Clock* clock, RankedLimits limits)
    : proposer_(std::move(proposer)), clock_(clock), limits_(limits) {}

bool RankedStrategy::select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) {
    (void)size;  // sizes come from the candidate source
    agents.clear();
    next_ = 0;
    order_.clear();
    prediction_seconds_ = 0.0;
    if (!failure_.is_ok()) return false;
    proposer_.propose(view, rng, candidates_);
    if (candidates_.empty()) return false;
    const double began = clock_ != nullptr ? clock_->now_seconds() : 0.0;
    scores_.resize(static_cast<std::size_t>(candidates_.size()));
    if (Status scored = score(view, candidates_, rng, scores_); !scored.is_ok()) {
        failure_ = std::move(scored);
        return false;
    }
    order_by_score(scores_, order_);
    if (static_cast<int>(order_.size()) > limits_.offered) order_.resize(static_cast<std::size_t>(limits_.offered));
    if (clock_ != nullptr) prediction_seconds_ = clock_->now_seconds() - began;
    offer(agents);
    return true;
}

bool RankedStrategy::next_candidate(std::vector<int>& agents) {
    if (next_ >= static_cast<int>(order_.size())) return false;
    offer(agents);
    return true;
}

void RankedStrategy::offer(std::vector<int>& agents) {
    const std::span<const int> chosen = candidates_.agents(order_[static_cast<std::size_t>(next_)]);
    agents.assign(chosen.begin(), chosen.end());
    ++next_;
}

std::span<const int> RankedStrategy::last_offered() const {
    if (next_ == 0) return {};
    return candidates_.agents(order_[static_cast<std::size_t>(next_ - 1)]);
}

std::string_view RankedStrategy::last_choice() const {
    if (next_ == 0) return "none";
    return candidates_.heuristic(order_[static_cast<std::size_t>(next_ - 1)]);
}

}  // namespace lnslab
