#include "init/soft_sipp.hpp"

#include <algorithm>

namespace lnslab {

SoftSipp::SoftSipp(const Instance& instance)
    : instance_(instance),
      first_at_vertex_(static_cast<std::size_t>(instance.grid().cell_count()), -1),
      vertex_stamp_(static_cast<std::size_t>(instance.grid().cell_count()), 0) {}

void SoftSipp::generate(int vertex, int span_last, int arrival, int collisions, int parent, int f) {
    ++stats_.generated;
    const auto v = static_cast<std::size_t>(vertex);
    if (vertex_stamp_[v] != stamp_) {
        vertex_stamp_[v] = stamp_;
        first_at_vertex_[v] = -1;
    }
    // Waiting inside a span is free, so (arrival, collisions) labels of one state form a Pareto
    // front: drop the new label if an old one is no worse in both, retire old ones it beats.
    // Keys never decrease along the search, so a closed label is never beaten.
    for (int n = first_at_vertex_[v]; n != -1; n = nodes_[static_cast<std::size_t>(n)].next_at_vertex) {
        Node& node = nodes_[static_cast<std::size_t>(n)];
        if (node.span_last != span_last || node.dominated) continue;
        if (node.arrival <= arrival && node.collisions <= collisions) return;
        if (!node.closed && node.arrival >= arrival && node.collisions >= collisions) node.dominated = true;
    }
    const auto id = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back({vertex, span_last, arrival, collisions, parent, first_at_vertex_[v], false, false, false});
    first_at_vertex_[v] = id;
    open_.push({collisions, f, arrival, id});
}

bool SoftSipp::plan(int agent, const CollisionTable& table, Path& path) {
    ++stats_.calls;
    timed_out_ = false;
    const int start = instance_.agent(agent).start;
    const int goal = instance_.agent(agent).goal;
    const DistanceRow h = instance_.distances_to_goal(agent);

    ++stamp_;
    if (stamp_ == 0) {  // wrapped: stale stamps could collide, so reset them
        std::fill(vertex_stamp_.begin(), vertex_stamp_.end(), 0);
        stamp_ = 1;
    }
    nodes_.clear();
    open_.clear();
    const OccupancySpan root = table.span_at(start, 0);
    generate(start, root.last, 0, root.occupants, -1, h[start]);

    while (!open_.empty()) {
        const OpenEntry entry = open_.pop();
        Node& node = nodes_[static_cast<std::size_t>(entry.node)];
        if (node.closed || node.dominated) continue;
        node.closed = true;
        if ((++stats_.expansions & 4095) == 0 && deadline_ != nullptr && deadline_->expired()) {
            timed_out_ = true;
            return false;
        }
        if (node.parks) {
            collisions_ = node.collisions;
            build_path(node.parent, path);
            return true;
        }
        const int u = node.vertex;
        const int arrival = node.arrival;
        const int collisions = node.collisions;
        const int span_last = node.span_last;
        if (u == goal) {
            // Parking here costs one collision per later arrival on the goal. With none this label
            // is the best way to finish: nothing left in the queue has fewer collisions or less f.
            const int future = table.arrivals_after(goal, arrival);
            if (future == 0) {
                collisions_ = collisions;
                build_path(entry.node, path);
                return true;
            }
            const auto id = static_cast<std::int32_t>(nodes_.size());
            nodes_.push_back({u, span_last, arrival, collisions + future, entry.node, -1, false, false, true});
            open_.push({collisions + future, arrival, arrival, id});
        }
        // Moves: leaving at any time from arrival to the span's end reaches each later span of a
        // neighbour at its start; only the last departure can meet a swap, since the swapping
        // agent's arrival ends this span.
        const int latest = span_last == kForever ? kForever : span_last + 1;
        const std::span<const std::int32_t> next = instance_.grid().neighbors(u);
        const std::span<const std::int32_t> next_index = instance_.grid().neighbor_free_indices(u);
        for (std::size_t k = 0; k < next.size(); ++k) {
            const int v = next[k];
            const int hv = h.at(v, next_index[k]);
            for (int t = arrival + 1; t <= latest;) {
                const OccupancySpan span = table.span_at(v, t);
                int cost = collisions + span.occupants;
                if (t == latest) cost += table.swap_count(u, v, t - 1);
                generate(v, span.last, t, cost, entry.node, t + hv);
                if (span.last == kForever) break;
                t = span.last + 1;
            }
        }
        // Wait into the next span of this vertex: only those who arrive then are new.
        if (span_last != kForever) {
            const OccupancySpan span = table.span_at(u, span_last + 1);
            generate(u, span.last, span_last + 1, collisions + span.arrivals, entry.node, span_last + 1 + h[u]);
        }
    }
    return false;  // unreachable goal
}

void SoftSipp::build_path(int goal_node, Path& path) const {
    const Node* node = &nodes_[static_cast<std::size_t>(goal_node)];
    path.assign(static_cast<std::size_t>(node->arrival) + 1, node->vertex);
    while (node->parent != -1) {
        const Node& parent = nodes_[static_cast<std::size_t>(node->parent)];
        for (int t = parent.arrival; t < node->arrival; ++t) path[static_cast<std::size_t>(t)] = parent.vertex;
        node = &parent;
    }
    trim_trailing_waits(path);
}

}  // namespace lnslab
