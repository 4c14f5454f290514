#include <gtest/gtest.h>

#include "lnslab/search/sipp.hpp"
#include "space_time_astar.hpp"
#include "lnslab/check/validator.hpp"
#include "random_scenes.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

Instance corridor_instance(const std::vector<std::vector<int>>& agents) {
    // ......
    // @.@@@@
    Result<Instance> r = testing::instance_from_rows({"......", "@.@@@@"}, agents);
    EXPECT_TRUE(r.is_ok()) << r.message();
    return std::move(r).value();
}

TEST(Sipp, AloneItTakesTheShortestPath) {
    const Instance inst = corridor_instance({{0, 0, 5, 0}});
    PathTable table(inst.grid().cell_count());
    Sipp sipp(inst);
    Path path;
    ASSERT_TRUE(sipp.plan(0, table, kForever, path));
    EXPECT_EQ(path, (Path{0, 1, 2, 3, 4, 5}));
}

TEST(Sipp, StartEqualToGoalIsAZeroCostPath) {
    const Instance inst = corridor_instance({{3, 0, 3, 0}});
    PathTable table(inst.grid().cell_count());
    Sipp sipp(inst);
    Path path;
    ASSERT_TRUE(sipp.plan(0, table, kForever, path));
    EXPECT_EQ(path, (Path{3}));
}

TEST(Sipp, StepsAsideIntoThePocketToLetAnotherAgentPass) {
    // Agent 1 walks from (5,0) to (0,0); agent 0 must go from (0,0) to (5,0) past it using (1,1).
    const Instance inst = corridor_instance({{0, 0, 5, 0}, {5, 0, 0, 0}});
    PathTable table(inst.grid().cell_count());
    const Path other = {5, 4, 3, 2, 2, 2, 1, 0};  // waits at (2,0) until t=5, reaches (0,0) at t=7
    table.insert(1, other);
    Sipp sipp(inst);
    Path path;
    ASSERT_TRUE(sipp.plan(0, table, kForever, path));
    Path astar;
    ASSERT_TRUE(plan_space_time_astar(inst, 0, table, kForever, astar));
    EXPECT_EQ(path_cost(path), path_cost(astar));
    const Violation v = validate_solution(inst, {path, other});
    EXPECT_TRUE(v.ok()) << v.message;
}

TEST(Sipp, ArrivesAfterTheLastVisitOfItsGoal) {
    // Agent 1 passes agent 0's goal (2,0) at t=6; agent 0 can reach it at t=2 but must not stay.
    const Instance inst = corridor_instance({{0, 0, 2, 0}, {5, 0, 1, 1}});
    PathTable table(inst.grid().cell_count());
    const Path other = {5, 5, 5, 5, 4, 3, 2, 1, 7};  // (1,1) is vertex 7
    table.insert(1, other);
    Sipp sipp(inst);
    Path path;
    ASSERT_TRUE(sipp.plan(0, table, kForever, path));
    EXPECT_GE(path_cost(path), 7);
    const Violation v = validate_solution(inst, {path, other});
    EXPECT_TRUE(v.ok()) << v.message;
}

TEST(Sipp, FailsWhenSomeoneParksOnTheGoalOrTheBoundIsTooTight) {
    const Instance inst = corridor_instance({{0, 0, 5, 0}, {3, 0, 4, 0}});
    Sipp sipp(inst);
    Path path;
    PathTable table(inst.grid().cell_count());
    EXPECT_FALSE(sipp.plan(0, table, 4, path));  // optimal cost is 5
    EXPECT_TRUE(sipp.plan(0, table, 5, path));
    table.insert(1, Path{3, 4, 5});  // parks on agent 0's goal
    EXPECT_FALSE(sipp.plan(0, table, kForever, path));
}

// Checks SIPP against space-time A* on `scenes` random scenes drawn from `seed`.
void expect_sipp_matches_astar(std::uint64_t seed, int max_side, int max_fixed, int scenes) {
    Rng rng(seed);
    int compared = 0;
    int solved = 0;
    int bounded = 0;
    while (compared < scenes) {
        std::optional<testing::PlanningScene> scene = testing::random_planning_scene(rng, max_side, max_fixed);
        if (!scene) continue;
        ++compared;
        Sipp sipp(scene->instance);
        Path fast;
        Path reference;
        const bool found = sipp.plan(scene->agent, scene->table, kForever, fast);
        const bool found_reference = plan_space_time_astar(scene->instance, scene->agent, scene->table, kForever, reference);
        ASSERT_EQ(found, found_reference) << "seed " << seed << " scene " << compared;
        if (!found) continue;
        ++solved;
        ASSERT_EQ(path_cost(fast), path_cost(reference)) << "seed " << seed << " scene " << compared;
        ASSERT_EQ(static_cast<int>(fast.size()) - 1, path_cost(fast)) << "SIPP paths are trimmed";
        Solution all = scene->fixed;
        all.back() = fast;
        const Violation v = validate_solution(scene->instance, all);
        ASSERT_TRUE(v.ok()) << "seed " << seed << " scene " << compared << ": " << v.message;
        // The bound: with cost - 1 both give up, with the cost both succeed.
        const int cost = path_cost(fast);
        if (cost > 0) {
            ++bounded;
            ASSERT_FALSE(sipp.plan(scene->agent, scene->table, cost - 1, fast));
            ASSERT_FALSE(plan_space_time_astar(scene->instance, scene->agent, scene->table, cost - 1, reference));
            ASSERT_TRUE(sipp.plan(scene->agent, scene->table, cost, fast));
            ASSERT_TRUE(plan_space_time_astar(scene->instance, scene->agent, scene->table, cost, reference));
            // Giving up above the cost changes nothing; giving up below it fails.
            Path given_up;
            ASSERT_TRUE(sipp.plan(scene->agent, scene->table, kForever, given_up, cost));
            Path unbounded;
            ASSERT_TRUE(sipp.plan(scene->agent, scene->table, kForever, unbounded));
            ASSERT_EQ(given_up, unbounded) << "seed " << seed << " scene " << compared;
            ASSERT_FALSE(sipp.plan(scene->agent, scene->table, kForever, given_up, cost - 1));
        }
    }
    EXPECT_GT(solved, scenes / 2);
    EXPECT_GT(bounded, scenes / 2);
}

TEST(Sipp, MatchesSpaceTimeAStarOnRandomScenes) { expect_sipp_matches_astar(2024, 9, 8, 600); }

TEST(Sipp, MatchesSpaceTimeAStarOnCrowdedScenes) {
    // Seed 77 once exposed SIPP closing a span with a late arrival when f-values tied.
    expect_sipp_matches_astar(77, 8, 7, 600);
    for (std::uint64_t seed = 1; seed <= 8; ++seed) expect_sipp_matches_astar(seed, 7, 12, 1000);
}

}  // namespace
}  // namespace lnslab
