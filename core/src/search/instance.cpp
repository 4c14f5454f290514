#include "lnslab/search/instance.hpp"

#include <string>
#include <unordered_set>
#include <utility>

#include "lnslab/io/map_format.hpp"

namespace lnslab {
namespace {

std::string agent_label(const Agent& a, int i) {
    std::string label = "agent " + std::to_string(i);
    if (a.source_line > 0) label += " (scenario line " + std::to_string(a.source_line) + ")";
    return label;
}

// The connected region of every cell (blocked cells: -1), by one BFS per region.
std::vector<int> region_labels(const Grid& grid) {
    std::vector<int> label(static_cast<std::size_t>(grid.cell_count()), -1);
    std::vector<int> queue;
    for (int s = 0; s < grid.cell_count(); ++s) {
        if (!grid.passable(s) || label[static_cast<std::size_t>(s)] != -1) continue;
        label[static_cast<std::size_t>(s)] = s;
        queue.assign(1, s);
        while (!queue.empty()) {
            const int u = queue.back();
            queue.pop_back();
            for (const int v : grid.neighbors(u)) {
                if (label[static_cast<std::size_t>(v)] == -1) {
                    label[static_cast<std::size_t>(v)] = s;
                    queue.push_back(v);
                }
            }
        }
    }
    return label;
}

}  // namespace

Instance::Instance() : grid_(std::make_shared<Grid>()) {}

Result<Instance> Instance::create(Grid grid, std::vector<Agent> agents, std::size_t distance_memory) {
    std::unordered_set<int> starts;
    std::unordered_set<int> goals;
    for (int i = 0; i < static_cast<int>(agents.size()); ++i) {
        const Agent& a = agents[static_cast<std::size_t>(i)];
        for (const int v : {a.start, a.goal}) {
            if (v < 0 || v >= grid.cell_count() || !grid.passable(v)) {
                return Status::error(agent_label(a, i) + ": start or goal is not a free cell of the map");
            }
        }
        if (!starts.insert(a.start).second) return Status::error(agent_label(a, i) + ": start shared with another agent");
        if (!goals.insert(a.goal).second) return Status::error(agent_label(a, i) + ": goal shared with another agent");
    }
    {
        const std::vector<int> region = region_labels(grid);
        for (int i = 0; i < static_cast<int>(agents.size()); ++i) {
            const Agent& a = agents[static_cast<std::size_t>(i)];
            if (region[static_cast<std::size_t>(a.start)] != region[static_cast<std::size_t>(a.goal)]) {
                return Status::error(agent_label(a, i) + ": goal (x=" + std::to_string(grid.column(a.goal)) + ", y=" +
                                     std::to_string(grid.row(a.goal)) + ") cannot be reached from start (x=" +
                                     std::to_string(grid.column(a.start)) + ", y=" + std::to_string(grid.row(a.start)) + ")");
            }
        }
    }
    Instance instance;
    std::vector<int> goal_list;
    std::vector<int> start_list;
    goal_list.reserve(agents.size());
    start_list.reserve(agents.size());
    for (const Agent& a : agents) {
        goal_list.push_back(a.goal);
        start_list.push_back(a.start);
    }
    instance.grid_ = std::make_shared<const Grid>(std::move(grid));
    instance.distances_ = DistanceTable(instance.grid_, goal_list, distance_memory, start_list);
    instance.agents_ = std::move(agents);
    instance.shortest_costs_.assign(instance.agents_.size(), -1);
    return instance;
}

int Instance::find_shortest_cost(int i) const {
    const int d = distances_.source_distance(i);
    shortest_costs_[static_cast<std::size_t>(i)] = d;
    return d;
}

std::int64_t Instance::find_sum_of_distances() const {
    std::int64_t sum = 0;
    for (int i = 0; i < agent_count(); ++i) sum += shortest_cost(i);
    sum_of_distances_ = sum;
    return sum;
}

Result<Instance> load_instance(std::string_view map_text, std::string_view scenario_text, int agents,
                               std::size_t distance_memory) {
    Result<Grid> grid = parse_map(map_text);
    if (!grid.is_ok()) return grid.status();
    Result<std::vector<ScenarioEntry>> entries = parse_scenario(scenario_text);
    if (!entries.is_ok()) return entries.status();
    Result<std::vector<Agent>> selected = select_agents(entries.value(), grid.value(), agents);
    if (!selected.is_ok()) return selected.status();
    return Instance::create(std::move(grid).value(), std::move(selected).value(), distance_memory);
}

}  // namespace lnslab
