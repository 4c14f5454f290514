#include "search/focal_astar.hpp"

#include <algorithm>
#include <cmath>

namespace lnslab {
namespace {

constexpr std::size_t kInitialSlots = std::size_t{1} << 12;
constexpr int kDeadlineCheckInterval = 1024;

std::size_t slot_of(std::uint64_t key, std::size_t mask) {
    key ^= key >> 29;
    key *= 0xbf58476d1ce4e5b9ULL;
    key ^= key >> 32;
    return static_cast<std::size_t>(key) & mask;
}

// Conflicts of a step from `from` to `to` arriving at `t` with the paths in `others`: someone on
// `to` at `t`, and someone making the opposite move.
int step_conflicts(const PathTable& others, int from, int to, int t) {
    int conflicts = others.occupant(to, t) != kNoAgent ? 1 : 0;
    if (from != to) {
        const int other = others.occupant(to, t - 1);
        if (other != kNoAgent && others.occupant(from, t) == other) ++conflicts;
    }
    return conflicts;
}

int scaled_bound(double suboptimality, int f) {
    const double bound = std::floor(suboptimality * static_cast<double>(f));
    return bound >= static_cast<double>(kForever / 2) ? kForever / 2 : static_cast<int>(bound);
}

}  // namespace

FocalAStar::FocalAStar(const Instance& instance)
    : instance_(instance), keys_(kInitialSlots), values_(kInitialSlots), stamps_(kInitialSlots, 0) {}

std::int32_t FocalAStar::find(std::uint64_t key, std::size_t& slot) const {
    const std::size_t mask = keys_.size() - 1;
    for (std::size_t i = slot_of(key, mask);; i = (i + 1) & mask) {
        if (stamps_[i] != stamp_) {
            slot = i;
            return -1;
        }
        if (keys_[i] == key) {
            slot = i;
            return values_[i];
        }
    }
}

void FocalAStar::remember(std::size_t slot, std::uint64_t key, std::int32_t id) {
    keys_[slot] = key;
    values_[slot] = id;
    stamps_[slot] = stamp_;
    if (nodes_.size() * 2 <= keys_.size()) return;
    // Half full: twice the slots, every node of this call entered again.
    const std::size_t size = keys_.size() * 2;
    keys_.assign(size, 0);
    values_.assign(size, 0);
    stamps_.assign(size, 0);
    stamp_ = 1;
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
        const Node& node = nodes_[n];
        const std::uint64_t node_key = state_key(node.vertex, node.time, node.wait_at_goal);
        std::size_t free_slot = 0;
        find(node_key, free_slot);
        keys_[free_slot] = node_key;
        values_[free_slot] = static_cast<std::int32_t>(n);
        stamps_[free_slot] = stamp_;
    }
}

void FocalAStar::open(std::int32_t id) {
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    const int f = n.g + n.h;
    if (static_cast<std::size_t>(f) >= buckets_.size()) buckets_.resize(static_cast<std::size_t>(f) + 1);
    buckets_[static_cast<std::size_t>(f)].push_back(id);
    if (f <= focal_bound_) focal_.push({n.conflicts, f, n.h, id});
}

void FocalAStar::build_path(std::int32_t goal, Path& path) const {
    // By parent links, not by g: past the static time a node's g may have dropped after its
    // children were made, so a child's g can exceed its parent's by more than one. The chain is a
    // valid path all the same (everything is static there), no longer than the goal's g.
    path.clear();
    for (std::int32_t id = goal; id >= 0; id = nodes_[static_cast<std::size_t>(id)].parent) {
        path.push_back(nodes_[static_cast<std::size_t>(id)].vertex);
    }
    std::reverse(path.begin(), path.end());
}

