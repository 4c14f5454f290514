#include "init/lns2.hpp"
#include "init/collision_graph.hpp"
#include "init/collision_table.hpp"
#include "init/lns2_neighborhoods.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "lnslab/io/generators.hpp"
#include "lnslab/init/initial_solver_registry.hpp"
#include "init/prioritized_planning.hpp"
#include "lnslab/io/scenes.hpp"
#include "lnslab/check/validator.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

// Solves with a clock that never moves: only success ends the search.
Solution solve_or_fail(const Instance& instance, std::uint64_t seed, InitialSolveStats& stats,
                       const Lns2Options& options = {}) {
    ManualClock clock;
    Rng rng(seed);
    Solution solution;
    const Status s = solve_lns2(instance, rng, Deadline(clock, 1.0), solution, stats, options);
    EXPECT_TRUE(s.is_ok()) << s.message();
    return solution;
}

// True when prioritized planning fails for every priority order of `instance`'s agents.
bool every_order_fails(const Instance& instance) {
    std::vector<int> order(static_cast<std::size_t>(instance.agent_count()));
    std::iota(order.begin(), order.end(), 0);
    do {
        Sipp sipp(instance);
        PathTable table(instance.grid().cell_count());
        Solution solution(order.size());
        if (plan_in_order(order, sipp, table, solution, [](int) { return kForever; }) == instance.agent_count()) return false;
    } while (std::next_permutation(order.begin(), order.end()));
    return true;
}

// A crowded generated instance on which the first priority order fails for most seeds.
Instance crowded_instance() {
    Rng rng(21);
    const Grid grid = generate_random_map(16, 16, 20.0, rng).value();
    const std::vector<ScenarioEntry> entries = generate_scenario(grid, "crowded.map", 90, rng).value();
    return Instance::create(grid, select_agents(entries, grid, 90).value()).value();
}

TEST(Lns2, SolvesTheFirst200AgentsOfEveryBenchmarkMap) {
    for (const PaperMap& paper : paper_maps()) {
        const std::string map(paper.map);
        if (!testing::have_map_file(random_scenario_name(map, 1))) GTEST_SKIP() << "benchmark maps not found";
        Result<Instance> inst = testing::benchmark_instance(map, 1, 200);
        ASSERT_TRUE(inst.is_ok()) << map << ": " << inst.message();
        InitialSolveStats stats;
        const Solution solution = solve_or_fail(inst.value(), 0, stats);
        const Violation v = validate_solution(inst.value(), solution);
        EXPECT_TRUE(v.ok()) << map << ": " << v.message;
        EXPECT_TRUE(stats.solved) << map;
        ASSERT_FALSE(stats.collision_curve.empty()) << map;
        EXPECT_EQ(stats.collision_curve.back().colliding_pairs, 0) << map;
    }
}

TEST(Lns2, RepairsCollisionsWhenTheFirstOrderFails) {
    const Instance inst = crowded_instance();
    int repaired = 0;
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
        InitialSolveStats stats;
        const Solution solution = solve_or_fail(inst, seed, stats);
        const Violation v = validate_solution(inst, solution);
        ASSERT_TRUE(v.ok()) << "seed " << seed << ": " << v.message;
        const auto& curve = stats.collision_curve;
        ASSERT_FALSE(curve.empty());
        EXPECT_EQ(curve.back().colliding_pairs, 0);
        for (std::size_t i = 1; i < curve.size(); ++i) {
            EXPECT_LT(curve[i].colliding_pairs, curve[i - 1].colliding_pairs) << "accepted repairs never add pairs";
            EXPECT_GE(curve[i].seconds, curve[i - 1].seconds);
        }
        if (curve.front().colliding_pairs > 0) {
            ++repaired;
            EXPECT_GT(stats.attempts, 0);
        } else {
            EXPECT_EQ(stats.attempts, 0);
        }
        EXPECT_GE(stats.planner.calls, inst.agent_count());
    }
    EXPECT_GE(repaired, 3) << "the instance should need repairs for most seeds";
}

TEST(Lns2, SucceedsWherePrioritizedPlanningFailsForEveryOrder) {
    // A corridor with two dead-end pockets. Agent 3 crosses it from end to end while the others
    // shuffle between the corridor and the pockets; whichever agent PP plans first takes a
    // shortest path that leaves some later agent no way through. (Two agents alone never
    // qualify: with both in every neighborhood, each repair is PP again.)
    // ......
    // @.@@.@
    // @.@@.@
    const Instance inst =
        testing::instance_from_rows({"......", "@.@@.@", "@.@@.@"}, {{1, 0, 4, 1}, {3, 0, 2, 0}, {1, 1, 1, 0}, {5, 0, 0, 0}})
            .value();
    ASSERT_TRUE(every_order_fails(inst));
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
        testing::SteppingClock clock;
        Rng rng(seed);
        Solution solution;
        InitialSolveStats stats;
        const Status s = solve_lns2(inst, rng, Deadline(clock, 10.0), solution, stats);
        ASSERT_TRUE(s.is_ok()) << "seed " << seed << ": " << s.message();
        const Violation v = validate_solution(inst, solution);
        EXPECT_TRUE(v.ok()) << "seed " << seed << ": " << v.message;
        EXPECT_GT(stats.collision_curve.front().colliding_pairs, 0);
        EXPECT_GT(stats.attempts, 0);
    }
}

