#pragma once
/// @file instance.hpp
/// A MAPF instance: the grid, the agents, and the distance from every cell to every goal
/// (computed on demand within a memory budget; see distance_table.hpp).

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "lnslab/search/distance_table.hpp"
#include "lnslab/search/grid.hpp"
#include "lnslab/io/scenario_format.hpp"
#include "lnslab/base/status.hpp"

namespace lnslab {

/// Grid, agents and goal distances, fixed once built. Distance lookups fill the distance table
/// as they go, so an instance must not be used from two threads at once.
class Instance {
public:
    Instance();

    /// Builds the instance; distance rows take at most about `distance_memory` bytes. Fails when
    /// an agent's goal cannot be reached from its start, when starts or goals are shared, or when
    /// an endpoint is not a free cell. Set-up is one pass over the map (its connected regions),
    /// not a search per agent: distances are searched when first needed.
    static Result<Instance> create(Grid grid, std::vector<Agent> agents,
                                   std::size_t distance_memory = kDefaultDistanceMemory);

    /// The map.
    const Grid& grid() const { return *grid_; }
    /// Number of agents.
    int agent_count() const { return static_cast<int>(agents_.size()); }
    /// Agent `i`.
    const Agent& agent(int i) const { return agents_[static_cast<std::size_t>(i)]; }
    /// All agents.
    std::span<const Agent> agents() const { return agents_; }

    /// Distances from every cell to agent `i`'s goal.
    DistanceRow distances_to_goal(int i) const { return distances_.row(i); }
    /// Shortest distance from `v` to agent `i`'s goal (kUnreachable if none).
    int distance(int i, int v) const { return distances_.distance(i, v); }
    /// d(s_i, g_i): agent `i`'s cost when it ignores everyone else (found by the agent's distance
    /// search when first needed; planners need that search anyway).
    int shortest_cost(int i) const {
        const int d = shortest_costs_[static_cast<std::size_t>(i)];
        return d >= 0 ? d : find_shortest_cost(i);
    }
    /// Sum over agents of d(s_i, g_i): the lower bound on any solution's sum of costs.
    std::int64_t sum_of_distances() const { return sum_of_distances_ >= 0 ? sum_of_distances_ : find_sum_of_distances(); }
    /// Bytes held by the distance table now.
    std::size_t distance_memory_bytes() const { return distances_.memory_bytes(); }
    /// The distance table (for its statistics).
    const DistanceTable& distance_table() const { return distances_; }

private:
    int find_shortest_cost(int i) const;
    std::int64_t find_sum_of_distances() const;

    std::shared_ptr<const Grid> grid_;  // shared with the distance table; heap-held, so moves keep it
    std::vector<Agent> agents_;
    DistanceTable distances_;
    mutable std::vector<int> shortest_costs_;     // -1 until found
    mutable std::int64_t sum_of_distances_ = -1;  // -1 until found
};

/// Parses a MovingAI map and scenario and builds the instance of the scenario's first `agents`
/// agents. Error messages name the file kind and line.
Result<Instance> load_instance(std::string_view map_text, std::string_view scenario_text, int agents,
                               std::size_t distance_memory = kDefaultDistanceMemory);

}  // namespace lnslab
