#include "search/eecbs.hpp"

#include <algorithm>
#include <numeric>
#include <string>

namespace lnslab {
namespace {

std::int64_t scaled(double w, std::int64_t value) { return static_cast<std::int64_t>(w * static_cast<double>(value)); }

bool visits_from(const Path& path, int vertex, int time) {
    for (std::size_t t = static_cast<std::size_t>(std::max(time, 0)); t < path.size(); ++t) {
        if (path[t] == vertex) return true;
    }
    return false;
}

}  // namespace

Eecbs::Eecbs(const Instance& instance)
    : instance_(instance),
      low_(instance),
      constraints_(instance.grid().cell_count()),
      others_(instance.grid().cell_count()),
      visitors_(static_cast<std::size_t>(instance.grid().cell_count())),
      vertex_stamp_(static_cast<std::size_t>(instance.grid().cell_count()), 0) {}

std::int32_t Eecbs::store_path(const Path& path) {
    if (path_count_ == path_store_.size()) path_store_.emplace_back();
    Path& slot = path_store_[path_count_];
    slot.assign(path.begin(), path.end());
    bytes_ += path.size() * sizeof(std::int32_t) + sizeof(Path);
    return static_cast<std::int32_t>(path_count_++);
}

std::int32_t Eecbs::new_node() {
    if (node_count_ == nodes_.size()) nodes_.emplace_back();
    Node& n = nodes_[node_count_];
    n.parent = -1;
    n.constraint = {};
    n.paths.clear();
    n.conflicts.clear();
    n.g = n.soc = n.h = n.cost_to_go = 0;
    n.selected = false;
    n.children[0] = n.children[1] = -1;
    bytes_ += sizeof(Node);
    return static_cast<std::int32_t>(node_count_++);
}

void Eecbs::next_agent_round() {
    if (++agent_round_ == 0) {  // the stamp wrapped: old marks could read as current
        std::fill(agent_stamp_.begin(), agent_stamp_.end(), 0);
        agent_round_ = 1;
    }
}

template <class Visit>
void Eecbs::for_each_distinct_vertex(const Path& path, Visit&& visit) {
    if (++vertex_round_ == 0) {  // the stamp wrapped: old marks could read as current
        std::fill(vertex_stamp_.begin(), vertex_stamp_.end(), 0);
        vertex_round_ = 1;
    }
    for (const std::int32_t v : path) {
        if (vertex_stamp_[static_cast<std::size_t>(v)] == vertex_round_) continue;
        vertex_stamp_[static_cast<std::size_t>(v)] = vertex_round_;
        visit(v);
    }
}

void Eecbs::attach(int agent, std::int32_t path_id) {
    current_[static_cast<std::size_t>(agent)] = path_id;
    const Path& path = path_store_[static_cast<std::size_t>(path_id)];
    others_.insert(agent, path);
    for_each_distinct_vertex(path, [&](std::int32_t v) { visitors_[static_cast<std::size_t>(v)].push_back(agent); });
}

void Eecbs::detach(int agent) {
    const std::int32_t path_id = current_[static_cast<std::size_t>(agent)];
    if (path_id < 0) return;
    const Path& path = path_store_[static_cast<std::size_t>(path_id)];
    others_.remove(agent, path);
    for_each_distinct_vertex(path, [&](std::int32_t v) {
        auto& list = visitors_[static_cast<std::size_t>(v)];
        list.erase(std::find(list.begin(), list.end(), agent));
    });
    current_[static_cast<std::size_t>(agent)] = -1;
}

void Eecbs::switch_to(std::int32_t node) {
    std::fill(target_.begin(), target_.end(), -1);
    std::size_t missing = target_.size();
    for (std::int32_t n = node; n >= 0 && missing > 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
        for (const PathEntry& e : nodes_[static_cast<std::size_t>(n)].paths) {
            auto& t = target_[static_cast<std::size_t>(e.agent)];
            if (t >= 0) continue;
            t = e.path;
            target_lb_[static_cast<std::size_t>(e.agent)] = e.lower_bound;
            --missing;
        }
    }
    for (std::size_t a = 0; a < target_.size(); ++a) {
        current_lb_[a] = target_lb_[a];
        if (target_[a] == current_[a]) continue;
        detach(static_cast<int>(a));
        attach(static_cast<int>(a), target_[a]);
    }
}

bool Eecbs::plan_agent(int agent, std::int32_t node, const CbsConstraint* extra, Path& path, int& lower_bound) {
    constraints_.clear();
    if (extra != nullptr) constraints_.add(*extra, agent);
    for (std::int32_t n = node; n > 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
        constraints_.add(nodes_[static_cast<std::size_t>(n)].constraint, agent);
    }
    const FocalRequest request{agents_[static_cast<std::size_t>(agent)], constraints_, fixed_, others_,
                               current_lb_[static_cast<std::size_t>(agent)], options_.suboptimality};
    return low_.plan(request, path, lower_bound);
}

bool Eecbs::earliest_conflict(int a, int b, Conflict& out) const {
    const Path& pa = path_of(a);
    const Path& pb = path_of(b);
    const int ta = static_cast<int>(pa.size()) - 1;
    const int tb = static_cast<int>(pb.size()) - 1;
    const int shorter = std::min(ta, tb);
    for (int t = 0; t <= shorter; ++t) {
        const auto i = static_cast<std::size_t>(t);
        if (pa[i] == pb[i]) {
            if (options_.target_reasoning && t == ta) {
                out = {a, b, ConflictKind::kTarget, kNoVertex, pa[i], t};
            } else if (options_.target_reasoning && t == tb) {
                out = {b, a, ConflictKind::kTarget, kNoVertex, pa[i], t};
            } else {
                out = {a, b, ConflictKind::kVertex, kNoVertex, pa[i], t};
            }
            return true;
        }
        if (t < shorter && pa[i] == pb[i + 1] && pa[i + 1] == pb[i]) {
            out = {a, b, ConflictKind::kEdge, pa[i], pa[i + 1], t + 1};
            return true;
        }
    }
    if (ta == tb) return false;
    const int parked = ta < tb ? a : b;
    const Path& moving = ta < tb ? pb : pa;
    const int goal = ta < tb ? pa.back() : pb.back();
    for (int t = shorter + 1; t < static_cast<int>(moving.size()); ++t) {
        if (moving[static_cast<std::size_t>(t)] != goal) continue;
        out = {parked, parked == a ? b : a, options_.target_reasoning ? ConflictKind::kTarget : ConflictKind::kVertex,
               kNoVertex, goal, t};
        return true;
    }
    return false;
}

void Eecbs::add_conflicts_of(int agent, std::vector<Conflict>& out, std::span<const std::int32_t> skip) {
    // Only agents whose paths share a vertex with this one can collide with it (a swap shares two).
    next_agent_round();
    agent_stamp_[static_cast<std::size_t>(agent)] = agent_round_;
    for (const std::int32_t s : skip) agent_stamp_[static_cast<std::size_t>(s)] = agent_round_;
    for (const std::int32_t v : path_of(agent)) {
        for (const std::int32_t other : visitors_[static_cast<std::size_t>(v)]) {
            if (agent_stamp_[static_cast<std::size_t>(other)] == agent_round_) continue;
            agent_stamp_[static_cast<std::size_t>(other)] = agent_round_;
            Conflict conflict{};
            if (earliest_conflict(agent, other, conflict)) out.push_back(conflict);
        }
    }
}

void Eecbs::find_root_conflicts(Node& root) {
    // Each pair once: agent a checks the agents after it.
    std::vector<std::int32_t>& earlier = replanned_;
    earlier.clear();
    for (int a = 0; a < static_cast<int>(agents_.size()); ++a) {
        add_conflicts_of(a, root.conflicts, earlier);
        earlier.push_back(a);
    }
    earlier.clear();
}

bool Eecbs::generate_child(std::int32_t parent, const CbsConstraint& constraint, std::int32_t child_id) {
    replanned_.clear();
    if (constraint.kind == CbsConstraintKind::kLengthAtMost) {
        for (int b = 0; b < static_cast<int>(agents_.size()); ++b) {
            if (b != constraint.agent && visits_from(path_of(b), constraint.vertex, constraint.time)) replanned_.push_back(b);
        }
    } else {
        replanned_.push_back(constraint.agent);
    }
    parent_path_.clear();
    parent_lb_.clear();
    {
        Node& child = nodes_[static_cast<std::size_t>(child_id)];
        const Node& p = nodes_[static_cast<std::size_t>(parent)];
        child.parent = parent;
        child.constraint = constraint;
        child.g = p.g;
        child.soc = p.soc;
    }
    for (const std::int32_t agent : replanned_) {
        const auto a = static_cast<std::size_t>(agent);
        const int old_cost = path_cost(path_of(agent));
        parent_path_.push_back(current_[a]);
        parent_lb_.push_back(current_lb_[a]);
        detach(agent);
        int lower_bound = 0;
        const bool found = plan_agent(agent, parent, &constraint, scratch_, lower_bound);
        if (!found) {
            stats_.timed_out = stats_.timed_out || low_.timed_out();  // not infeasible: out of time
            attach(agent, parent_path_.back());
            restore_parent_paths();
            return false;
        }
        const std::int32_t id = store_path(scratch_);
        attach(agent, id);
        Node& child = nodes_[static_cast<std::size_t>(child_id)];
        child.paths.push_back({agent, id, lower_bound});
        child.g += lower_bound - current_lb_[a];
        child.soc += path_cost(scratch_) - old_cost;
        current_lb_[a] = lower_bound;
    }
    Node& child = nodes_[static_cast<std::size_t>(child_id)];
    const Node& p = nodes_[static_cast<std::size_t>(parent)];
    next_agent_round();
    for (const std::int32_t agent : replanned_) agent_stamp_[static_cast<std::size_t>(agent)] = agent_round_;
    const std::uint32_t replanned_round = agent_round_;
    for (const Conflict& c : p.conflicts) {
        if (agent_stamp_[static_cast<std::size_t>(c.a)] != replanned_round &&
            agent_stamp_[static_cast<std::size_t>(c.b)] != replanned_round) {
            child.conflicts.push_back(c);
        }
    }
    for (std::size_t k = 0; k < replanned_.size(); ++k) {
        add_conflicts_of(replanned_[k], child.conflicts, std::span<const std::int32_t>(replanned_.data(), k));
    }
    bytes_ += child.conflicts.size() * sizeof(Conflict) + child.paths.size() * sizeof(PathEntry);
    compute_quick_heuristics(child, p);
    return true;
}

void Eecbs::restore_parent_paths() {
    for (std::size_t k = parent_path_.size(); k-- > 0;) {
        const std::int32_t agent = replanned_[k];
        if (current_[static_cast<std::size_t>(agent)] != parent_path_[k]) {
            detach(agent);
            attach(agent, parent_path_[k]);
        }
        current_lb_[static_cast<std::size_t>(agent)] = parent_lb_[k];
    }
}

void Eecbs::compute_quick_heuristics(Node& child, const Node& parent) const {
    child.h = std::max<std::int64_t>(0, parent.f() - child.g);  // path-max
    child.cost_to_go = 0;
    if (error_count_ < 1) {
        child.cost_to_go = std::max<std::int64_t>(0, child.f() - child.soc);
        return;
    }
    // Each expansion's one-step errors (EECBS's global online learning): how much cost a step
    // adds and how many conflicts it fails to remove; remaining conflicts times the cost each
    // costs to resolve.
    const double count = static_cast<double>(error_count_);
    const double per_conflict = count <= sum_distance_errors_ ? sum_cost_errors_ / count * 10.0
                                                              : sum_cost_errors_ / (count - sum_distance_errors_);
    child.cost_to_go = static_cast<std::int64_t>(static_cast<double>(child.d()) * per_conflict);
    if (child.f() > child.f_hat()) child.cost_to_go += child.f() - child.f_hat();  // keeps f <= f^
}

void Eecbs::push(std::int32_t id) {
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    ++stats_.generated;
    cleanup_.push({n.f(), n.d(), id});
    open_.push({n.f_hat(), n.d(), id});
    if (n.f_hat() <= scaled(options_.suboptimality, f_hat_min_)) focal_.push({n.d(), n.f_hat(), id});
}

std::int32_t Eecbs::select(bool& from_cleanup) {
    const auto drop_selected = [this](auto& list) {
        while (!list.empty() && nodes_[static_cast<std::size_t>(list.top().node)].selected) list.pop();
    };
    drop_selected(cleanup_);
    drop_selected(open_);
    if (cleanup_.empty() || open_.empty()) return -1;
    if (open_.top().first != f_hat_min_) {
        f_hat_min_ = open_.top().first;
        const std::int64_t threshold = scaled(options_.suboptimality, f_hat_min_);
        focal_.clear();
        for (const ListEntry& e : open_.items()) {
            const Node& n = nodes_[static_cast<std::size_t>(e.node)];
            if (!n.selected && e.first <= threshold) focal_.push({n.d(), n.f_hat(), e.node});
        }
    }
    lower_bound_ = std::max(lower_bound_, cleanup_.top().first);
    drop_selected(focal_);
    const std::int64_t bound = scaled(options_.suboptimality, lower_bound_);
    std::int32_t chosen;
    from_cleanup = false;
    if (!focal_.empty() && nodes_[static_cast<std::size_t>(focal_.top().node)].soc <= bound) {
        chosen = focal_.top().node;
    } else if (nodes_[static_cast<std::size_t>(open_.top().node)].soc <= bound) {
        chosen = open_.top().node;
    } else {
        chosen = cleanup_.top().node;
        from_cleanup = true;
    }
    nodes_[static_cast<std::size_t>(chosen)].selected = true;
    return chosen;
}

void Eecbs::adopt(std::int32_t id, std::int32_t child_id) {
    Node& node = nodes_[static_cast<std::size_t>(id)];
    Node& child = nodes_[static_cast<std::size_t>(child_id)];
    node.soc = child.soc;
    node.cost_to_go = child.cost_to_go;
    std::swap(node.conflicts, child.conflicts);
    for (std::size_t k = 0; k < child.paths.size(); ++k) {
        // The node keeps its lower bounds (those it had before the child): only paths change.
        const PathEntry& e = child.paths[k];
        current_lb_[static_cast<std::size_t>(e.agent)] = parent_lb_[k];
        auto it = std::find_if(node.paths.begin(), node.paths.end(), [&](const PathEntry& p) { return p.agent == e.agent; });
        if (it != node.paths.end()) {
            it->path = e.path;
        } else {
            node.paths.push_back({e.agent, e.path, parent_lb_[k]});
        }
    }
}

void Eecbs::learn_errors(Node& parent) {
    const Node* best = nullptr;
    for (const std::int32_t c : parent.children) {
        if (c < 0) continue;
        const Node& child = nodes_[static_cast<std::size_t>(c)];
        if (best == nullptr || child.f_hat() < best->f_hat() || (child.f_hat() == best->f_hat() && child.d() < best->d())) {
            best = &child;
        }
    }
    if (best == nullptr) return;
    sum_distance_errors_ += static_cast<double>(1 + best->d() - parent.d());
    sum_cost_errors_ += static_cast<double>(best->soc - parent.soc);
    ++error_count_;
}

bool Eecbs::over_memory() const { return bytes_ > options_.memory_limit_bytes; }

Eecbs::Expansion Eecbs::expand(std::int32_t id, bool allow_bypass) {
    for (;;) {
        if (nodes_[static_cast<std::size_t>(id)].conflicts.empty()) return Expansion::kSolved;
        // The earliest conflict; ties by agents, so the choice never depends on list order.
        const std::vector<Conflict>& conflicts = nodes_[static_cast<std::size_t>(id)].conflicts;
        const Conflict conflict = *std::min_element(conflicts.begin(), conflicts.end(), [](const Conflict& x, const Conflict& y) {
            if (x.time != y.time) return x.time < y.time;
            if (x.a != y.a) return x.a < y.a;
            return x.b < y.b;
        });
        CbsConstraint split[2];
        switch (conflict.kind) {
            case ConflictKind::kVertex:
                split[0] = {conflict.a, CbsConstraintKind::kVertex, kNoVertex, conflict.vertex, conflict.time};
                split[1] = {conflict.b, CbsConstraintKind::kVertex, kNoVertex, conflict.vertex, conflict.time};
                break;
            case ConflictKind::kEdge:
                split[0] = {conflict.a, CbsConstraintKind::kEdge, conflict.from, conflict.vertex, conflict.time};
                split[1] = {conflict.b, CbsConstraintKind::kEdge, conflict.vertex, conflict.from, conflict.time};
                break;
            case ConflictKind::kTarget:
                split[0] = {conflict.a, CbsConstraintKind::kLengthAtMost, kNoVertex, conflict.vertex, conflict.time};
                split[1] = {conflict.a, CbsConstraintKind::kLengthAbove, kNoVertex, conflict.vertex, conflict.time};
                break;
        }
        const std::size_t first_child = node_count_;
        std::int32_t children[2] = {-1, -1};
        bool adopted = false;
        for (int i = 0; i < 2 && !adopted; ++i) {
            const std::int32_t child = new_node();
            if (!generate_child(id, split[i], child)) {
                --node_count_;
                if (stats_.timed_out) return Expansion::kTimedOut;
                continue;
            }
            children[i] = child;
            const Node& c = nodes_[static_cast<std::size_t>(child)];
            const Node& n = nodes_[static_cast<std::size_t>(id)];
            // As published, the second child is not adopted when the first had no paths.
            const bool may_bypass = allow_bypass && options_.bypass && (i == 0 || children[0] >= 0);
            if (may_bypass && c.soc <= scaled(options_.suboptimality, lower_bound_) && c.d() < n.d()) {
                bool within = true;
                for (std::size_t k = 0; k < c.paths.size() && within; ++k) {
                    const Path& p = path_store_[static_cast<std::size_t>(c.paths[k].path)];
                    within = static_cast<double>(path_cost(p)) <= options_.suboptimality * parent_lb_[k];
                }
                if (within) {
                    adopt(id, child);
                    adopted = true;
                    break;
                }
            }
            restore_parent_paths();
        }
        if (adopted) {
            ++stats_.bypasses;
            node_count_ = first_child;  // the adopted paths stay in the store
            continue;
        }
        Node& node = nodes_[static_cast<std::size_t>(id)];
        node.children[0] = children[0];
        node.children[1] = children[1];
        for (const std::int32_t c : children) {
            if (c >= 0) push(c);
        }
        learn_errors(node);
        return Expansion::kExpanded;
    }
}

Status Eecbs::solve(std::span<const int> agents, const PathTable* fixed, std::int64_t cost_limit, Rng& rng,
                    const Deadline* deadline, const EecbsOptions& options, std::span<Path> paths) {
    stats_ = {};
    agents_ = agents;
    fixed_ = fixed;
    options_ = options;
    const std::size_t k = agents.size();
    others_.clear();
    // visitors_ holds nothing between calls: every path is detached below.
    path_count_ = 0;
    node_count_ = 0;
    bytes_ = 0;
    current_.assign(k, -1);
    current_lb_.assign(k, 0);
    target_.assign(k, -1);
    target_lb_.assign(k, 0);
    agent_stamp_.assign(k, 0);
    agent_round_ = 0;
    cleanup_.clear();
    open_.clear();
    focal_.clear();
    f_hat_min_ = -1;
    lower_bound_ = 0;
    sum_distance_errors_ = sum_cost_errors_ = 0.0;
    error_count_ = 0;
    low_.set_deadline(deadline);

    const auto finish = [&](Status status) {
        for (std::size_t a = 0; a < k; ++a) {
            if (status.is_ok()) paths[a] = path_of(static_cast<int>(a));
            detach(static_cast<int>(a));
        }
        stats_.lower_bound = lower_bound_;
        stats_.timed_out = stats_.timed_out || low_.timed_out();
        return status;
    };

    const std::int32_t root = new_node();
    order_.resize(k);
    std::iota(order_.begin(), order_.end(), 0);
    rng.shuffle(std::span<int>(order_));
    for (const int a : order_) {
        int lower_bound = 0;
        if (!plan_agent(a, root, nullptr, scratch_, lower_bound)) {
            if (low_.timed_out()) return finish(Status::error("EECBS: time limit reached while planning the root"));
            return finish(Status::error("EECBS: agent " + std::to_string(agents[static_cast<std::size_t>(a)]) +
                                        " has no path to its goal around the fixed paths"));
        }
        const std::int32_t id = store_path(scratch_);
        attach(a, id);
        current_lb_[static_cast<std::size_t>(a)] = lower_bound;
        Node& r = nodes_[static_cast<std::size_t>(root)];
        r.paths.push_back({a, id, lower_bound});
        r.g += lower_bound;
        r.soc += path_cost(scratch_);
    }
    find_root_conflicts(nodes_[static_cast<std::size_t>(root)]);
    push(root);

    for (;;) {
        bool from_cleanup = false;
        const std::int32_t id = select(from_cleanup);
        if (id < 0) return finish(Status::error("EECBS: no solution (every high-level node was expanded)"));
        if (lower_bound_ > cost_limit) return finish(Status::error("EECBS: no solution within the cost limit"));
        switch_to(id);
        Expansion result = Expansion::kSolved;
        if (!nodes_[static_cast<std::size_t>(id)].conflicts.empty()) {
            // A node to expand: the limits apply only now, so a solution in hand is never lost to them.
            if (Status limit = check_limits(deadline); !limit.is_ok()) return finish(limit);
            ++stats_.expanded;
            result = expand(id, !from_cleanup);
        }
        if (result == Expansion::kSolved) {
            if (nodes_[static_cast<std::size_t>(id)].soc > cost_limit) {
                return finish(Status::error("EECBS: the solution found exceeds the cost limit"));
            }
            return finish(Status::ok());
        }
        if (result == Expansion::kTimedOut) {
            return finish(Status::error("EECBS: time limit reached after " + std::to_string(stats_.expanded) +
                                        " high-level expansions"));
        }
    }
}

Status Eecbs::check_limits(const Deadline* deadline) {
    if (deadline != nullptr && deadline->expired()) {
        stats_.timed_out = true;
        return Status::error("EECBS: time limit reached after " + std::to_string(stats_.expanded) +
                             " high-level expansions");
    }
    if (stats_.generated >= options_.node_limit) {
        return Status::error("EECBS: high-level node limit (" + std::to_string(options_.node_limit) + ") reached");
    }
    if (over_memory()) {
        return Status::error("EECBS: memory limit (" + std::to_string(options_.memory_limit_bytes >> 20) +
                             " MiB) reached after " + std::to_string(stats_.generated) + " high-level nodes");
    }
    return Status::ok();
}

}  // namespace lnslab
