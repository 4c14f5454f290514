#include "neighborhood/address.hpp"

#include "base/distributions.hpp"
#include "neighborhood/shortcut_walk.hpp"

namespace lnslab {

AddressStrategy::AddressStrategy(const StrategyContext& context)
    : k_(static_cast<int>(context.options.integer("top-k"))),
      conflicts_(walk_conflicts(context.options)),
      alpha_(static_cast<std::size_t>(context.instance.agent_count()), 1.0),
      beta_(static_cast<std::size_t>(context.instance.agent_count()), 1.0),
      collected_(context.instance.agent_count()) {
    for (int rank = 1; rank <= k_; ++rank) names_.push_back("rank " + std::to_string(rank));
    choices_.assign(names_.size(), 0);
    top_.reserve(static_cast<std::size_t>(context.instance.agent_count()));
}

bool AddressStrategy::select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) {
    agents.clear();
    start_ = -1;
    last_rank_ = -1;
    if (view.version != ranked_version_) {  // the delays are those of the last selection otherwise
        top_delayed_agents(view.delays, k_, top_);
        ranked_version_ = view.version;
    }
    if (top_.empty()) return false;  // no agent is delayed
    double best = -1.0;
    for (int rank = 0; rank < static_cast<int>(top_.size()); ++rank) {
        const auto agent = static_cast<std::size_t>(top_[static_cast<std::size_t>(rank)]);
        const double draw = sample_beta(rng, alpha_[agent], beta_[agent]);
        if (draw > best) {  // the first maximum wins
            best = draw;
            last_rank_ = rank;
        }
    }
    start_ = top_[static_cast<std::size_t>(last_rank_)];
    ++choices_[static_cast<std::size_t>(last_rank_)];
    return neighborhood_by_walks(view, start_, size, conflicts_, rng, collected_, agents);
}

void AddressStrategy::observe(const NeighborhoodOutcome& outcome) {
    if (start_ < 0) return;
    (outcome.improvement > 0 ? alpha_ : beta_)[static_cast<std::size_t>(start_)] += 1.0;
}

}  // namespace lnslab
