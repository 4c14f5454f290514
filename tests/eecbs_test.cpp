#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "init/prioritized_planning.hpp"
#include "joint_optimal.hpp"
#include "lnslab/check/validator.hpp"
#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/io/generators.hpp"
#include "lnslab/replan/replanner_registry.hpp"
#include "search/eecbs.hpp"
#include "search/focal_astar.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

Instance tiny_random(std::uint64_t seed, int side, int agents) {
    Rng rng(seed);
    const Grid grid = generate_random_map(side, side, 20.0, rng).value();
    const auto entries = generate_scenario(grid, "tiny.map", agents, rng).value();
    return Instance::create(grid, select_agents(entries, grid, agents).value()).value();
}

Status run_eecbs(const Instance& instance, double w, Solution& solution, EecbsStats* stats = nullptr,
                 EecbsOptions options = {}) {
    ManualClock clock;
    const Deadline deadline(clock, 10.0);
    Rng rng(3);
    options.suboptimality = w;
    std::vector<int> agents(static_cast<std::size_t>(instance.agent_count()));
    std::iota(agents.begin(), agents.end(), 0);
    solution.assign(agents.size(), Path{});
    Eecbs search(instance);
    const Status status = search.solve(agents, nullptr, 1 << 30, rng, &deadline, options, solution);
    if (stats != nullptr) *stats = search.last_stats();
    return status;
}

TEST(Eecbs, StaysWithinWTimesTheOptimumOnTinyInstances) {
    int checked = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        const Instance instance = tiny_random(seed, 5, 3);
        const std::int64_t optimal = testing::joint_optimal_sum_of_costs(instance);
        ASSERT_GT(optimal, 0) << "seed " << seed;
        for (const double w : {1.0, 1.2, 2.0, 5.0}) {
            Solution solution;
            EecbsStats stats;
            const Status s = run_eecbs(instance, w, solution, &stats);
            ASSERT_TRUE(s.is_ok()) << "seed " << seed << " w " << w << ": " << s.message();
            const Violation v = validate_solution(instance, solution);
            EXPECT_TRUE(v.ok()) << "seed " << seed << " w " << w << ": " << v.message;
            EXPECT_GE(sum_of_costs(solution), optimal) << "seed " << seed;
            EXPECT_LE(static_cast<double>(sum_of_costs(solution)), w * static_cast<double>(optimal))
                << "seed " << seed << " w " << w;
            EXPECT_LE(stats.lower_bound, optimal) << "seed " << seed << " w " << w;
            if (w == 1.0) {
                EXPECT_EQ(sum_of_costs(solution), optimal) << "seed " << seed;
            }
        }
        ++checked;
    }
    EXPECT_EQ(checked, 40);
}

TEST(Eecbs, WithoutBypassOrTargetReasoningStillOptimalAtWOne) {
    EecbsOptions plain;
    plain.bypass = false;
    plain.target_reasoning = false;
    for (std::uint64_t seed = 41; seed <= 60; ++seed) {
        const Instance instance = tiny_random(seed, 5, 3);
        Solution solution;
        ASSERT_TRUE(run_eecbs(instance, 1.0, solution, nullptr, plain).is_ok());
        EXPECT_TRUE(validate_solution(instance, solution).ok());
        EXPECT_EQ(sum_of_costs(solution), testing::joint_optimal_sum_of_costs(instance)) << "seed " << seed;
    }
}

TEST(Eecbs, ResolvesATargetConflictInACorridor) {
    // Agent 0's goal is the corridor's middle; agent 1 must pass it. Optimal: agent 1 passes
    // first, agent 0 waits or arrives after it.
    const Instance instance = testing::instance_from_rows({"......"}, {{0, 0, 2, 0}, {1, 0, 5, 0}}).value();
    Solution solution;
    ASSERT_TRUE(run_eecbs(instance, 1.0, solution).is_ok());
    EXPECT_TRUE(validate_solution(instance, solution).ok());
    EXPECT_EQ(sum_of_costs(solution), testing::joint_optimal_sum_of_costs(instance));
}

