#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "lns_fixture.hpp"
#include "replan/prioritized_replanner.hpp"

namespace lnslab {
namespace {

// Prioritized planning with only the abort by shortest distances: each agent's SIPP bound is the
// limit minus the costs planned so far and the shortest distances of the agents still to plan.
// Returns whether every agent was planned within the limit; leaves `table` as it was.
bool replan_by_shortest_distances(const Instance& inst, std::span<const int> agents, std::int64_t limit,
                                  PathTable& table, Rng& rng, std::vector<Path>& paths, PlannerStats& stats) {
    std::vector<int> order(agents.size());
    std::iota(order.begin(), order.end(), 0);
    rng.shuffle(std::span<int>(order));
    std::int64_t still_needed = 0;
    for (const int a : agents) still_needed += inst.shortest_cost(a);
    std::int64_t planned = 0;
    Sipp sipp(inst);
    std::size_t done = 0;
    for (; done < order.size(); ++done) {
        const auto k = static_cast<std::size_t>(order[done]);
        still_needed -= inst.shortest_cost(agents[k]);
        const std::int64_t bound = limit - planned - still_needed;
        if (bound < inst.shortest_cost(agents[k])) break;
        const int agent_bound = static_cast<int>(std::min<std::int64_t>(bound, kForever - 1));
        if (!sipp.plan(agents[k], table, agent_bound, paths[k])) break;
        table.insert(agents[k], paths[k]);
        planned += path_cost(paths[k]);
    }
    stats = sipp.stats();
    for (std::size_t i = 0; i < done; ++i) {
        const auto k = static_cast<std::size_t>(order[i]);
        table.remove(agents[k], paths[k]);
    }
    return done == order.size();
}

// The abort on the later agents' earliest finishes only makes rejections cheaper: every
// neighborhood gets the same verdict and, when kept, the same paths as without it.
TEST(PrioritizedReplanner, KeepsAndRejectsWhatTheAbortByShortestDistancesDoes) {
    int kept = 0;
    int rejected = 0;
    int rejected_sooner = 0;
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
        testing::SolvedInstance fixture = testing::solved_random_instance(10, 15.0, 30, 500 + seed);
        const Instance& inst = fixture.instance;
        PathTable table(inst.grid().cell_count());
        Rng pick(seed);
        for (int round = 0; round < 20; ++round) {
            std::vector<int> all(static_cast<std::size_t>(inst.agent_count()));
            std::iota(all.begin(), all.end(), 0);
            pick.shuffle(std::span<int>(all));
            const std::vector<int> agents(all.begin(), all.begin() + 2 + static_cast<std::ptrdiff_t>(pick.below(7)));
            std::int64_t old_cost = 0;
            for (const int a : agents) old_cost += path_cost(fixture.solution[static_cast<std::size_t>(a)]);
            const std::int64_t limit = old_cost - 1 + static_cast<std::int64_t>(pick.below(3));

            table.clear();
            for (int i = 0; i < inst.agent_count(); ++i) {
                if (std::find(agents.begin(), agents.end(), i) == agents.end()) {
                    table.insert(i, fixture.solution[static_cast<std::size_t>(i)]);
                }
            }
            const std::size_t steps_before = table.entry_count();
            std::vector<Path> expected(agents.size());
            Rng reference_rng(1000 * seed + static_cast<std::uint64_t>(round));
            PlannerStats reference;
            const bool expected_ok =
                replan_by_shortest_distances(inst, agents, limit, table, reference_rng, expected, reference);

            Rng rng(1000 * seed + static_cast<std::uint64_t>(round));
            PrioritizedReplanner replanner(inst, rng);
            std::vector<Path> paths(agents.size());
            const bool ok = replanner.replan(agents, limit, table, paths, nullptr);
            ASSERT_EQ(ok, expected_ok) << "seed " << seed << " round " << round;
            const PlannerStats& stats = replanner.planner_stats();
            ASSERT_LE(stats.expansions, reference.expansions) << "seed " << seed << " round " << round;
            if (ok) {
                ++kept;
                // The same searches, state for state.
                ASSERT_EQ(stats.expansions, reference.expansions) << "seed " << seed << " round " << round;
                ASSERT_EQ(stats.generated, reference.generated) << "seed " << seed << " round " << round;
                for (std::size_t k = 0; k < agents.size(); ++k) ASSERT_EQ(paths[k], expected[k]) << "seed " << seed;
                for (std::size_t k = 0; k < agents.size(); ++k) table.remove(agents[k], paths[k]);
            } else {
                ++rejected;
                rejected_sooner += stats.expansions < reference.expansions ? 1 : 0;
            }
            ASSERT_EQ(table.entry_count(), steps_before) << "the table is left as it was given";
            for (const int a : agents) ASSERT_EQ(table.parked_agent(inst.agent(a).goal), kNoAgent);
        }
    }
    EXPECT_GT(kept, 150);
    EXPECT_GT(rejected, 200);
    EXPECT_GT(rejected_sooner, 80);
}

}  // namespace
}  // namespace lnslab
