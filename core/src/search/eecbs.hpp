#pragma once
/// @file eecbs.hpp
/// Explicit Estimation CBS (Li, Ruml, Koenig, AAAI 2021): bounded-suboptimal conflict-based
/// search. The high level is Explicit Estimation Search over three lists (CLEANUP by lower bound,
/// OPEN by an online-learned cost estimate, FOCAL by the number of conflicting pairs); the low
/// level is a focal A* (focal_astar.hpp). With bypassing and target reasoning, conflicts chosen
/// earliest first. The solution costs at most w times the optimum. It serves as an initial solver
/// (all agents, nothing fixed) and as a replan solver (a neighborhood against fixed paths).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "lnslab/base/clock.hpp"
#include "lnslab/base/rng.hpp"
#include "lnslab/base/status.hpp"
#include "lnslab/search/instance.hpp"
#include "lnslab/search/min_heap.hpp"
#include "lnslab/search/path.hpp"
#include "lnslab/search/path_table.hpp"
#include "search/cbs_constraint.hpp"
#include "search/focal_astar.hpp"

namespace lnslab {

/// Settings of one EECBS search.
struct EecbsOptions {
    double suboptimality = 5.0;        ///< w: the solution costs at most w times the optimum
    std::int64_t node_limit = 100000;  ///< high-level nodes generated before giving up
    /// Bytes the high-level tree may hold (paths, conflicts, nodes); reaching it ends the search.
    std::size_t memory_limit_bytes = std::size_t{256} << 20;
    bool bypass = true;            ///< adopt a child's paths when they remove conflicts at no extra cost
    bool target_reasoning = true;  ///< split conflicts at a parked agent's goal by path length
};

/// What the last search did.
struct EecbsStats {
    std::int64_t generated = 0;  ///< high-level nodes generated
    std::int64_t expanded = 0;   ///< high-level nodes expanded
    std::int64_t bypasses = 0;   ///< children's paths adopted by their parent
    std::int64_t lower_bound = 0;  ///< the proven lower bound on the sum of costs when it ended
    bool timed_out = false;
};

/// EECBS over a set of agents. Buffers persist across calls.
class Eecbs {
public:
    /// A search for agents of `instance` (kept by reference).
    explicit Eecbs(const Instance& instance);

    /// Plans `agents` (instance agents) so that no two collide and none collides with the paths in
    /// `fixed` (null: none), with a sum of costs of at most `cost_limit` (kForever-like values: no
    /// limit), before `deadline` (null: none). The root plans the agents in an order drawn from `rng`. On success
    /// `paths[k]` holds agents[k]'s trimmed path. Fails with a message on the time limit, the node
    /// limit, the memory limit, an exhausted search, or the cost limit.
    Status solve(std::span<const int> agents, const PathTable* fixed, std::int64_t cost_limit, Rng& rng,
                 const Deadline* deadline, const EecbsOptions& options, std::span<Path> paths);

    /// What the last solve() did.
    const EecbsStats& last_stats() const { return stats_; }
    /// Low-level counters since construction.
    const PlannerStats& planner_stats() const { return low_.stats(); }

private:
    enum class ConflictKind : std::uint8_t { kVertex, kEdge, kTarget };
    // The earliest conflict of two agents (local indices). kEdge: `a` moves from → vertex arriving
    // at `time`, `b` the other way. kTarget: `a` sits at its goal `vertex` from before `time`, when
    // `b` is there.
    struct Conflict {
        std::int32_t a;
        std::int32_t b;
        ConflictKind kind;
        std::int32_t from;
        std::int32_t vertex;
        std::int32_t time;
    };
    struct PathEntry {
        std::int32_t agent;        // local index
        std::int32_t path;         // into path_store_
        std::int32_t lower_bound;  // the low level's bound on its cost
    };
    struct Node {
        std::int32_t parent = -1;
        CbsConstraint constraint{};  // the one it adds (none at the root)
        std::vector<PathEntry> paths;  // those that differ from its parent's
        std::vector<Conflict> conflicts;  // one per colliding pair
        std::int64_t g = 0;    // sum of the paths' lower bounds
        std::int64_t soc = 0;  // sum of costs
        std::int64_t h = 0;    // admissible: path-max of the parent's f
        std::int64_t cost_to_go = 0;  // the learned inadmissible estimate: f^ = soc + cost_to_go
        bool selected = false;
        std::int32_t children[2] = {-1, -1};
        std::int64_t f() const { return g + h; }
        std::int64_t f_hat() const { return soc + cost_to_go; }
        std::int64_t d() const { return static_cast<std::int64_t>(conflicts.size()); }
    };
    struct ListEntry {
        std::int64_t first;
        std::int64_t second;
        std::int32_t node;
    };
    struct OlderFirst {  // CLEANUP (f, d) and OPEN (f^, d): ties to the older node
        bool operator()(const ListEntry& x, const ListEntry& y) const {
            if (x.first != y.first) return x.first < y.first;
            if (x.second != y.second) return x.second < y.second;
            return x.node < y.node;
        }
    };
    struct NewerFirst {  // FOCAL (d, f^): ties to the newer, deeper node
        bool operator()(const ListEntry& x, const ListEntry& y) const {
            if (x.first != y.first) return x.first < y.first;
            if (x.second != y.second) return x.second < y.second;
            return x.node > y.node;
        }
    };
    enum class Expansion { kExpanded, kSolved, kTimedOut };

