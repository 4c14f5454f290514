#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "lnslab/search/distance_table.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "neighborhood/adaptive.hpp"
#include "neighborhood/intersection.hpp"
#include "neighborhood/random_agents.hpp"
#include "neighborhood/random_walk.hpp"
#include "neighborhood/random_walk_prob.hpp"
#include "lns_fixture.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

class NeighborhoodTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { fixture_ = new testing::SolvedInstance(testing::solved_random_instance(24, 15.0, 120, 3)); }
    static void TearDownTestSuite() { delete fixture_; }
    static const Instance& instance() { return fixture_->instance; }
    static const Solution& solution() { return fixture_->solution; }

    static void expect_distinct_valid(const std::vector<int>& agents, int n) {
        std::set<int> unique(agents.begin(), agents.end());
        EXPECT_EQ(unique.size(), agents.size()) << "duplicate agents";
        for (const int a : agents) {
            EXPECT_GE(a, 0);
            EXPECT_LT(a, n);
        }
    }

    static testing::SolvedInstance* fixture_;
};
testing::SolvedInstance* NeighborhoodTest::fixture_ = nullptr;

TEST_F(NeighborhoodTest, EveryStrategyGivesDistinctAgentsOfAboutTheAskedSize) {
    const testing::ViewHolder holder(instance(), solution());
    ASSERT_GT(holder.total_delay, 0);
    for (const StrategyEntry& entry : strategy_registry()) {
        if (!strategy_available(entry, nullptr)) continue;
        const std::string_view kind = entry.name;
        auto strategy = std::move(make_strategy(kind, instance(), testing::strategy_options(entry, instance()))).value();
        Rng rng(17);
        for (const int size : {2, 4, 8, 16, 32}) {
            int successes = 0;
            for (int round = 0; round < 40; ++round) {
                std::vector<int> agents = {999};  // select() must clear its output
                if (!strategy->select(holder.view(), size, rng, agents)) {
                    EXPECT_TRUE(agents.empty());
                    continue;
                }
                ++successes;
                expect_distinct_valid(agents, instance().agent_count());
                // Walks may add a vertex and a swap conflict in one step: at most one extra agent.
                const bool walk = strategy->last_choice() == "random-walk" || strategy->last_choice() == "random-walk-prob";
                if (entry.chooses_size) continue;  // its own sizes, checked in its own tests
                EXPECT_LE(static_cast<int>(agents.size()), size + (walk ? 1 : 0)) << kind;
                if (kind == "random") {
                    EXPECT_EQ(static_cast<int>(agents.size()), size);
                }
            }
            EXPECT_GT(successes, 0) << kind << " size " << size;
        }
    }
}

TEST_F(NeighborhoodTest, RandomWalkNeverStartsFromATabuAgentUntilTheListIsCleared) {
    const testing::ViewHolder holder(instance(), solution());
    std::vector<int> delayed;
    for (int i = 0; i < instance().agent_count(); ++i) {
        if (holder.delays[static_cast<std::size_t>(i)] > 0) delayed.push_back(i);
    }
    ASSERT_GE(delayed.size(), 3u);
    RandomWalkStrategy strategy(instance());
    Rng rng(5);
    std::vector<int> agents;
    // The solution does not change, so one round tries each delayed agent once, most delayed first.
    for (int round = 0; round < 2; ++round) {
        std::set<int> starts;
        int previous_delay = 1 << 30;
        for (std::size_t k = 0; k < delayed.size(); ++k) {
            if (k > 0) {
                EXPECT_TRUE(strategy.is_tabu(strategy.last_start()));
            }
            strategy.select(holder.view(), 8, rng, agents);
            const int start = strategy.last_start();
            ASSERT_GE(start, 0);
            EXPECT_TRUE(starts.insert(start).second) << "agent " << start << " started twice before the list was cleared";
            const int d = holder.delays[static_cast<std::size_t>(start)];
            EXPECT_GT(d, 0);
            EXPECT_LE(d, previous_delay);
            previous_delay = d;
            if (!agents.empty()) {
                EXPECT_EQ(agents.front(), start);
            }
        }
        EXPECT_EQ(starts.size(), delayed.size());
        // Every delayed agent has been tried: the list is empty again.
        for (const int a : delayed) EXPECT_FALSE(strategy.is_tabu(a));
    }
}

