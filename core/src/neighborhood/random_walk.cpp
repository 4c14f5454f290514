#include "neighborhood/random_walk.hpp"

#include "neighborhood/shortcut_walk.hpp"

namespace lnslab {

RandomWalkStrategy::RandomWalkStrategy(const Instance& instance, WalkConflicts conflicts)
    : conflicts_(conflicts), tabu_(static_cast<std::size_t>(instance.agent_count()), 0), collected_(instance.agent_count()) {}

RandomWalkStrategy::RandomWalkStrategy(const StrategyContext& context)
    : RandomWalkStrategy(context.instance, walk_conflicts(context.options)) {}

int RandomWalkStrategy::most_delayed_untried(const SearchView& view) const {
    int best = -1;
    int best_delay = 0;
    for (int i = 0; i < static_cast<int>(view.delays.size()); ++i) {
        if (!tabu_[static_cast<std::size_t>(i)] && view.delays[static_cast<std::size_t>(i)] > best_delay) {
            best = i;
            best_delay = view.delays[static_cast<std::size_t>(i)];
        }
    }
    return best;
}

bool RandomWalkStrategy::select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) {
    agents.clear();
    last_start_ = -1;
    int start = most_delayed_untried(view);
    if (start < 0) {
        // Every delayed agent has been tried (or none is delayed): start over.
        std::fill(tabu_.begin(), tabu_.end(), 0);
        start = most_delayed_untried(view);
        if (start < 0) return false;  // no agent is delayed: nothing to improve
    }
    last_start_ = start;
    tabu_[static_cast<std::size_t>(start)] = 1;
    if (most_delayed_untried(view) < 0) std::fill(tabu_.begin(), tabu_.end(), 0);

    return neighborhood_by_walks(view, start, size, conflicts_, rng, collected_, agents);
}

}  // namespace lnslab
