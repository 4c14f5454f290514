#pragma once
/// @file focal_astar.hpp
/// The low-level search of EECBS (Li, Ruml, Koenig 2021): a focal space-time A* for one agent
/// under its CBS constraints. Among the states whose f is within w times the least f of the open
/// list it expands the one with the fewest conflicts with the other agents' current paths, so the
/// path it returns costs at most w times its lower bound and collides little.

#include <cstdint>
#include <vector>

#include "lnslab/base/clock.hpp"
#include "lnslab/search/instance.hpp"
#include "lnslab/search/min_heap.hpp"
#include "lnslab/search/path.hpp"
#include "lnslab/search/path_table.hpp"
#include "lnslab/search/sipp.hpp"
#include "search/cbs_constraint.hpp"

namespace lnslab {

/// What one focal search is asked.
struct FocalRequest {
    int agent;                            ///< the instance's agent
    const AgentConstraints& constraints;  ///< its CBS constraints
    const PathTable* fixed;               ///< paths it must not collide with (null: none)
    const PathTable& others;              ///< the other agents' current paths, to collide with as little as possible
    int lower_bound;                      ///< a known lower bound on its cost (0: none)
    double suboptimality;                 ///< w >= 1
};

/// Focal space-time A*. Buffers persist across calls, so a call allocates nothing once they have
/// grown to the size the searches need.
class FocalAStar {
public:
    /// A planner for agents of `instance` (kept by reference).
    explicit FocalAStar(const Instance& instance);

    /// Plans the request's agent from its start at time 0 to its goal, where it stays. On success
    /// writes the trimmed path and its lower bound (the least f of the open list when the goal was
    /// chosen, at least `lower_bound`; the path costs at most `suboptimality` times it) and returns
    /// true. Returns false when no path satisfies the constraints or the deadline expired.
    bool plan(const FocalRequest& request, Path& path, int& path_lower_bound);

    /// Makes later plan() calls give up once `deadline` expires (checked every 1024 expansions).
    void set_deadline(const Deadline* deadline) { deadline_ = deadline; }
    /// True when the last plan() call stopped because the deadline expired.
    bool timed_out() const { return timed_out_; }
    /// Counters since construction.
    const PlannerStats& stats() const { return stats_; }

private:
    struct Node {
        std::int32_t vertex;
        std::int32_t time;  // frozen at the static time once nothing changes any more
        std::int32_t g;
        std::int32_t h;
        std::int32_t conflicts;
        std::int32_t parent;
        bool wait_at_goal;  // reached by waiting on the goal: not a goal state itself
        bool closed;
    };
    struct FocalEntry {
        std::int32_t conflicts;
        std::int32_t f;
        std::int32_t h;
        std::int32_t node;
    };
    // Fewest conflicts, then least f, then least h, then the newest node (deeper first).
    struct FocalOrder {
        bool operator()(const FocalEntry& a, const FocalEntry& b) const {
            if (a.conflicts != b.conflicts) return a.conflicts < b.conflicts;
            if (a.f != b.f) return a.f < b.f;
            if (a.h != b.h) return a.h < b.h;
            return a.node > b.node;
        }
    };

    // The node of state (vertex, time, wait_at_goal), or -1; `slot` receives its table slot.
    std::int32_t find(std::uint64_t key, std::size_t& slot) const;
    // Enters node `id` of state `key` at the free `slot` find() gave; grows the table when half full.
    void remember(std::size_t slot, std::uint64_t key, std::int32_t id);
    static std::uint64_t state_key(int vertex, int time, bool wait_at_goal) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(vertex)) << 33) |
               (static_cast<std::uint64_t>(static_cast<std::uint32_t>(time)) << 1) | (wait_at_goal ? 1u : 0u);
    }
    void open(std::int32_t node);
    void build_path(std::int32_t goal, Path& path) const;

    const Instance& instance_;
    std::vector<Node> nodes_;
    std::vector<std::vector<std::int32_t>> buckets_;  // open nodes by f (stale entries skipped)
    int least_f_ = 0;     // least f that may still have open nodes
    int focal_bound_ = 0; // open nodes with f <= this are in focal_
    MinHeap<FocalEntry, FocalOrder> focal_;
    // Open addressing from state keys to nodes; a slot belongs to this call when its stamp does.
    std::vector<std::uint64_t> keys_;
    std::vector<std::int32_t> values_;
    std::vector<std::uint32_t> stamps_;
    std::uint32_t stamp_ = 0;
    const Deadline* deadline_ = nullptr;
    bool timed_out_ = false;
    PlannerStats stats_;
};

}  // namespace lnslab
