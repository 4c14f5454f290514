#include "replan/eecbs_replanner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace lnslab {

EecbsReplanner::EecbsReplanner(const Instance& instance, Rng& rng, const OptionReader& options)
    : rng_(rng), time_cap_(options.real("eecbs-replan-time-cap")), search_(instance) {
    settings_.suboptimality = options.real("eecbs-replan-w");
    settings_.node_limit = options.integer("eecbs-replan-node-limit");
}

bool EecbsReplanner::replan(std::span<const int> agents, std::int64_t cost_limit, PathTable& table,
                            std::span<Path> new_paths, const Deadline* deadline) {
    // This call's own cap, never past the caller's deadline.
    std::optional<Deadline> cap;
    if (deadline != nullptr && std::isfinite(time_cap_)) cap.emplace(deadline->clock(), std::min(deadline->remaining(), time_cap_));
    const Status status =
        search_.solve(agents, &table, cost_limit, rng_, cap ? &*cap : deadline, settings_, new_paths);
    if (!status.is_ok()) return false;
    for (std::size_t k = 0; k < agents.size(); ++k) table.insert(agents[k], new_paths[k]);
    return true;
}

}  // namespace lnslab
