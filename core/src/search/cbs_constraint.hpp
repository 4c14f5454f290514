#pragma once
/// @file cbs_constraint.hpp
/// The constraints of conflict-based search, and one agent's set of them as its low-level search
/// reads them: vertex and edge constraints, the length constraints of target reasoning, and a
/// goal that another agent must keep free from a time on.

#include <cstdint>
#include <vector>

#include "lnslab/search/grid.hpp"
#include "lnslab/search/path_table.hpp"

namespace lnslab {

/// The kinds of constraint a high-level node adds.
enum class CbsConstraintKind : std::uint8_t {
    kVertex,        ///< `agent` is not at `vertex` at `time`
    kEdge,          ///< `agent` does not move from `from` to `vertex` arriving at `time`
    kLengthAtMost,  ///< `agent` parks at its goal `vertex` by `time`; nobody else is there from `time` on
    kLengthAbove,   ///< `agent`'s path costs more than `time`
};

/// One constraint of a high-level node.
struct CbsConstraint {
    std::int32_t agent;
    CbsConstraintKind kind;
    std::int32_t from;  ///< the edge's tail (kEdge only)
    std::int32_t vertex;
    std::int32_t time;
};

/// The constraints on one agent, gathered from a high-level node and its ancestors, in the form
/// a space-time search asks them: is (v, t) allowed, is the move u → v arriving at t allowed,
/// how long may the path be. Vertices without constraints answer from one stamped array.
class AgentConstraints {
public:
    /// An empty set for a grid of `cell_count` cells.
    explicit AgentConstraints(int cell_count = 0) : marked_(static_cast<std::size_t>(cell_count), 0) {}

    /// Empties the set (O(1): a new stamp).
    void clear();
    /// Adds `constraint` as it bears on `agent`: its own constraints as they are, another agent's
    /// kLengthAtMost as "`vertex` is blocked from `time` on"; others' constraints do not bear on it.
    void add(const CbsConstraint& constraint, int agent);

    /// True when the agent may not be at `v` at time `t`.
    bool vertex_blocked(int v, int t) const {
        return marked_[static_cast<std::size_t>(v)] == stamp_ && find_vertex(v, t);
    }
    /// True when the agent may not move from `u` to `v` arriving at time `t`.
    bool edge_blocked(int u, int v, int t) const {
        return marked_[static_cast<std::size_t>(v)] == stamp_ && find_edge(u, v, t);
    }
    /// The earliest time from which the agent may stay at `goal` forever, given no other limit.
    int holding_time(int goal) const;

    /// The path's least cost (kLengthAbove constraints raise it).
    int length_min() const { return length_min_; }
    /// The path's greatest cost (kLengthAtMost constraints lower it).
    int length_max() const { return length_max_; }
    /// The latest time any constraint names (0 when none).
    int latest_time() const { return latest_time_; }

private:
    struct Entry {
        std::int32_t vertex;
        std::int32_t from;  // kNoVertex for a vertex constraint
        std::int32_t time;
        bool from_time_on;  // blocks `vertex` at every time >= `time`
    };
    bool find_vertex(int v, int t) const;
    bool find_edge(int u, int v, int t) const;

    std::vector<std::uint32_t> marked_;  // == stamp_: the vertex has entries
    std::uint32_t stamp_ = 1;
    std::vector<Entry> entries_;
    int length_min_ = 0;
    int length_max_ = kForever;
    int latest_time_ = 0;
};

}  // namespace lnslab