    const Path& path_of(int agent) const { return path_store_[static_cast<std::size_t>(current_[static_cast<std::size_t>(agent)])]; }
    std::int32_t store_path(const Path& path);
    std::int32_t new_node();
    // A fresh stamp for agent_stamp_, so no mark of before reads as set.
    void next_agent_round();
    // Calls visit(v) once for every vertex `path` visits.
    template <class Visit>
    void for_each_distinct_vertex(const Path& path, Visit&& visit);
    void attach(int agent, std::int32_t path);
    void detach(int agent);
    void switch_to(std::int32_t node);
    bool plan_agent(int agent, std::int32_t node, const CbsConstraint* extra, Path& path, int& lower_bound);
    bool earliest_conflict(int a, int b, Conflict& out) const;
    void add_conflicts_of(int agent, std::vector<Conflict>& out, std::span<const std::int32_t> skip_stamps);
    void find_root_conflicts(Node& root);
    bool generate_child(std::int32_t parent, const CbsConstraint& constraint, std::int32_t child);
    void restore_parent_paths();
    void compute_quick_heuristics(Node& child, const Node& parent) const;
    void push(std::int32_t node);
    std::int32_t select(bool& from_cleanup);
    Expansion expand(std::int32_t node, bool allow_bypass);
    void adopt(std::int32_t node, std::int32_t child);
    void learn_errors(Node& parent);
    bool over_memory() const;
    // The time, node and memory limits: ok while none is reached.
    Status check_limits(const Deadline* deadline);

    const Instance& instance_;
    FocalAStar low_;
    AgentConstraints constraints_;
    PathTable others_;                               // every local agent's current path but the one planned
    std::vector<std::vector<std::int32_t>> visitors_;  // per vertex, local agents whose current path visits it
    std::vector<std::uint32_t> vertex_stamp_;
    std::uint32_t vertex_round_ = 0;
    std::vector<std::uint32_t> agent_stamp_;
    std::uint32_t agent_round_ = 0;

    // Per solve.
    std::span<const int> agents_;
    const PathTable* fixed_ = nullptr;
    EecbsOptions options_;
    std::vector<Path> path_store_;  // reused: path_count_ are live
    std::size_t path_count_ = 0;
    std::vector<Node> nodes_;       // reused: node_count_ are live
    std::size_t node_count_ = 0;
    std::size_t bytes_ = 0;
    std::vector<std::int32_t> current_;     // path of each local agent in the node switched to
    std::vector<std::int32_t> current_lb_;
    std::vector<std::int32_t> target_;      // scratch of switch_to
    std::vector<std::int32_t> target_lb_;
    std::vector<int> order_;                // the root's planning order (reused: a replan allocates nothing)
    std::vector<std::int32_t> replanned_;   // the child's replanned agents, with their parent's paths
    std::vector<std::int32_t> parent_path_;
    std::vector<std::int32_t> parent_lb_;
    Path scratch_;
    MinHeap<ListEntry, OlderFirst> cleanup_;
    MinHeap<ListEntry, OlderFirst> open_;
    MinHeap<ListEntry, NewerFirst> focal_;
    std::int64_t f_hat_min_ = -1;
    std::int64_t lower_bound_ = 0;
    double sum_distance_errors_ = 0.0;
    double sum_cost_errors_ = 0.0;
    std::int64_t error_count_ = 0;
    EecbsStats stats_;
};

}  // namespace lnslab