TEST_F(NeighborhoodTest, RandomWalkGivesUpWhenNobodyIsDelayed) {
    // An instance where every agent takes a shortest path: one agent alone.
    const testing::SolvedInstance lone = testing::solved_random_instance(8, 0.0, 1, 2);
    const testing::ViewHolder holder(lone.instance, lone.solution);
    ASSERT_EQ(holder.total_delay, 0);
    std::vector<int> agents;
    Rng rng(1);
    EXPECT_FALSE(RandomWalkStrategy(lone.instance).select(holder.view(), 4, rng, agents));
    EXPECT_FALSE(RandomWalkProbStrategy(lone.instance).select(holder.view(), 4, rng, agents));
}

TEST_F(NeighborhoodTest, DelaySamplerFollowsTheDelayDistribution) {
    const std::vector<int> delays = {0, 5, 1, 0, 12, 3, 7, 2, 0, 20};
    DelaySampler sampler;
    sampler.rebuild(delays);
    ASSERT_EQ(sampler.total(), 50);
    Rng rng(2024);
    const int draws = 100000;
    std::vector<int> counts(delays.size(), 0);
    for (int i = 0; i < draws; ++i) ++counts[static_cast<std::size_t>(sampler.draw(rng))];
    double chi_square = 0.0;
    int cells = 0;
    for (std::size_t i = 0; i < delays.size(); ++i) {
        if (delays[i] == 0) {
            EXPECT_EQ(counts[i], 0) << "agent " << i << " has no delay";
            continue;
        }
        const double expected = draws * delays[i] / 50.0;
        chi_square += (counts[i] - expected) * (counts[i] - expected) / expected;
        ++cells;
    }
    // 7 delayed agents, 6 degrees of freedom: the 0.1% critical value is 22.46.
    EXPECT_EQ(cells, 7);
    EXPECT_LT(chi_square, 22.46);
}

TEST_F(NeighborhoodTest, RandomWalkProbStartsFromDelayedAgentsInProportion) {
    const testing::ViewHolder holder(instance(), solution());
    RandomWalkProbStrategy strategy(instance());
    Rng rng(8);
    std::vector<int> agents;
    std::vector<int> counts(static_cast<std::size_t>(instance().agent_count()), 0);
    int draws = 0;
    for (int round = 0; round < 4000; ++round) {
        strategy.select(holder.view(), 4, rng, agents);
        for (const int start : strategy.last_start_agents()) {
            ++counts[static_cast<std::size_t>(start)];
            ++draws;
        }
    }
    // Pool agents into cells of expected count >= 5 in order of delay, then chi-square.
    double chi_square = 0.0;
    int cells = 0;
    double expected_cell = 0.0;
    double observed_cell = 0.0;
    for (int i = 0; i < instance().agent_count(); ++i) {
        const int d = holder.delays[static_cast<std::size_t>(i)];
        if (d == 0) {
            EXPECT_EQ(counts[static_cast<std::size_t>(i)], 0);
            continue;
        }
        expected_cell += static_cast<double>(draws) * d / static_cast<double>(holder.total_delay);
        observed_cell += counts[static_cast<std::size_t>(i)];
        if (expected_cell >= 20.0) {
            chi_square += (observed_cell - expected_cell) * (observed_cell - expected_cell) / expected_cell;
            ++cells;
            expected_cell = observed_cell = 0.0;
        }
    }
    ASSERT_GE(cells, 5);
    // Wilson-Hilferty approximation of the 0.1% critical value for cells - 1 degrees of freedom.
    const double k = cells - 1;
    const double z = 3.09;
    const double critical = k * std::pow(1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k)), 3.0);
    EXPECT_LT(chi_square, critical) << cells << " cells";
}

