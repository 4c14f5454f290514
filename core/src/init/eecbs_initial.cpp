#include "init/eecbs_initial.hpp"

#include <limits>
#include <numeric>
#include <vector>

#include "search/eecbs.hpp"

namespace lnslab {

Status solve_eecbs_initial(const Instance& instance, Rng& rng, const Deadline& deadline, const OptionReader& options,
                           Solution& solution, InitialSolveStats& stats) {
    const double started = deadline.clock().now_seconds();
    EecbsOptions settings;
    settings.suboptimality = options.real("eecbs-w");
    settings.node_limit = options.integer("eecbs-node-limit");
    settings.bypass = options.text("eecbs-bypass") == "yes";
    settings.target_reasoning = options.text("eecbs-target-reasoning") == "yes";
    std::vector<int> agents(static_cast<std::size_t>(instance.agent_count()));
    std::iota(agents.begin(), agents.end(), 0);
    solution.assign(agents.size(), Path{});
    Eecbs search(instance);
    const Status status = search.solve(agents, nullptr, std::numeric_limits<std::int64_t>::max(), rng, &deadline,
                                       settings, solution);
    stats.solved = status.is_ok();
    stats.attempts = static_cast<int>(search.last_stats().expanded);
    stats.planner = search.planner_stats();
    stats.seconds = deadline.clock().now_seconds() - started;
    if (!status.is_ok()) solution.clear();
    return status;
}

}  // namespace lnslab
