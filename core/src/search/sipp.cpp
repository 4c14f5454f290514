#include "lnslab/search/sipp.hpp"

#include <algorithm>

namespace lnslab {
namespace {

// The latest arrival at a neighbour reachable from a span ending at `span_last`.
int latest_departure_arrival(int span_last) { return span_last == kForever ? kForever : span_last + 1; }

}  // namespace

Sipp::Sipp(const Instance& instance)
    : instance_(instance),
      at_vertex_(static_cast<std::size_t>(instance.grid().cell_count())) {}

// Inlined into plan(), its one hot caller: the call cost a fifth of each generated state.
[[gnu::always_inline]] inline void Sipp::generate(const FreeSpan& span, int vertex, int arrival, int parent, int f, int h) {
    ++stats_.generated;
    VertexStates& states = at_vertex_[static_cast<std::size_t>(vertex)];
    if (states.stamp != stamp_) {
        states.stamp = stamp_;
        states.first = -1;
    }
    for (int n = states.first; n != -1; n = nodes_[static_cast<std::size_t>(n)].next_at_vertex) {
        Node& node = nodes_[static_cast<std::size_t>(n)];
        if (node.span_last != span.last) continue;
        if (node.arrival <= arrival) return;
        // An earlier way into this span: re-queue it, reopening it if it was expanded already.
        // f = max(t + h, goal's last visit + 1) ties many states, and ties go to later arrivals,
        // so a span can be expanded before its earliest arrival is known.
        node.arrival = arrival;
        node.parent = parent;
        stats_.reopened += node.closed ? 1 : 0;
        node.closed = false;
        open_.push(f, h, arrival, n);
        return;
    }
    const auto id = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back({vertex, span.last, span.agent_after, arrival, parent, states.first, false});
    states.first = id;
    open_.push(f, h, arrival, id);
}

// True when a state of this search at `v` lies in the free span containing `t` (arrival <= t <=
// span_last; at most one does) and that span lasts through `latest`. Then the expansion could try
// only arrival t at v (or none, after a swap), which the state rejects, so v's spans need not be
// looked up (the slot is most of a successor's cache misses). Skipped neighbours are not counted
// in PlannerStats::generated.
inline bool Sipp::holds_through(int v, int t, int latest) const {
    const VertexStates& states = at_vertex_[static_cast<std::size_t>(v)];
    if (states.stamp != stamp_) return false;
    for (int n = states.first; n != -1; n = nodes_[static_cast<std::size_t>(n)].next_at_vertex) {
        const Node& node = nodes_[static_cast<std::size_t>(n)];
        if (node.arrival <= t && t <= node.span_last) return node.span_last >= latest;
    }
    return false;
}

bool Sipp::plan(int agent, const PathTable& table, int cost_upper_bound, Path& path, int give_up_above) {
    ++stats_.calls;
    timed_out_ = false;
    const int start = instance_.agent(agent).start;
    const int goal = instance_.agent(agent).goal;
    const DistanceRow h = instance_.distances_to_goal(agent);
    if (table.parked_from(goal) != kForever) return false;  // someone else stays on our goal
    FreeSpan span{};
    if (!table.next_free_span(start, 0, span) || span.first != 0) return false;
    // Nobody may pass the goal after we settle there: a lower bound on the arrival.
    const int earliest_finish = table.last_visit(goal) + 1;

    ++stamp_;
    if (stamp_ == 0) {  // wrapped: stale stamps could collide, so reset them
        std::fill(at_vertex_.begin(), at_vertex_.end(), VertexStates{});
        stamp_ = 1;
    }
    nodes_.clear();
    const int root_f = std::max(h[start], earliest_finish);
    if (root_f > std::min(cost_upper_bound, give_up_above)) return false;
    open_.reset(root_f);
    generate(span, start, 0, -1, root_f, h[start]);

    while (!open_.empty()) {
        int popped_arrival;
        int popped;
        open_.pop(popped_arrival, popped);
        if (open_.popped_f() > give_up_above) return false;
        Node& node = nodes_[static_cast<std::size_t>(popped)];
        if (node.closed || node.arrival != popped_arrival) continue;  // stale entry
        node.closed = true;
        if ((++stats_.expansions & 4095) == 0 && deadline_ != nullptr && deadline_->expired()) {
            timed_out_ = true;
            return false;
        }
        const int u = node.vertex;
        const int arrival = node.arrival;
        const int latest = latest_departure_arrival(node.span_last);
        const int ender = node.span_ender;
        if (u == goal && node.span_last == kForever) {
            build_path(popped, path);
            return true;
        }
        const std::span<const std::int32_t> next = instance_.grid().neighbors(u);
        const std::span<const std::int32_t> next_index = instance_.grid().neighbor_free_indices(u);
        for (std::size_t k = 0; k < next.size(); ++k) {
            const int v = next[k];
            const int hv = h.at(v, next_index[k]);
            if (arrival + 1 > latest || holds_through(v, arrival + 1, latest)) continue;
            if (!table.next_free_span(v, arrival + 1, span)) continue;
            while (span.first <= latest) {
                int at = span.first;
                // Arriving at `at` means leaving u at at-1; only a swap can still forbid it: the
                // agent on v at at-1 moving onto u at `at`, which ends u's span there.
                if (at == latest && ender != kNoAgent && span.agent_before == ender) ++at;
                if (at <= span.last && at <= latest) {
                    const int f = std::max(at + hv, earliest_finish);
                    if (f > cost_upper_bound) break;  // later spans of v arrive later still
                    generate(span, v, at, popped, f, hv);
                }
                if (span.last >= latest || !table.following_free_span(v, span)) break;
            }
        }
    }
    return false;
}

void Sipp::build_path(int goal_node, Path& path) const {
    const Node* node = &nodes_[static_cast<std::size_t>(goal_node)];
    path.assign(static_cast<std::size_t>(node->arrival) + 1, node->vertex);
    while (node->parent != -1) {
        const Node& parent = nodes_[static_cast<std::size_t>(node->parent)];
        for (int t = parent.arrival; t < node->arrival; ++t) path[static_cast<std::size_t>(t)] = parent.vertex;
        node = &parent;
    }
}

}  // namespace lnslab