TEST_F(NeighborhoodTest, IntersectionAgentsPassNearTheChosenVertex) {
    const testing::ViewHolder holder(instance(), solution());
    IntersectionStrategy strategy(instance());
    const Grid& grid = instance().grid();
    Rng rng(4);
    std::vector<int> agents;
    std::vector<int> distances;
    std::vector<int> queue;
    int checked = 0;
    for (int round = 0; round < 50; ++round) {
        if (!strategy.select(holder.view(), 4, rng, agents)) continue;
        const int center = strategy.last_vertex();
        EXPECT_GT(grid.degree(center), 2);
        breadth_first_distances(grid, center, distances, queue);
        for (const int a : agents) {
            int nearest = kUnreachable;
            for (const int v : solution()[static_cast<std::size_t>(a)]) nearest = std::min(nearest, distances[static_cast<std::size_t>(v)]);
            // 120 agents on a 24 x 24 map: four of them are always found within a few steps.
            EXPECT_LE(nearest, 4) << "agent " << a << " never comes near vertex " << center;
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
}

TEST_F(NeighborhoodTest, RandomAgentsAreUniform) {
    RandomAgentsStrategy strategy(instance());
    const testing::ViewHolder holder(instance(), solution());
    Rng rng(6);
    std::vector<int> agents;
    std::vector<int> counts(static_cast<std::size_t>(instance().agent_count()), 0);
    for (int round = 0; round < 3000; ++round) {
        ASSERT_TRUE(strategy.select(holder.view(), 8, rng, agents));
        for (const int a : agents) ++counts[static_cast<std::size_t>(a)];
    }
    // Each agent expects 3000 * 8 / 120 = 200 picks.
    for (const int c : counts) {
        EXPECT_GT(c, 140);
        EXPECT_LT(c, 260);
    }
}

TEST_F(NeighborhoodTest, AdaptiveWeightsFollowTheFormulaExactly) {
    const testing::ViewHolder holder(instance(), solution());
    const double r = 0.1;
    const double d = 0.05;
    AdaptiveStrategy strategy(instance(), r, d);
    std::array<double, 3> expected{1.0, 1.0, 1.0};
    Rng rng(12);
    std::vector<int> agents;
    const std::int64_t gains[] = {6, 0, 0, 13, 2, 0, 40, 0, 1, 0, 0, 9};
    int observed = 0;
    for (int step = 0; step < 60; ++step) {
        if (!strategy.select(holder.view(), 8, rng, agents)) continue;  // no neighborhood: no update
        const std::int64_t gain = gains[observed++ % 12];
        const int size = static_cast<int>(agents.size());
        strategy.observe({gain, size, 0});
        double& w = expected[static_cast<std::size_t>(strategy.last_arm())];
        w = gain > 0 ? r * static_cast<double>(gain) / size + (1.0 - r) * w : (1.0 - d) * w;
        for (int arm = 0; arm < 3; ++arm) {
            EXPECT_DOUBLE_EQ(strategy.weights()[static_cast<std::size_t>(arm)], expected[static_cast<std::size_t>(arm)]);
        }
    }
    EXPECT_GT(observed, 40);
    // Every arm was chosen at some point.
    for (int arm = 0; arm < 3; ++arm) EXPECT_NE(expected[static_cast<std::size_t>(arm)], 1.0) << "arm " << arm;
}

TEST(StrategyRegistry, FindsEveryRowByNameAndRefusesUnknownOnes) {
    for (const StrategyEntry& entry : strategy_registry()) EXPECT_EQ(find_strategy(entry.name), &entry);
    EXPECT_EQ(find_strategy("no-such-strategy"), nullptr);
}

}  // namespace
}  // namespace lnslab
