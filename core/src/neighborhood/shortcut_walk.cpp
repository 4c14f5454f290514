#include "neighborhood/shortcut_walk.hpp"

namespace lnslab {

WalkConflicts walk_conflicts(const OptionReader& options) {
    return options.text("walk-conflicts") == "vertex-edge" ? WalkConflicts::kVertexEdge : WalkConflicts::kAll;
}

void walk_and_collect(const SearchView& view, int agent, int start_time, int cost_bound, int size,
                      WalkConflicts conflicts, Rng& rng, AgentSet& collected) {
    const Grid& grid = view.instance.grid();
    const DistanceRow h = view.instance.distances_to_goal(agent);
    const Path& path = view.solution[static_cast<std::size_t>(agent)];
    int here = path[static_cast<std::size_t>(start_time)];
    for (int t = start_time; t < cost_bound; ++t) {
        int candidates[5];
        int count = 0;
        for (const int v : grid.neighbors(here)) candidates[count++] = v;
        candidates[count++] = here;
        int next = kNoVertex;
        while (count > 0) {
            const int pick = static_cast<int>(rng.below(static_cast<std::uint32_t>(count)));
            if (t + 1 + h[candidates[pick]] < cost_bound) {
                next = candidates[pick];
                break;
            }
            candidates[pick] = candidates[--count];  // drop it and draw again
        }
        if (next == kNoVertex) return;
        // Whoever this move would collide with: at `next` at t+1 (moving or parked), or swapping.
        const int other = conflicts == WalkConflicts::kAll ? view.table.occupant(next, t + 1) : view.table.visitor(next, t + 1);
        if (other != kNoAgent) collected.insert(other);
        if (next != here) {
            const int mover = view.table.occupant(next, t);
            if (mover != kNoAgent && view.table.occupant(here, t + 1) == mover) collected.insert(mover);
        }
        here = next;
        if (collected.size() >= size) return;
    }
}

void collect_by_walks(const SearchView& view, int start, int size, WalkConflicts conflicts, Rng& rng,
                      AgentSet& collected) {
    collected.clear();
    collected.insert(start);
    int agent = start;
    for (int walk = 0; walk < kWalksPerNeighborhood && collected.size() < size; ++walk) {
        const Path& path = view.solution[static_cast<std::size_t>(agent)];
        const int cost = static_cast<int>(path.size()) - 1;
        const int t = static_cast<int>(rng.below(static_cast<std::uint32_t>(path.size())));
        walk_and_collect(view, agent, t, cost, size, conflicts, rng, collected);
        const std::span<const int> members = collected.members();
        agent = members[rng.below(static_cast<std::uint32_t>(members.size()))];
    }
}

bool neighborhood_by_walks(const SearchView& view, int start, int size, WalkConflicts conflicts, Rng& rng,
                           AgentSet& collected, std::vector<int>& agents) {
    collect_by_walks(view, start, size, conflicts, rng, collected);
    agents.clear();
    if (collected.size() < 2) return false;
    agents.assign(collected.members().begin(), collected.members().end());
    return true;
}

}  // namespace lnslab
