#include "search/loaded_solution.hpp"

namespace lnslab {

std::int64_t load_solution(const Instance& instance, Solution& solution, PathTable& table, std::vector<int>& delays) {
    for (int i = 0; i < instance.agent_count(); ++i) {
        Path& p = solution[static_cast<std::size_t>(i)];
        trim_trailing_waits(p);
        table.insert(i, p);
        delays[static_cast<std::size_t>(i)] = path_cost(p) - instance.shortest_cost(i);
    }
    return sum_of_costs(solution);
}

}  // namespace lnslab
