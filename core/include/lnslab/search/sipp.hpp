#pragma once
/// @file sipp.hpp
/// Safe-interval path planning (Phillips & Likhachev 2011) for one agent against the paths in a
/// PathTable: the earliest arrival at the goal such that the agent can stay there forever.
/// Search states are (vertex, free span of that vertex); buffers are reused across calls.

#include <cstdint>
#include <vector>

#include "lnslab/base/clock.hpp"
#include "lnslab/search/instance.hpp"
#include "lnslab/search/path.hpp"
#include "lnslab/search/path_table.hpp"
#include "lnslab/search/sipp_open_list.hpp"

namespace lnslab {

/// Counters accumulated over all calls of one planner.
struct PlannerStats {
    std::int64_t calls = 0;
    std::int64_t expansions = 0;
    std::int64_t generated = 0;
    std::int64_t reopened = 0;  ///< expanded states reached again earlier (SIPP only)

    /// Adds another planner's counters.
    PlannerStats& operator+=(const PlannerStats& more) {
        calls += more.calls;
        expansions += more.expansions;
        generated += more.generated;
        reopened += more.reopened;
        return *this;
    }
};

/// Optimal single-agent planner over safe intervals.
class Sipp {
public:
    /// A planner for agents of `instance` (kept by reference; it must outlive the planner).
    explicit Sipp(const Instance& instance);

    /// Plans agent `agent` from its start at time 0 to its goal, avoiding vertex and swap
    /// conflicts with every path in `table` and arriving at the goal no earlier than the last
    /// time anyone else passes it. `table` must not hold this agent's own path. On success
    /// writes the trimmed path and returns true; returns false when no path of cost at most
    /// `cost_upper_bound` exists. It also returns false, sooner, once every state left has f above
    /// `give_up_above`: the search generates the same states for any `give_up_above`, so one that
    /// finds a path of cost at most `give_up_above` finds the same path without it.
    bool plan(int agent, const PathTable& table, int cost_upper_bound, Path& path, int give_up_above = kForever);

    /// Makes later plan() calls give up (return false) once `deadline` expires; null: never.
    /// The deadline is checked every few thousand expansions.
    void set_deadline(const Deadline* deadline) { deadline_ = deadline; }
    /// True when the last plan() call stopped because the deadline expired.
    bool timed_out() const { return timed_out_; }

    /// Counters since construction.
    const PlannerStats& stats() const { return stats_; }

private:
    struct Node {
        std::int32_t vertex;
        std::int32_t span_last;    // identifies the free span of `vertex` this state lies in
        std::int32_t span_ender;   // agent that occupies `vertex` right after the span
        std::int32_t arrival;
        std::int32_t parent;
        std::int32_t next_at_vertex;  // chain of states sharing a vertex
        bool closed;
    };
    bool holds_through(int v, int t, int latest) const;
    void generate(const FreeSpan& span, int vertex, int arrival, int parent, int f, int h);
    void build_path(int goal_node, Path& path) const;

    const Instance& instance_;
    std::vector<Node> nodes_;
    // The open list, in the order (f, h, arrival, node), least first: f; among equal f the state
    // nearer the goal (where f = t + h this is the later arrival, the usual depth-first tie
    // break), then the earlier arrival (which matters only where f is the goal's earliest finish:
    // it makes a span's first expansion use its earliest arrival, so reopening stays rare), then
    // the older node. f never decreases along a search (a successor arrives at least a step later
    // and the distance heuristic drops by at most one), which the list relies on.
    SippOpenList open_;
    // Per vertex, the first state of this search at it; `stamp` tells whether `first` is from
    // this search. One array, so a successor costs one cache miss here, not two.
    struct VertexStates {
        std::uint32_t stamp = 0;
        std::int32_t first = -1;
    };
    std::vector<VertexStates> at_vertex_;
    std::uint32_t stamp_ = 0;
    const Deadline* deadline_ = nullptr;
    bool timed_out_ = false;
    PlannerStats stats_;
};

}  // namespace lnslab
