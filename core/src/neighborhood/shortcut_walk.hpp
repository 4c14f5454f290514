#pragma once
/// @file shortcut_walk.hpp
/// The random walk shared by RandomWalk and RandomWalkProb (Li et al. 2021; the paper's
/// Algorithm 1, `random_walk`): from a point of an agent's path, walk randomly but only to
/// vertices from which a path shorter than the agent's current one is still possible, and collect
/// every agent the walk collides with.

#include "lnslab/base/options.hpp"
#include "lnslab/neighborhood/agent_set.hpp"
#include "lnslab/neighborhood/strategy.hpp"

namespace lnslab {

/// Which collisions of a walk add agents to the neighborhood.
enum class WalkConflicts {
    kAll,          ///< vertex, swap and target: also agents sitting at their goals (lnslab)
    kVertexEdge,   ///< vertex and swap only, as the published getConflictingAgents
};

/// The names walk-conflicts accepts, in WalkConflicts order.
inline constexpr std::string_view kWalkConflictsNames[] = {"all", "vertex-edge"};

/// The option every walking strategy reads.
inline constexpr OptionSpec kWalkConflictsOption{
    "walk-conflicts", OptionType::kChoice, "all",
    "Walks: collect agents the walk meets anywhere (all) or only where the published code looks (vertex-edge: "
    "not agents already sitting at their goals)",
    0.0, 0.0, false, false, kWalkConflictsNames};

/// The mode walk-conflicts selects in `options`.
WalkConflicts walk_conflicts(const OptionReader& options);

/// Walks as `agent` from (path[start_time], start_time): at each step t it draws the next vertex
/// uniformly among the neighbours and the current vertex, accepting v only if
/// t + 1 + d(v, goal) < `cost_bound` and redrawing otherwise. Agents occupying the vertex at
/// t + 1 (with kAll also one parked there for good) or swapping with the move join `collected`. Stops when no
/// vertex is acceptable, at t = cost_bound, or once `collected` holds `size` agents (a single
/// step may add two, so it can end with size + 1).
void walk_and_collect(const SearchView& view, int agent, int start_time, int cost_bound, int size,
                      WalkConflicts conflicts, Rng& rng, AgentSet& collected);

/// Walk rounds per neighborhood, as in the published code.
inline constexpr int kWalksPerNeighborhood = 10;

/// RandomWalk's neighborhood around `start` (Li et al. 2021, the published agent-id bug fixed):
/// `collected` is cleared to {start}; then up to kWalksPerNeighborhood walks while it holds fewer
/// than `size` agents, the first from `start`, each later one from a uniformly random member
/// collected so far, each from a uniformly random time of that member's path.
void collect_by_walks(const SearchView& view, int start, int size, WalkConflicts conflicts, Rng& rng,
                      AgentSet& collected);

/// collect_by_walks(), then the neighborhood into `agents`: true when it holds at least 2 agents
/// (the published rule), else false with `agents` empty.
bool neighborhood_by_walks(const SearchView& view, int start, int size, WalkConflicts conflicts, Rng& rng,
                           AgentSet& collected, std::vector<int>& agents);

}  // namespace lnslab