TEST(FocalAStar, TradesCostForFewerConflictsWithinTheBound) {
    // Agent 0 goes along the top row; agent 1's stored path crosses it at column 2 at time 2.
    const Instance instance = testing::instance_from_rows({".....", ".....", "....."},
                                                          {{0, 0, 4, 0}, {2, 2, 2, 0}}).value();
    PathTable others(instance.grid().cell_count());
    const Path crossing = {instance.agent(1).start, instance.agent(1).start - 5, instance.agent(1).goal};
    others.insert(1, crossing);
    AgentConstraints none(instance.grid().cell_count());
    FocalAStar planner(instance);
    Path path;
    int lower_bound = 0;
    // w = 1: only the straight path costs 4, and it meets agent 1 where it parks at time 2.
    ASSERT_TRUE(planner.plan({0, none, nullptr, others, 0, 1.0}, path, lower_bound));
    EXPECT_EQ(path_cost(path), 4);
    EXPECT_EQ(lower_bound, 4);
    EXPECT_EQ(path[2], instance.agent(1).goal);
    // w = 2: a detour of cost at most 8 through the lower rows avoids agent 1 altogether.
    ASSERT_TRUE(planner.plan({0, none, nullptr, others, 0, 2.0}, path, lower_bound));
    EXPECT_LE(path_cost(path), 2 * lower_bound);
    for (std::size_t t = 0; t < path.size(); ++t) EXPECT_NE(path[t], instance.agent(1).goal) << "t " << t;
}

TEST(FocalAStar, ReturnsAConnectedPathWithinTheBoundAgainstCrowdedPaths) {
    // Past the last time the other paths change, states differ by vertex only and a node's g can
    // drop after its children were made; the path must still be one connected walk.
    int planned = 0;
    for (std::uint64_t seed = 1; seed <= 150; ++seed) {
        const Instance instance = tiny_random(seed, 8, 14);
        testing::SteppingClock clock(1e-3);  // bounds the solve: its deadline expires after 1000 readings
        Rng rng(seed);
        Solution others_paths;
        InitialSolveStats stats;
        if (!solve_initial("lacam2", instance, rng, Deadline(clock, 1.0), others_paths, stats).is_ok()) continue;
        PathTable others(instance.grid().cell_count());
        for (int a = 1; a < instance.agent_count(); ++a) others.insert(a, others_paths[static_cast<std::size_t>(a)]);
        AgentConstraints none(instance.grid().cell_count());
        FocalAStar planner(instance);
        for (const double w : {1.5, 5.0}) {
            Path path;
            int lower_bound = 0;
            ASSERT_TRUE(planner.plan({0, none, nullptr, others, 0, w}, path, lower_bound)) << "seed " << seed;
            ASSERT_FALSE(path.empty());
            EXPECT_EQ(path.front(), instance.agent(0).start) << "seed " << seed;
            EXPECT_EQ(path.back(), instance.agent(0).goal) << "seed " << seed;
            for (std::size_t t = 1; t < path.size(); ++t) {
                ASSERT_TRUE(path[t] == path[t - 1] || instance.grid().adjacent(path[t - 1], path[t]))
                    << "seed " << seed << " w " << w << " t " << t;
            }
            EXPECT_EQ(path_cost(path), static_cast<int>(path.size()) - 1) << "trimmed";
            EXPECT_LE(static_cast<double>(path_cost(path)), w * lower_bound) << "seed " << seed;
            EXPECT_LE(lower_bound, path_cost(path));
            ++planned;
        }
    }
    EXPECT_GT(planned, 200);
}

TEST(FocalAStar, RespectsVertexEdgeAndLengthConstraints) {
    const Instance instance = testing::instance_from_rows({"....."}, {{0, 0, 4, 0}}).value();
    PathTable others(instance.grid().cell_count());
    AgentConstraints constraints(instance.grid().cell_count());
    constraints.add({0, CbsConstraintKind::kVertex, kNoVertex, 2, 2}, 0);
    constraints.add({0, CbsConstraintKind::kLengthAbove, kNoVertex, 4, 6}, 0);
    FocalAStar planner(instance);
    Path path;
    int lower_bound = 0;
    ASSERT_TRUE(planner.plan({0, constraints, nullptr, others, 0, 1.0}, path, lower_bound));
    EXPECT_EQ(path_cost(path), 7);  // it may not finish before time 7
    EXPECT_NE(path[2], 2);
    constraints.add({0, CbsConstraintKind::kLengthAtMost, kNoVertex, 4, 5}, 0);
    EXPECT_FALSE(planner.plan({0, constraints, nullptr, others, 0, 1.0}, path, lower_bound))
        << "length > 6 and length <= 5 exclude each other";
}