TEST(Lns2, ReportsTheCollidingPairsLeftWhenTheBudgetEnds) {
    // Two agents swapping ends of a corridor with no room to pass: unsolvable.
    const Instance inst = testing::instance_from_rows({"...."}, {{0, 0, 3, 0}, {3, 0, 0, 0}}).value();
    ASSERT_TRUE(every_order_fails(inst));
    testing::SteppingClock clock;
    Rng rng(1);
    Solution solution;
    InitialSolveStats stats;
    const Status s = solve_lns2(inst, rng, Deadline(clock, 0.5), solution, stats);
    ASSERT_FALSE(s.is_ok());
    EXPECT_FALSE(stats.solved);
    EXPECT_TRUE(solution.empty());
    EXPECT_GT(stats.attempts, 10);
    EXPECT_NE(s.message().find("LNS2 found no collision-free solution within the time limit: 1 colliding pair left after"),
              std::string::npos)
        << s.message();
    ASSERT_EQ(stats.collision_curve.size(), 1u);
    EXPECT_EQ(stats.collision_curve.front().colliding_pairs, 1);
}

TEST(Lns2, SameSeedSameSolutionOtherSeedsDiffer) {
    const Instance inst = crowded_instance();
    InitialSolveStats stats;
    const std::uint64_t first = solution_hash(solve_or_fail(inst, 5, stats));
    const int attempts = stats.attempts;
    EXPECT_EQ(solution_hash(solve_or_fail(inst, 5, stats)), first);
    EXPECT_EQ(stats.attempts, attempts);
    int different = 0;
    for (std::uint64_t seed = 6; seed < 10; ++seed) different += solution_hash(solve_or_fail(inst, seed, stats)) != first;
    EXPECT_GE(different, 3);
}

TEST(Lns2, IsOfferedAsAnInitialSolver) {
    ASSERT_NE(find_initial_solver("lns2"), nullptr);
    const Instance inst = crowded_instance();
    ManualClock clock;
    Rng rng(3);
    Solution solution;
    InitialSolveStats stats;
    ASSERT_TRUE(solve_initial("lns2", inst, rng, Deadline(clock, 1.0), solution, stats).is_ok());
    EXPECT_TRUE(validate_solution(inst, solution).ok());
}

// The target heuristic widens a small neighborhood with owners of goals that members' paths
// cross; it stops short of the size only when no member's path crosses a goal of an agent left
// out (a member that added one owner may still offer more: its path can cross several goals).
TEST(Lns2, TargetNeighborhoodsWidenUntilNoMemberCrossesAGoalLeftOut) {
    const Instance instance = crowded_instance();
    const int n = instance.agent_count();
    // Every agent on a shortest path, ignoring the others: many collisions.
    Sipp sipp(instance);
    const PathTable empty(instance.grid().cell_count());
    Solution solution(static_cast<std::size_t>(n));
    for (int a = 0; a < n; ++a) ASSERT_TRUE(sipp.plan(a, empty, kForever, solution[static_cast<std::size_t>(a)]));
    CollisionTable table(instance.grid().cell_count());
    CollisionGraph graph(n);
    AgentSet colliding(n);
    for (int a = 0; a < n; ++a) {
        colliding.clear();
        table.collect_colliding_agents(solution[static_cast<std::size_t>(a)], colliding);
        for (const int b : colliding.members()) graph.add(a, b);
        table.insert(a, solution[static_cast<std::size_t>(a)]);
    }
    std::vector<int> goal_owner(static_cast<std::size_t>(instance.grid().cell_count()), kNoAgent);
    for (int a = 0; a < n; ++a) goal_owner[static_cast<std::size_t>(instance.agent(a).goal)] = a;
    const CollisionView view{instance, solution, table, graph, goal_owner, 0};
    RepairNeighborhoods neighborhoods(instance);
    AgentSet out(n);
    int reached_size = 0;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
        Rng rng(seed);
        const int size = 4 << (seed % 4);
        neighborhoods.select(RepairHeuristic::kTarget, view, size, rng, out);
        ASSERT_LE(out.size(), size);
        reached_size += out.size() == size && size >= 8;
        if (out.size() == size) continue;
        // Short of the size with one member: nobody visits its start or owns a goal on its way,
        // and the published code returns it alone. A size-4 neighborhood may also come from
        // start visitors and goal owners that overlap, before any widening.
        if (out.size() == 1 || size == 4) continue;
        for (const int member : out.members()) {
            for (const int v : solution[static_cast<std::size_t>(member)]) {
                const int owner = goal_owner[static_cast<std::size_t>(v)];
                EXPECT_TRUE(owner == kNoAgent || out.contains(owner))
                    << "seed " << seed << " size " << size << " got " << out.size() << ": member " << member
                    << " crosses the goal of " << owner << ", left out";
            }
        }
    }
    // Start visitors and goal owners on the way are a few agents: the larger sizes are reached by
    // widening.
    EXPECT_GT(reached_size, 100);
}

}  // namespace
}  // namespace lnslab
