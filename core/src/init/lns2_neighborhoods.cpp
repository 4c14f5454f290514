#include "init/lns2_neighborhoods.hpp"

#include <algorithm>

namespace lnslab {
namespace {

// Walks that run into nobody new before the collision-based heuristic gives up widening.
constexpr int kWalkFailures = 10;

std::uint32_t pick(std::size_t count, Rng& rng) { return rng.below(static_cast<std::uint32_t>(count)); }

}  // namespace

RepairNeighborhoods::RepairNeighborhoods(const Instance& instance)
    : instance_(instance),
      component_(instance.agent_count()),
      tabu_(instance.agent_count()),
      best_goals_(static_cast<std::size_t>(instance.grid().cell_count())),
      best_length_(static_cast<std::size_t>(instance.grid().cell_count())),
      parent_(static_cast<std::size_t>(instance.grid().cell_count())),
      closed_(static_cast<std::size_t>(instance.grid().cell_count())),
      stamp_of_(static_cast<std::size_t>(instance.grid().cell_count()), 0) {}

void RepairNeighborhoods::select(RepairHeuristic heuristic, const CollisionView& view, int size, Rng& rng, AgentSet& out) {
    out.clear();
    switch (heuristic) {
        case RepairHeuristic::kTarget: select_by_targets(view, size, rng, out); return;
        case RepairHeuristic::kCollision: select_by_collisions(view, size, rng, out); return;
        case RepairHeuristic::kRandom: select_randomly(view, size, rng, out); return;
    }
}

void RepairNeighborhoods::select_by_collisions(const CollisionView& view, int size, Rng& rng, AgentSet& out) {
    const std::span<const int> colliding = view.graph.colliding_agents();
    if (colliding.empty()) return;
    const int seed = colliding[pick(colliding.size(), rng)];
    // Breadth-first over the component, stopping once it is known to exceed `size`.
    component_.clear();
    component_.insert(seed);
    for (int head = 0; head < component_.size() && component_.size() <= size; ++head) {
        for (const int other : view.graph.neighbors(component_.members()[static_cast<std::size_t>(head)])) {
            component_.insert(other);
            if (component_.size() > size) break;
        }
    }
    if (component_.size() <= size) {
        for (const int a : component_.members()) out.insert(a);
        for (int failures = 0; out.size() < size && failures < kWalkFailures;) {
            const int from = out.members()[pick(static_cast<std::size_t>(out.size()), rng)];
            const int met = walk_until_collision(view, from, rng);
            if (met == kNoAgent || !out.insert(met)) ++failures;
        }
        return;
    }
    // A uniformly random member of a uniformly random colliding agent's component is itself a
    // uniformly random colliding agent, so the walk on the graph may start at `seed`.
    out.insert(seed);
    int here = seed;
    // A walk inside a connected component of more than `size` agents meets `size` of them with
    // probability 1; the cap only guards against astronomically unlucky draws.
    for (long steps = 0; out.size() < size && steps < 1000L * size; ++steps) {
        const std::span<const int> next = view.graph.neighbors(here);
        here = next[pick(next.size(), rng)];
        out.insert(here);
    }
}

int RepairNeighborhoods::walk_until_collision(const CollisionView& view, int agent, Rng& rng) {
    const Path& path = view.solution[static_cast<std::size_t>(agent)];
    int t = static_cast<int>(pick(path.size(), rng));
    int here = path[static_cast<std::size_t>(t)];
    const Grid& grid = view.instance.grid();
    for (; t <= view.makespan; ++t) {
        scratch_.clear();
        const int count = view.table.occupant_count(here, t);
        for (int k = 0; k < count; ++k) {
            const int other = view.table.occupant(here, t, k);
            if (other != agent) scratch_.push_back(other);
        }
        if (!scratch_.empty()) return scratch_[pick(scratch_.size(), rng)];
        const std::span<const std::int32_t> next = grid.neighbors(here);
        const std::uint32_t choice = pick(next.size() + 1, rng);  // a neighbour, or wait
        if (choice < next.size()) here = next[choice];
    }
    return kNoAgent;
}

void RepairNeighborhoods::collect_fewest_goals_path_owners(const CollisionView& view, int agent) {
    targets_.clear();
    const Grid& grid = instance_.grid();
    const int start = instance_.agent(agent).start;
    const int goal = instance_.agent(agent).goal;
    const DistanceRow h = instance_.distances_to_goal(agent);
    auto is_others_goal = [&](int v) {
        const int owner = view.goal_owner[static_cast<std::size_t>(v)];
        return owner != kNoAgent && owner != agent;
    };
    if (++stamp_ == 0) {  // wrapped: stale stamps could collide, so reset them
        std::fill(stamp_of_.begin(), stamp_of_.end(), 0);
        stamp_ = 1;
    }
    auto touch = [&](int v) {
        const auto k = static_cast<std::size_t>(v);
        if (stamp_of_[k] != stamp_) {
            stamp_of_[k] = stamp_;
            best_goals_[k] = kUnreachable;
            best_length_[k] = kUnreachable;
            closed_[k] = 0;
        }
        return k;
    };
    // A* on (goals crossed, length): both only grow along a path and h is consistent, so every
    // vertex is final when first popped.
    open_.clear();
    const std::size_t s = touch(start);
    best_goals_[s] = 0;
    best_length_[s] = 0;
    parent_[s] = kNoVertex;
    open_.push({0, h[start], h[start], start});
    while (!open_.empty()) {
        const SearchEntry entry = open_.pop();
        const std::size_t u = touch(entry.vertex);
        if (closed_[u] != 0) continue;
        closed_[u] = 1;
        if (entry.vertex == goal) break;
        for (const int v : grid.neighbors(entry.vertex)) {
            const std::size_t k = touch(v);
            const int goals = best_goals_[u] + (is_others_goal(v) ? 1 : 0);
            const int length = best_length_[u] + 1;
            if (closed_[k] != 0 || goals > best_goals_[k] || (goals == best_goals_[k] && length >= best_length_[k])) continue;
            best_goals_[k] = goals;
            best_length_[k] = length;
            parent_[k] = entry.vertex;
            open_.push({goals, length + h[v], h[v], v});
        }
    }
    for (int v = goal; v != kNoVertex; v = parent_[static_cast<std::size_t>(v)]) {
        if (is_others_goal(v)) targets_.push_back(view.goal_owner[static_cast<std::size_t>(v)]);
    }
    std::reverse(targets_.begin(), targets_.end());
}

void RepairNeighborhoods::select_by_targets(const CollisionView& view, int size, Rng& rng, AgentSet& out) {
    const int pairs = view.graph.pair_count();
    if (pairs == 0) return;
    // An agent with probability proportional to its number of colliding partners.
    const std::uint64_t r = rng.below64(2 * static_cast<std::uint64_t>(pairs));
    int chosen = kNoAgent;
    std::uint64_t sum = 0;
    for (int a = 0; a < view.graph.agent_count() && chosen == kNoAgent; ++a) {
        sum += static_cast<std::uint64_t>(view.graph.degree(a));
        if (r < sum) chosen = a;
    }
    // The agents that visit its start (they block it there), by their first visit.
    const int start = instance_.agent(chosen).start;
    starts_.clear();
    tabu_.clear();  // here: the agents already listed
    auto list_start_visitor = [&](int a) {
        if (a != chosen && tabu_.insert(a)) starts_.push_back(a);
    };
    const int parked_agent = view.table.parked_agent(start);
    bool parked_listed = parked_agent == kNoAgent;
    for (const PathVisit& visit : view.table.visits(start)) {
        if (!parked_listed && view.table.parked_from(start) <= visit.time) {
            parked_listed = true;
            list_start_visitor(parked_agent);
        }
        list_start_visitor(visit.agent);
    }
    if (!parked_listed) list_start_visitor(parked_agent);
    collect_fewest_goals_path_owners(view, chosen);

    out.insert(chosen);
    const std::size_t wanted = static_cast<std::size_t>(std::max(size - 1, 0));
    if (starts_.size() + targets_.size() >= wanted) {
        if (starts_.empty()) {
            rng.shuffle(std::span<int>(targets_));
            for (std::size_t i = 0; i < wanted; ++i) out.insert(targets_[i]);
        } else if (targets_.size() >= static_cast<std::size_t>(size)) {
            rng.shuffle(std::span<int>(targets_));
            for (std::size_t i = 0; i + 1 < wanted; ++i) out.insert(targets_[i]);
            out.insert(starts_.front());
        } else {
            for (const int a : targets_) out.insert(a);
            for (std::size_t i = 0; i < starts_.size() && out.size() < size; ++i) out.insert(starts_[i]);
        }
        return;
    }
    if (starts_.empty() && targets_.empty()) return;
    for (const int a : targets_) out.insert(a);
    for (const int a : starts_) out.insert(a);
    // Widen with owners of goals that members' paths cross: a random member adds one such owner
    // not in yet. A member whose path crosses no goal left out is spent for good (paths are fixed
    // and the neighborhood only grows), but one that added an owner may offer more later, so it
    // stays in the draw. Ends at the size or when every member is spent.
    tabu_.clear();  // here: the members spent
    while (out.size() < size && tabu_.size() < out.size()) {
        const int member = out.members()[pick(static_cast<std::size_t>(out.size()), rng)];
        if (tabu_.contains(member)) continue;
        scratch_.clear();
        for (const int v : view.solution[static_cast<std::size_t>(member)]) {
            const int owner = view.goal_owner[static_cast<std::size_t>(v)];
            if (owner != kNoAgent && !out.contains(owner)) scratch_.push_back(owner);
        }
        if (scratch_.empty()) {
            tabu_.insert(member);
        } else {
            out.insert(scratch_[pick(scratch_.size(), rng)]);
        }
    }
}

void RepairNeighborhoods::select_randomly(const CollisionView& view, int size, Rng& rng, AgentSet& out) {
    const int n = view.graph.agent_count();
    if (size >= n) {
        for (int a = 0; a < n; ++a) out.insert(a);
        return;
    }
    prefix_.resize(static_cast<std::size_t>(n));
    std::int64_t total = 0;
    for (int a = 0; a < n; ++a) prefix_[static_cast<std::size_t>(a)] = total += view.graph.degree(a) + 1;
    while (out.size() < size) {
        const auto r = static_cast<std::int64_t>(rng.below64(static_cast<std::uint64_t>(total)));
        out.insert(static_cast<int>(std::upper_bound(prefix_.begin(), prefix_.end(), r) - prefix_.begin()));
    }
}

}  // namespace lnslab
