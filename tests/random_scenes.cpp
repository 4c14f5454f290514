#include "random_scenes.hpp"

#include <algorithm>
#include <numeric>

namespace lnslab::testing {

std::optional<PlanningScene> random_planning_scene(Rng& rng, int max_side, int max_fixed_agents) {
    Grid grid = generate_random_map(rng.between(2, max_side), rng.between(2, max_side),
                                    static_cast<double>(rng.between(0, 30)), rng)
                    .value();
    std::vector<int> free_cells;
    for (int v = 0; v < grid.cell_count(); ++v) {
        if (grid.passable(v)) free_cells.push_back(v);
    }
    if (free_cells.size() < 2) return std::nullopt;
    rng.shuffle(std::span<int>(free_cells));
    const int wanted = std::min<int>(rng.between(0, max_fixed_agents), static_cast<int>(free_cells.size()) - 1);

    PathTable table(grid.cell_count());
    std::vector<Agent> agents;
    Solution fixed;
    for (int j = 0; j < wanted; ++j) {
        const int start = free_cells[static_cast<std::size_t>(j)];
        Path path = {start};
        const int steps = rng.between(0, 14);
        bool ok = true;
        for (int t = 0; ok; ++t) {
            const int here = path.back();
            // Stop once the walk is long enough and its end stays free forever.
            if (t >= steps && table.last_visit(here) < t && table.parked_from(here) == kForever) break;
            if (t > steps + 20) ok = false;
            std::vector<int> moves(grid.neighbors(here).begin(), grid.neighbors(here).end());
            moves.push_back(here);
            rng.shuffle(std::span<int>(moves));
            auto next = std::find_if(moves.begin(), moves.end(), [&](int v) { return !table.move_blocked(here, v, t); });
            if (next == moves.end()) ok = false;
            if (ok) path.push_back(*next);
        }
        if (!ok) continue;
        trim_trailing_waits(path);
        table.insert(static_cast<int>(agents.size()), path);
        agents.push_back({start, path.back(), 0});
        fixed.push_back(path);
    }
    // The agent to plan: a start nobody occupies at time 0 and a goal nobody parks on.
    std::vector<int> starts;
    std::vector<int> goals;
    for (const int v : free_cells) {
        if (table.occupant(v, 0) == kNoAgent) starts.push_back(v);
        if (table.parked_from(v) == kForever) goals.push_back(v);
    }
    if (starts.empty() || goals.empty()) return std::nullopt;
    const int start = starts[rng.below(static_cast<std::uint32_t>(starts.size()))];
    const int goal = goals[rng.below(static_cast<std::uint32_t>(goals.size()))];
    agents.push_back({start, goal, 0});
    fixed.emplace_back();
    Result<Instance> instance = Instance::create(std::move(grid), std::move(agents));
    if (!instance.is_ok()) return std::nullopt;  // e.g. goal in another region
    PlanningScene scene{std::move(instance).value(), std::move(fixed), std::move(table), 0};
    scene.agent = scene.instance.agent_count() - 1;
    return scene;
}

}  // namespace lnslab::testing
