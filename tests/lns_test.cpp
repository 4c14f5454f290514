#include <gtest/gtest.h>


#include "lnslab/lns/lns.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/check/validator.hpp"
#include "lns_fixture.hpp"
#include "test_support.hpp"
#include "steady_clock.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {


std::unique_ptr<Lns> make_lns(const testing::SolvedInstance& fixture, LnsOptions options, const Clock& clock) {
    Result<std::unique_ptr<Lns>> r = Lns::create(fixture.instance, fixture.solution, options, clock);
    EXPECT_TRUE(r.is_ok()) << r.message();
    return std::move(r).value();
}

TEST(Lns, DelayNeverIncreasesAndEveryAcceptedSolutionIsValid) {
    const testing::SolvedInstance fixture = testing::solved_random_instance(16, 10.0, 60, 21);
    ManualClock clock;
    for (const StrategyEntry& entry : strategy_registry()) {
        if (!strategy_available(entry, nullptr)) continue;
        const std::string_view kind = entry.name;
        for (const Acceptance acceptance : {Acceptance::kStrict, Acceptance::kNonWorsening}) {
            LnsOptions options;
            options.strategy = std::string(kind);
            options.options = testing::strategy_options(entry, fixture.instance);
            options.acceptance = acceptance;
            options.neighborhood_size = 6;
            options.max_iterations = 150;
            options.seed = 3;
            auto lns = make_lns(fixture, options, clock);
            std::int64_t previous = lns->delay();
            while (lns->iterate()) {
                const IterationRecord& r = lns->last_iteration();
                ASSERT_LE(lns->delay(), previous) << kind;
                if (acceptance == Acceptance::kStrict && r.accepted) {
                    ASSERT_LT(lns->delay(), previous);
                }
                ASSERT_EQ(r.new_sum_of_costs, lns->sum_of_costs());
                ASSERT_EQ(sum_of_costs(lns->solution()), lns->sum_of_costs());
                if (r.accepted) {
                    const Violation v = validate_solution(fixture.instance, lns->solution());
                    ASSERT_TRUE(v.ok()) << kind << " iteration " << r.index << ": " << v.message;
                }
                previous = lns->delay();
            }
            EXPECT_EQ(lns->iterations(), 150);
            EXPECT_LT(lns->delay(), lns->initial_delay()) << kind << " made no progress";
            EXPECT_EQ(lns->stop_reason(), StopReason::kIterationLimit);
        }
    }
}

TEST(Lns, SameSeedSameSolutionAndTheIterationLimitIsExact) {
    const testing::SolvedInstance fixture = testing::solved_random_instance(20, 10.0, 90, 4);
    ManualClock clock;
    for (const StrategyEntry& entry : strategy_registry()) {
        if (!strategy_available(entry, nullptr)) continue;
        const std::string_view kind = entry.name;
        LnsOptions options;
        options.strategy = std::string(kind);
        options.options = testing::strategy_options(entry, fixture.instance);
        options.max_iterations = 77;
        options.seed = 11;
        auto a = make_lns(fixture, options, clock);
        auto b = make_lns(fixture, options, clock);
        while (a->iterate()) {
        }
        while (b->iterate()) {
        }
        EXPECT_EQ(a->iterations(), 77);
        EXPECT_EQ(solution_hash(a->solution()), solution_hash(b->solution())) << kind;
        options.seed = 12;
        auto c = make_lns(fixture, options, clock);
        while (c->iterate()) {
        }
        EXPECT_NE(solution_hash(a->solution()), solution_hash(c->solution())) << kind;
    }
}

TEST(Lns, CurveStartsAtTheInitialDelayAndRecordsEachImprovement) {
    const testing::SolvedInstance fixture = testing::solved_random_instance(16, 10.0, 60, 21);
    ManualClock clock;
    LnsOptions options;
    options.max_iterations = 100;
    auto lns = make_lns(fixture, options, clock);
    std::int64_t improvements = 0;
    while (lns->iterate()) {
        clock.advance(0.01);  // each iteration "takes" 10 ms of wall time, none of core time
        improvements += lns->last_iteration().new_sum_of_costs < lns->last_iteration().old_sum_of_costs;
    }
    const auto& curve = lns->curve();
    ASSERT_EQ(static_cast<std::int64_t>(curve.size()), improvements + 1);
    EXPECT_EQ(curve.front().delay, lns->initial_delay());
    EXPECT_EQ(curve.front().core_time, 0.0);
    EXPECT_EQ(curve.back().delay, lns->delay());
    for (std::size_t i = 1; i < curve.size(); ++i) {
        EXPECT_LT(curve[i].delay, curve[i - 1].delay);
        EXPECT_GT(curve[i].iteration, curve[i - 1].iteration);
        EXPECT_GE(curve[i].wall_time, curve[i - 1].wall_time);
    }
}