bool FocalAStar::plan(const FocalRequest& request, Path& path, int& path_lower_bound) {
    ++stats_.calls;
    timed_out_ = false;
    const int agent = request.agent;
    const int start = instance_.agent(agent).start;
    const int goal = instance_.agent(agent).goal;
    const DistanceRow distance = instance_.distances_to_goal(agent);
    const AgentConstraints& constraints = request.constraints;
    const PathTable* fixed = request.fixed;
    const PathTable& others = request.others;
    const Grid& grid = instance_.grid();

    int holding = constraints.holding_time(goal);
    if (fixed != nullptr && holding != kForever) holding = std::max(holding, fixed->last_visit(goal) + 1);
    if (holding == kForever || constraints.vertex_blocked(start, 0)) return false;
    // After this time no constraint, fixed path or other path changes: states differ by vertex only.
    const int static_time = std::max({constraints.latest_time(), others.time_bound(),
                                      fixed != nullptr ? fixed->time_bound() : 0, holding}) + 1;
    const int lower_bound = std::max(holding, request.lower_bound);
    const int length_max = constraints.length_max();
    const int start_h = std::max(lower_bound, distance[start]);
    if (start_h >= kUnreachable || start_h > length_max) return false;

    if (++stamp_ == 0) {
        std::fill(stamps_.begin(), stamps_.end(), 0);
        stamp_ = 1;
    }
    nodes_.clear();
    focal_.clear();
    for (auto& bucket : buckets_) bucket.clear();
    nodes_.push_back({start, 0, 0, start_h, 0, -1, false, false});
    {
        const std::uint64_t key = state_key(start, 0, false);
        std::size_t slot = 0;
        find(key, slot);
        remember(slot, key, 0);
    }
    least_f_ = start_h;
    focal_bound_ = scaled_bound(request.suboptimality, start_h);
    open(0);

    std::int64_t expansions = 0;
    const auto live = [this](std::int32_t id, int f) {
        const Node& n = nodes_[static_cast<std::size_t>(id)];
        return !n.closed && n.g + n.h == f;
    };
    for (;;) {
        // The least f of the open list; widen focal when it grows.
        while (static_cast<std::size_t>(least_f_) < buckets_.size()) {
            auto& bucket = buckets_[static_cast<std::size_t>(least_f_)];
            while (!bucket.empty() && !live(bucket.back(), least_f_)) bucket.pop_back();
            if (!bucket.empty()) break;
            ++least_f_;
        }
        if (static_cast<std::size_t>(least_f_) >= buckets_.size()) break;
        const int bound = scaled_bound(request.suboptimality, least_f_);
        if (bound > focal_bound_) {
            const int last = std::min(bound, static_cast<int>(buckets_.size()) - 1);
            for (int f = focal_bound_ + 1; f <= last; ++f) {
                for (const std::int32_t id : buckets_[static_cast<std::size_t>(f)]) {
                    if (!live(id, f)) continue;
                    const Node& n = nodes_[static_cast<std::size_t>(id)];
                    focal_.push({n.conflicts, f, n.h, id});
                }
            }
            focal_bound_ = bound;
        }
        std::int32_t current = -1;
        while (!focal_.empty()) {
            const FocalEntry entry = focal_.pop();
            const Node& n = nodes_[static_cast<std::size_t>(entry.node)];
            if (!n.closed && n.conflicts == entry.conflicts && n.g + n.h == entry.f) {
                current = entry.node;
                break;
            }
        }
        if (current < 0) break;
        Node& chosen = nodes_[static_cast<std::size_t>(current)];
        chosen.closed = true;
        ++stats_.expansions;
        if (++expansions % kDeadlineCheckInterval == 0 && deadline_ != nullptr && deadline_->expired()) {
            timed_out_ = true;
            return false;
        }
        const Node curr = chosen;  // nodes_ may grow below
        if (curr.vertex == goal && !curr.wait_at_goal && curr.time >= holding) {
            build_path(current, path);
            path_lower_bound = least_f_;
            return true;
        }
        if (curr.g >= length_max) continue;
        const auto neighbors = grid.neighbors(curr.vertex);
        for (std::size_t k = 0; k <= neighbors.size(); ++k) {
            const int next = k < neighbors.size() ? neighbors[k] : curr.vertex;
            int next_time = curr.time + 1;
            if (next_time > static_time) {
                if (next == curr.vertex) continue;  // waiting changes nothing once all is static
                next_time = static_time;
            }
            if (constraints.vertex_blocked(next, next_time) || constraints.edge_blocked(curr.vertex, next, next_time)) {
                continue;
            }
            if (fixed != nullptr && fixed->move_blocked(curr.vertex, next, next_time - 1)) continue;
            const int g = curr.g + 1;
            const int h = std::max(lower_bound - g, distance[next]);
            if (h >= kUnreachable || g + h > length_max) continue;
            const int conflicts = curr.conflicts + step_conflicts(others, curr.vertex, next, next_time);
            const bool wait_at_goal = next == goal && curr.vertex == goal;
            const std::uint64_t key = state_key(next, next_time, wait_at_goal);
            std::size_t slot = 0;
            const std::int32_t known = find(key, slot);
            ++stats_.generated;
            if (known < 0) {
                const auto id = static_cast<std::int32_t>(nodes_.size());
                nodes_.push_back({next, next_time, g, h, conflicts, current, wait_at_goal, false});
                remember(slot, key, id);
                open(id);
                continue;
            }
            Node& old = nodes_[static_cast<std::size_t>(known)];
            const int old_f = old.g + old.h;
            if (old_f > g + h || (old_f == g + h && old.conflicts > conflicts)) {
                if (old.closed) ++stats_.reopened;
                old.g = g;
                old.h = h;
                old.conflicts = conflicts;
                old.parent = current;
                old.closed = false;
                open(known);
            }
        }
    }
    return false;
}

}  // namespace lnslab
