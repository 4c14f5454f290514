#include "neighborhood/tackle.hpp"

#include <algorithm>

#include "base/distributions.hpp"
#include "neighborhood/shortcut_walk.hpp"

namespace lnslab {

TackleStrategy::TackleStrategy(const StrategyContext& context)
    : k_(static_cast<int>(context.options.integer("top-k"))),
      conflicts_(walk_conflicts(context.options)),
      alpha_(static_cast<std::size_t>(k_) * static_cast<std::size_t>(k_), 1.0),
      beta_(alpha_.size(), 1.0),
      collected_(context.instance.agent_count()) {
    for (int rank = 1; rank <= k_; ++rank) names_.push_back("rank " + std::to_string(rank));
    names_.push_back("outside top " + std::to_string(k_));
    choices_.assign(names_.size(), 0);
    top_.reserve(static_cast<std::size_t>(context.instance.agent_count()));
    previous_top_.reserve(static_cast<std::size_t>(k_));
}

bool TackleStrategy::select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) {
    agents.clear();
    start_ = -1;
    intended_rank_ = -1;
    if (view.version != sampled_version_) {  // the delays are those of the last selection otherwise
        sampler_.rebuild(view.delays);
        top_delayed_agents(view.delays, k_, top_);
        sampled_version_ = view.version;
    }
    if (sampler_.total() <= 0) return false;  // no agent is delayed
    const int intent = sampler_.draw(rng);
    if (top_ != previous_top_) {  // ranked list changed, as published: re-rankings count
        std::fill(alpha_.begin(), alpha_.end(), 1.0);
        std::fill(beta_.begin(), beta_.end(), 1.0);
        previous_top_ = top_;
        ++resets_;
    }
    const auto found = std::find(top_.begin(), top_.end(), intent);
    if (found == top_.end()) {
        start_ = intent;  // observational: nothing to learn from
        last_arm_ = k_;
    } else {
        intended_rank_ = static_cast<int>(found - top_.begin());
        double best = -1.0;
        for (int rank = 0; rank < static_cast<int>(top_.size()); ++rank) {
            const std::size_t c = cell(intended_rank_, rank);
            const double draw = sample_beta(rng, alpha_[c], beta_[c]);
            if (draw > best) {  // the first maximum wins
                best = draw;
                used_rank_ = rank;
            }
        }
        start_ = top_[static_cast<std::size_t>(used_rank_)];
        last_arm_ = used_rank_;
    }
    ++choices_[static_cast<std::size_t>(last_arm_)];
    return neighborhood_by_walks(view, start_, size, conflicts_, rng, collected_, agents);
}

void TackleStrategy::observe(const NeighborhoodOutcome& outcome) {
    if (intended_rank_ < 0) return;
    const std::size_t c = cell(intended_rank_, used_rank_);
    (outcome.improvement > 0 ? alpha_ : beta_)[c] += 1.0;
}

}  // namespace lnslab
