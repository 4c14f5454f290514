#include "plan_estimate.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "progress_bar.hpp"

namespace lnslab::native {

PlanEstimate estimate_plan(const std::vector<Cell>& cells, const std::vector<CellRow>& rows) {
    std::set<std::string> done;
    for (const CellRow& r : rows) {
        if (r.status == CellStatus::kDone) done.insert(r.cell.key);
    }
    PlanEstimate e;
    for (const Cell& c : cells) {
        const bool is_done = done.count(c.key) > 0;
        if (c.kind == CellKind::kInitial) {
            ++e.initial;
            e.initial_done += is_done;
        } else {
            ++e.lns;
            e.lns_done += is_done;
        }
        e.total_s += c.estimate_s;
        if (!is_done) e.left_s += c.estimate_s;
    }
    return e;
}

std::string dry_run_text(const Plan& plan, const PlanEstimate& e, int jobs) {
    int agent_counts = 0;
    for (const PlanMap& m : plan.maps) agent_counts += static_cast<int>(m.agents.size());
    int cells_per_state = 0;
    for (const PlanMethod& m : plan.methods) cells_per_state += static_cast<int>(std::max<std::size_t>(1, m.sizes.size()));
    cells_per_state *= static_cast<int>(plan.time_limits_s.size());
    char text[1024];
    std::snprintf(text, sizeof text,
                  "plan %s (%s)\n"
                  "run folder %s\n"
                  "%zu maps, %d map/agent-count pairs, %zu initial solvers, %zu seeds: %d initial states (%d done)\n"
                  "%zu methods, %d LNS cells per initial state: %d LNS cells (%d done)\n"
                  "estimated %.2f core hours left of %.2f: %s wall time with --jobs %d\n",
                  plan.name.c_str(), plan.file.c_str(), plan.run_dir.c_str(), plan.maps.size(), agent_counts,
                  plan.initial.solvers.size(), plan.seeds.size(), e.initial, e.initial_done, plan.methods.size(),
                  cells_per_state, e.lns, e.lns_done, e.left_s / 3600.0, e.total_s / 3600.0,
                  format_duration(e.left_s / std::max(1, jobs)).c_str(), jobs);
    return text;
}

}  // namespace lnslab::native