TEST(Eecbs, ReportsTheTimeNodeAndMemoryLimits) {
    const Instance crowded = tiny_random(7, 10, 40);
    ManualClock clock;
    Rng rng(1);
    Solution solution;
    InitialSolveStats stats;
    const Status timed = solve_initial("eecbs", crowded, rng, Deadline(clock, 0.0), solution, stats);
    EXPECT_FALSE(timed.is_ok());
    EXPECT_NE(timed.message().find("EECBS: time limit reached"), std::string::npos) << timed.message();
    EXPECT_TRUE(solution.empty());
    EXPECT_FALSE(stats.solved);

    OptionValues one_node;
    ASSERT_TRUE(one_node.set(find_initial_solver("eecbs")->options[1], "1").is_ok());
    const Status limited = solve_initial("eecbs", crowded, rng, Deadline::never(clock), solution, stats, one_node);
    EXPECT_EQ(limited.message(), "EECBS: high-level node limit (1) reached");
    EXPECT_TRUE(solution.empty());

    EecbsOptions tight;
    tight.memory_limit_bytes = 1;
    const Status memory = run_eecbs(crowded, 5.0, solution, nullptr, tight);
    EXPECT_NE(memory.message().find("EECBS: memory limit"), std::string::npos) << memory.message();
}

TEST(Eecbs, InitialSolverFromTheRegistrySolvesAMidSizeInstance) {
    const Instance instance = tiny_random(5, 24, 80);
    ManualClock clock;
    Rng rng(2);
    Solution solution;
    InitialSolveStats stats;
    const Status s = solve_initial("eecbs", instance, rng, Deadline::never(clock), solution, stats);
    ASSERT_TRUE(s.is_ok()) << s.message();
    EXPECT_TRUE(stats.solved);
    EXPECT_TRUE(validate_solution(instance, solution).ok());
    EXPECT_LE(static_cast<double>(sum_of_costs(solution)), 5.0 * static_cast<double>(instance.sum_of_distances()));
    EXPECT_EQ(describe_attempts("eecbs", 2), "2 high-level expansions");
}

TEST(EecbsReplanner, ReplansANeighborhoodAgainstTheFixedPaths) {
    const Instance instance = tiny_random(9, 16, 40);
    ManualClock clock;
    Rng rng(4);
    Solution solution;
    InitialSolveStats stats;
    ASSERT_TRUE(solve_prioritized(instance, rng, Deadline::never(clock), solution, stats).is_ok());
    PathTable table(instance.grid().cell_count());
    for (int a = 0; a < instance.agent_count(); ++a) table.insert(a, solution[static_cast<std::size_t>(a)]);
    const std::vector<int> neighborhood = {0, 3, 5, 8, 13, 21};
    std::int64_t old_cost = 0;
    for (const int a : neighborhood) {
        old_cost += path_cost(solution[static_cast<std::size_t>(a)]);
        table.remove(a, solution[static_cast<std::size_t>(a)]);
    }
    auto replanner = make_replanner("eecbs", instance, rng).value();
    std::vector<Path> fresh(neighborhood.size());
    const std::size_t before = table.entry_count();
    EXPECT_FALSE(replanner->replan(neighborhood, 0, table, fresh, nullptr)) << "no paths cost 0";
    EXPECT_EQ(table.entry_count(), before);
    ASSERT_TRUE(replanner->replan(neighborhood, old_cost, table, fresh, nullptr));
    std::int64_t new_cost = 0;
    for (std::size_t k = 0; k < neighborhood.size(); ++k) {
        new_cost += path_cost(fresh[k]);
        solution[static_cast<std::size_t>(neighborhood[k])] = fresh[k];
    }
    EXPECT_LE(new_cost, old_cost);
    EXPECT_TRUE(validate_solution(instance, solution).ok());
    EXPECT_GT(table.entry_count(), before);
    EXPECT_GT(replanner->planner_stats().calls, 0);
}

}  // namespace
}  // namespace lnslab