TEST(Lns, NeighborhoodOfAllAgentsWhenMIsLarge) {
    const testing::SolvedInstance fixture = testing::solved_random_instance(12, 0.0, 10, 5);
    ManualClock clock;
    LnsOptions options;
    options.neighborhood_size = 10;
    options.max_iterations = 5;
    auto lns = make_lns(fixture, options, clock);
    while (lns->iterate()) EXPECT_EQ(lns->last_iteration().strategy, "all agents");
    EXPECT_TRUE(validate_solution(fixture.instance, lns->solution()).ok());
}

TEST(Lns, TimeLimitIsRoughlyKept) {
    // A sanity check, not a timing test: the loop stops soon after the core-time budget.
    const testing::SolvedInstance fixture = testing::solved_random_instance(24, 10.0, 150, 8);
    native::SteadyClock clock;
    LnsOptions options;
    options.time_limit = 0.3;
    options.strategy = "random-walk-prob";
    auto lns = make_lns(fixture, options, clock);
    double longest = 0.0;
    double previous = 0.0;
    while (lns->iterate()) {
        longest = std::max(longest, lns->core_time() - previous);
        previous = lns->core_time();
    }
    EXPECT_EQ(lns->stop_reason(), StopReason::kTimeLimit);
    EXPECT_GE(lns->core_time(), 0.3);
    EXPECT_LE(lns->core_time(), 0.3 * 1.05 + longest);
    EXPECT_NEAR(lns->area_under_curve(), area_under_curve(lns->curve(), 0.3), 1e-9);
}

TEST(Lns, WallClockBudgetIntegratesOverWallTimeUpToTheLimit) {
    // Every clock read advances 1 ms, so wall time runs ahead of core time (which counts only
    // selection and replanning): the AUC of a wall-budgeted run covers the whole wall limit.
    const testing::SolvedInstance fixture = testing::solved_random_instance(24, 10.0, 150, 8);
    testing::SteppingClock clock;
    LnsOptions options;
    options.time_limit = 0.2;
    options.budget_clock = BudgetClock::kWall;
    auto lns = make_lns(fixture, options, clock);
    while (lns->iterate()) {
    }
    ASSERT_EQ(lns->stop_reason(), StopReason::kTimeLimit);
    EXPECT_LT(lns->core_time(), 0.2);
    EXPECT_DOUBLE_EQ(lns->area_under_curve(), area_under_curve(lns->curve(), 0.2, CurveTime::kWall));
    EXPECT_GE(lns->area_under_curve(), static_cast<double>(lns->delay()) * 0.2);
}

TEST(Lns, TheCoreClockTimesTheWorkAndTheWallClockTheElapsedTime) {
    // The core clock moves 1 ms per read, the wall clock not at all.
    const testing::SolvedInstance fixture = testing::solved_random_instance(24, 10.0, 150, 8);
    testing::SteppingClock core;
    ManualClock wall;
    LnsOptions options;
    options.time_limit = 0.05;
    auto lns = std::move(Lns::create(fixture.instance, fixture.solution, options, RunClocks(core, wall))).value();
    while (lns->iterate()) {
        EXPECT_EQ(lns->last_iteration().wall_time, 0.0);
    }
    EXPECT_EQ(lns->stop_reason(), StopReason::kTimeLimit);
    EXPECT_GE(lns->core_time(), 0.05);
    EXPECT_EQ(lns->wall_time(), 0.0);

    // A wall budget ignores the core clock: only the iteration limit stops this run.
    options.budget_clock = BudgetClock::kWall;
    options.max_iterations = 100;
    lns = std::move(Lns::create(fixture.instance, fixture.solution, options, RunClocks(core, wall))).value();
    while (lns->iterate()) {
    }
    EXPECT_EQ(lns->stop_reason(), StopReason::kIterationLimit);
    EXPECT_GT(lns->core_time(), 0.05);
    EXPECT_GT(lns->accepted_iterations(), 0) << "replans ran to the end: their deadline is on the wall clock";
}

TEST(Lns, StopsAtOnceWhenTheSolutionIsOptimal) {
    const testing::SolvedInstance lone = testing::solved_random_instance(8, 0.0, 1, 2);
    ManualClock clock;
    LnsOptions options;
    options.max_iterations = 10;
    auto lns = make_lns(lone, options, clock);
    EXPECT_EQ(lns->stop_reason(), StopReason::kOptimal);
    EXPECT_FALSE(lns->iterate());
}

TEST(Lns, RejectsBadOptions) {
    const testing::SolvedInstance fixture = testing::solved_random_instance(12, 0.0, 10, 5);
    ManualClock clock;
    LnsOptions options;
    options.neighborhood_size = 0;
    EXPECT_EQ(Lns::create(fixture.instance, fixture.solution, options, clock).message(),
              "neighborhood size must be at least 1, got 0");
    options.neighborhood_size = 4;
    EXPECT_EQ(Lns::create(fixture.instance, Solution(3), options, clock).message(),
              "initial solution has 3 paths for 10 agents");
}

}  // namespace
}  // namespace lnslab
