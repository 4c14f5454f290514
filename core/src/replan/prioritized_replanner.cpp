#include "replan/prioritized_replanner.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

namespace lnslab {

PrioritizedReplanner::PrioritizedReplanner(const Instance& instance, Rng& rng, double time_cap)
    : instance_(instance), rng_(rng), time_cap_(time_cap), sipp_(instance) {}

std::int64_t PrioritizedReplanner::earliest_finishes(std::span<const int> agents, std::size_t from,
                                                     const PathTable& table) const {
    std::int64_t sum = 0;
    for (std::size_t i = from; i < order_.size(); ++i) {
        const int agent = agents[static_cast<std::size_t>(order_[i])];
        sum += std::max(instance_.shortest_cost(agent), table.last_visit(instance_.agent(agent).goal) + 1);
    }
    return sum;
}

bool PrioritizedReplanner::replan(std::span<const int> agents, std::int64_t cost_limit, PathTable& table,
                                  std::span<Path> new_paths, const Deadline* deadline) {
    order_.resize(agents.size());
    std::iota(order_.begin(), order_.end(), 0);
    rng_.shuffle(std::span<int>(order_));
    std::int64_t still_needed = 0;  // sum of shortest distances of the agents not planned yet
    for (const int a : agents) still_needed += instance_.shortest_cost(a);
    std::int64_t planned_cost = 0;
    // This call's own cap, never past the caller's deadline.
    std::optional<Deadline> cap;
    if (deadline != nullptr && std::isfinite(time_cap_)) cap.emplace(deadline->clock(), std::min(deadline->remaining(), time_cap_));
    sipp_.set_deadline(cap ? &*cap : deadline);
    std::size_t done = 0;
    for (; done < order_.size(); ++done) {
        const auto k = static_cast<std::size_t>(order_[done]);
        const int agent = agents[k];
        still_needed -= instance_.shortest_cost(agent);
        const std::int64_t bound = cost_limit - planned_cost - still_needed;
        // The SIPP bound stays the one from shortest distances (it decides which states the search
        // generates, hence its ties); the later agents' earliest finishes only make it stop sooner.
        const std::int64_t give_up_above = cost_limit - planned_cost - earliest_finishes(agents, done + 1, table);
        if (give_up_above < instance_.shortest_cost(agent)) break;
        const int agent_bound = static_cast<int>(std::min<std::int64_t>(bound, kForever - 1));
        if (!sipp_.plan(agent, table, agent_bound, new_paths[k],
                        static_cast<int>(std::min<std::int64_t>(give_up_above, kForever - 1)))) {
            break;
        }
        table.insert(agent, new_paths[k]);
        planned_cost += path_cost(new_paths[k]);
    }
    sipp_.set_deadline(nullptr);
    if (done == order_.size()) return true;
    for (std::size_t i = 0; i < done; ++i) {  // undo the partial plan
        const auto k = static_cast<std::size_t>(order_[i]);
        table.remove(agents[k], new_paths[k]);
    }
    return false;
}

}  // namespace lnslab
