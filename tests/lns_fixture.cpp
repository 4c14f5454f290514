#include "lns_fixture.hpp"

#include <stdexcept>

namespace lnslab::testing {

SolvedInstance solved_random_instance(int side, double obstacle_percent, int agents, std::uint64_t seed) {
    Rng rng(seed);
    Grid grid = generate_random_map(side, side, obstacle_percent, rng).value();
    const auto entries = generate_scenario(grid, "fixture.map", agents, rng).value();
    Instance instance = Instance::create(grid, select_agents(entries, grid, agents).value()).value();
    ManualClock clock;
    Solution solution;
    InitialSolveStats stats;
    const Status s = solve_prioritized(instance, rng, Deadline(clock, 1.0), solution, stats);
    if (!s.is_ok()) throw std::runtime_error("fixture unsolvable: " + s.message());
    return {std::move(instance), std::move(solution)};
}

ViewHolder::ViewHolder(const Instance& inst, const Solution& sol)
    : instance(inst), solution(sol), table(inst.grid().cell_count()) {
    for (int i = 0; i < inst.agent_count(); ++i) {
        table.insert(i, sol[static_cast<std::size_t>(i)]);
        delays.push_back(path_cost(sol[static_cast<std::size_t>(i)]) - inst.shortest_cost(i));
        total_delay += delays.back();
    }
}

SearchView ViewHolder::view() const { return SearchView{instance, solution, table, delays, 0}; }

}  // namespace lnslab::testing
