#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "lnslab/base/rng.hpp"
#include "lnslab/search/path.hpp"
#include "lnslab/search/path_table.hpp"

namespace lnslab {
namespace {

// A 1-D world is enough: vertices are plain numbers here, the table never looks at a grid.
TEST(PathTable, OccupancyIncludesParkingForever) {
    PathTable table(10);
    const Path a = {1, 2, 3};  // at 1 (t=0), 2 (t=1), parks at 3 from t=2
    table.insert(0, a);
    EXPECT_EQ(table.occupant(1, 0), 0);
    EXPECT_EQ(table.occupant(2, 1), 0);
    EXPECT_EQ(table.occupant(2, 0), kNoAgent);
    EXPECT_EQ(table.occupant(3, 1), kNoAgent);
    EXPECT_EQ(table.occupant(3, 2), 0);
    EXPECT_EQ(table.occupant(3, 1000000), 0);
    EXPECT_EQ(table.parked_from(3), 2);
    EXPECT_EQ(table.parked_agent(3), 0);
    EXPECT_EQ(table.last_visit(2), 1);
    EXPECT_EQ(table.last_visit(3), -1);  // parking is not a visit
}

TEST(PathTable, OverlappingPathsKeepTheRemainingOccupant) {
    // Agents 0, 1 and 2 all pass vertex 2 at t=1, as unresolved paths in a search may.
    for (const int removed_first : {0, 1, 2}) {
        PathTable table(10);
        table.insert(0, Path{1, 2, 3});
        table.insert(1, Path{5, 2, 6});
        table.insert(2, Path{7, 2, 8});
        table.remove(removed_first, removed_first == 0 ? Path{1, 2, 3} : removed_first == 1 ? Path{5, 2, 6} : Path{7, 2, 8});
        const int occupant = table.occupant(2, 1);
        EXPECT_NE(occupant, kNoAgent) << "removed " << removed_first;
        EXPECT_NE(occupant, removed_first);
    }
    PathTable table(10);
    table.insert(0, Path{1, 2, 3});
    table.insert(1, Path{5, 2, 6});
    table.remove(1, Path{5, 2, 6});
    EXPECT_EQ(table.occupant(2, 1), 0);
    table.remove(0, Path{1, 2, 3});
    EXPECT_EQ(table.occupant(2, 1), kNoAgent);
}

TEST(PathTable, MoveBlockedByVertexSwapAndParking) {
    PathTable table(10);
    table.insert(0, Path{4, 5, 6});
    // Vertex: 5 is taken at t=1.
    EXPECT_TRUE(table.move_blocked(7, 5, 0));
    EXPECT_FALSE(table.move_blocked(7, 5, 1));
    // Swap: agent 0 goes 4->5 between t=0 and 1; going 5->4 at the same time swaps with it.
    EXPECT_TRUE(table.move_blocked(5, 4, 0));
    // Going 5->4 one step later is fine (4 is free at t=2, agent 0 is moving 5->6).
    EXPECT_FALSE(table.move_blocked(5, 4, 1));
    // Following agent 0 (4 at t=1 after it left) is fine: no swap.
    EXPECT_FALSE(table.move_blocked(3, 4, 0));
    // Parking: 6 is blocked from t=2 forever, including waits there.
    EXPECT_TRUE(table.move_blocked(7, 6, 1));
    EXPECT_TRUE(table.move_blocked(6, 6, 500));
    EXPECT_FALSE(table.move_blocked(7, 6, 0));
    // Waiting is only blocked by vertex occupancy.
    EXPECT_TRUE(table.move_blocked(5, 5, 0));
    EXPECT_FALSE(table.move_blocked(5, 5, 1));
}

TEST(PathTable, RemoveRestoresEverything) {
    PathTable table(10);
    const Path a = {1, 1, 2, 3};
    const Path b = {2, 3, 4};
    table.insert(0, a);
    table.insert(1, b);
    EXPECT_EQ(table.entry_count(), 3u + 2u);
    table.remove(0, a);
    EXPECT_EQ(table.occupant(1, 0), kNoAgent);
    EXPECT_EQ(table.occupant(1, 1), kNoAgent);
    EXPECT_EQ(table.parked_from(3), kForever);
    EXPECT_EQ(table.occupant(3, 1), 1);  // b's visit at 3 survives
    EXPECT_EQ(table.entry_count(), 2u);
    table.remove(1, b);
    EXPECT_EQ(table.entry_count(), 0u);
    for (int v = 0; v < 10; ++v) {
        EXPECT_EQ(table.last_visit(v), -1);
        EXPECT_EQ(table.parked_from(v), kForever);
    }
}

TEST(PathTable, FreeSpansSkipOccupiedRuns) {
    PathTable table(10);
    table.insert(0, Path{5, 5, 5, 6});  // 5 occupied at t = 0, 1, 2
    table.insert(1, Path{7, 7, 7, 7, 7, 5, 8});  // 5 occupied at t = 5
    FreeSpan span{};
    ASSERT_TRUE(table.next_free_span(5, 0, span));
    EXPECT_EQ(span.first, 3);
    EXPECT_EQ(span.last, 4);
    ASSERT_TRUE(table.next_free_span(5, 4, span));
    EXPECT_EQ(span.first, 4);
    EXPECT_EQ(span.last, 4);
    ASSERT_TRUE(table.next_free_span(5, 5, span));
    EXPECT_EQ(span.first, 6);
    EXPECT_EQ(span.last, kForever);
    // A parking vertex is free only before the parking time.
    ASSERT_TRUE(table.next_free_span(6, 0, span));
    EXPECT_EQ(span.first, 0);
    EXPECT_EQ(span.last, 2);
    EXPECT_FALSE(table.next_free_span(6, 3, span));
}

TEST(PathTable, ManyInsertsAndRemovesKeepTheIndexConsistent) {
    // Interleaved inserts and removes over many vertices.
    PathTable table(3000);
    std::vector<Path> paths;
    for (int a = 0; a < 200; ++a) {
        Path p;
        for (int t = 0; t < 40; ++t) p.push_back((a * 10 + t % 10 + (t / 10) * 2000) % 3000);
        p.push_back(2999 - a);
        paths.push_back(p);
    }
    for (int a = 0; a < 200; ++a) table.insert(a, paths[static_cast<std::size_t>(a)]);
    for (int a = 0; a < 200; a += 2) table.remove(a, paths[static_cast<std::size_t>(a)]);
    for (int a = 0; a < 200; ++a) {
        const Path& p = paths[static_cast<std::size_t>(a)];
        for (int t = 0; t + 1 < static_cast<int>(p.size()); ++t) {
            ASSERT_EQ(table.occupant(p[static_cast<std::size_t>(t)], t), a % 2 == 0 ? kNoAgent : a) << a << " " << t;
        }
    }
    EXPECT_EQ(table.entry_count(), 100u * 40u);
}

// Long, overlapping visit lists (they move out of the slot and back, and use sampled times)
// against a brute-force model of who is where, after every insert and remove.
TEST(PathTable, BusyVerticesMatchABruteForceModel) {
    constexpr int kBusy = 5;        // vertices 0..4 carry every path
    constexpr int kAgents = 40;     // agent a parks at vertex 100 + a
    constexpr int kHorizon = 90;
    Rng rng(7);
    std::vector<Path> paths(kAgents);
    for (int a = 0; a < kAgents; ++a) {
        const int length = rng.between(1, 70);
        for (int t = 0; t < length; ++t) paths[static_cast<std::size_t>(a)].push_back(rng.between(0, kBusy - 1));
        paths[static_cast<std::size_t>(a)].push_back(100 + a);
    }
    PathTable table(200);
    std::vector<bool> stored(kAgents, false);
    std::size_t moving_steps = 0;
    for (int step = 0; step < 400; ++step) {
        const int a = rng.between(0, kAgents - 1);
        const Path& p = paths[static_cast<std::size_t>(a)];
        if (stored[static_cast<std::size_t>(a)]) {
            table.remove(a, p);
            moving_steps -= p.size() - 1;
        } else {
            table.insert(a, p);
            moving_steps += p.size() - 1;
        }
        stored[static_cast<std::size_t>(a)] = !stored[static_cast<std::size_t>(a)];
        ASSERT_EQ(table.entry_count(), moving_steps);
        // at[v][t]: the agents on the move at busy vertex v at time t.
        std::map<std::pair<int, int>, std::set<int>> at;
        for (int b = 0; b < kAgents; ++b) {
            if (!stored[static_cast<std::size_t>(b)]) continue;
            const Path& q = paths[static_cast<std::size_t>(b)];
            for (std::size_t t = 0; t + 1 < q.size(); ++t) at[{q[t], static_cast<int>(t)}].insert(b);
        }
        auto present = [&](int v, int t) -> const std::set<int>& {
            static const std::set<int> kNobody;
            const auto it = at.find({v, t});
            return it == at.end() ? kNobody : it->second;
        };
        for (int v = 0; v < kBusy; ++v) {
            int last_visit = -1;
            for (int t = 0; t < kHorizon; ++t) {
                const std::set<int>& here = present(v, t);
                if (!here.empty()) last_visit = t;
                const int occupant = table.occupant(v, t);
                ASSERT_EQ(occupant == kNoAgent, here.empty()) << v << " " << t;
                if (occupant != kNoAgent) {
                    ASSERT_TRUE(here.count(occupant)) << v << " " << t;
                }
            }
            ASSERT_EQ(table.last_visit(v), last_visit);
            for (int t = 0; t < kHorizon; ++t) {
                FreeSpan span{};
                ASSERT_TRUE(table.next_free_span(v, t, span));  // busy vertices have no parking
                int first = t;
                while (!present(v, first).empty()) ++first;
                int last = first;
                while (last < kHorizon && present(v, last + 1).empty()) ++last;
                ASSERT_EQ(span.first, first) << v << " " << t;
                ASSERT_EQ(span.last, last >= kHorizon ? kForever : last) << v << " " << t;
                const std::set<int>& before = present(v, first - 1);
                ASSERT_TRUE(before.empty() ? span.agent_before == kNoAgent : before.count(span.agent_before) == 1);
                if (span.last != kForever) {
                    ASSERT_TRUE(present(v, span.last + 1).count(span.agent_after) == 1);
                    FreeSpan following = span;
                    FreeSpan fresh{};
                    ASSERT_TRUE(table.following_free_span(v, following));
                    ASSERT_TRUE(table.next_free_span(v, span.last + 1, fresh));
                    ASSERT_EQ(following.first, fresh.first);
                    ASSERT_EQ(following.last, fresh.last);
                } else {
                    ASSERT_EQ(span.agent_after, kNoAgent);
                    FreeSpan following = span;
                    ASSERT_FALSE(table.following_free_span(v, following));
                }
            }
        }
    }
}

// clear() empties a table whose long lists live in blocks, and the arena's storage serves the next paths.
TEST(PathTable, ClearedTableServesNewPaths) {
    PathTable table(64);
    for (int round = 0; round < 2; ++round) {
        // Agent a is at vertex 0 at the times t with t % 10 == a, elsewhere at its own vertex
        // 1 + a, and parks at 20 + a: vertex 0's list (30 visits) outgrows two blocks.
        for (int a = 0; a < 10; ++a) {
            Path p;
            for (int t = 0; t < 30; ++t) p.push_back(t % 10 == a ? 0 : 1 + a);
            p.push_back(20 + a);
            table.insert(a, p);
        }
        for (int t = 0; t < 30; ++t) ASSERT_EQ(table.occupant(0, t), t % 10) << round << " " << t;
        EXPECT_EQ(table.last_visit(0), 29);
        table.clear();
        EXPECT_EQ(table.entry_count(), 0u);
        for (int t = 0; t < 30; ++t) ASSERT_EQ(table.occupant(0, t), kNoAgent) << round << " " << t;
        EXPECT_EQ(table.last_visit(0), -1);
        EXPECT_EQ(table.parked_agent(20), kNoAgent);
    }
}

}  // namespace
}  // namespace lnslab
