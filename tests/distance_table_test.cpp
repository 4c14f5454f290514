#include <gtest/gtest.h>

#include "lnslab/search/distance_table.hpp"
#include "lnslab/io/generators.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

// All-pairs distances by repeated relaxation until nothing changes: slow, obviously right.
std::vector<int> brute_force(const Grid& g, int source) {
    std::vector<int> d(static_cast<std::size_t>(g.cell_count()), kUnreachable);
    d[static_cast<std::size_t>(source)] = 0;
    for (bool changed = true; changed;) {
        changed = false;
        for (int r = 0; r < g.height(); ++r) {
            for (int c = 0; c < g.width(); ++c) {
                const int v = g.vertex(r, c);
                if (!g.passable(v)) continue;
                const int dr[4] = {-1, 1, 0, 0};
                const int dc[4] = {0, 0, -1, 1};
                for (int k = 0; k < 4; ++k) {
                    if (!g.contains(r + dr[k], c + dc[k])) continue;
                    const int u = g.vertex(r + dr[k], c + dc[k]);
                    if (!g.passable(u) || d[static_cast<std::size_t>(u)] == kUnreachable) continue;
                    if (d[static_cast<std::size_t>(u)] + 1 < d[static_cast<std::size_t>(v)]) {
                        d[static_cast<std::size_t>(v)] = d[static_cast<std::size_t>(u)] + 1;
                        changed = true;
                    }
                }
            }
        }
    }
    return d;
}

std::shared_ptr<const Grid> shared(const Grid& g) { return std::make_shared<const Grid>(g); }

TEST(DistanceTable, MatchesBruteForceOnRandomMaps) {
    Rng rng(11);
    for (int trial = 0; trial < 30; ++trial) {
        const Grid g = generate_random_map(rng.between(1, 12), rng.between(1, 12), 30.0, rng).value();
        std::vector<int> goals;
        std::vector<int> sources;  // rows with a source search towards it (A*), the others breadth first
        for (int v = 0; v < g.cell_count() && goals.size() < 5; ++v) {
            if (g.passable(v) && rng.chance(0.3)) goals.push_back(v);
        }
        for (int v = g.cell_count() - 1; v >= 0 && sources.size() + 1 < goals.size(); --v) {
            if (g.passable(v) && rng.chance(0.3)) sources.push_back(v);
        }
        // Dense rows, and chunked rows in a budget of one chunk, so rows are dropped and searched
        // again as lookups alternate between goals.
        for (const std::size_t budget : {kDefaultDistanceMemory, std::size_t{1}}) {
            const DistanceTable table(shared(g), goals, budget, sources);
            EXPECT_EQ(table.dense(), budget == kDefaultDistanceMemory);
            std::vector<std::vector<int>> expected;
            for (const int goal : goals) expected.push_back(brute_force(g, goal));
            for (int v = 0; v < g.cell_count(); ++v) {
                for (std::size_t i = 0; i < goals.size(); ++i) {
                    ASSERT_EQ(table.distance(static_cast<int>(i), v), expected[i][static_cast<std::size_t>(v)])
                        << "trial " << trial << " goal " << goals[i] << " cell " << v << " budget " << budget;
                }
            }
            for (std::size_t i = 0; i < sources.size(); ++i) {
                EXPECT_EQ(table.source_distance(static_cast<int>(i)), expected[i][static_cast<std::size_t>(sources[i])]);
            }
            if (budget == 1 && goals.size() > 1) {
                EXPECT_GT(table.evictions(), 0);
            }
        }
    }
}

TEST(DistanceTable, ChunkedRowsMatchBreadthFirstAcrossTiles) {
    // Wider than three 32 x 32 tiles and not a multiple of them; A* rows (with sources) looked up
    // in a random order, in a budget of a few chunks, so searches resume, cross tile edges and are
    // dropped and searched again.
    Rng rng(5);
    const Grid g = generate_random_map(101, 70, 20.0, rng).value();
    std::vector<int> goals;
    std::vector<int> sources;
    while (goals.size() < 6) {
        const int goal = rng.between(0, g.cell_count() - 1);
        const int source = rng.between(0, g.cell_count() - 1);
        if (g.passable(goal) && g.passable(source)) {
            goals.push_back(goal);
            sources.push_back(source);
        }
    }
    std::vector<std::vector<int>> expected(goals.size());
    std::vector<int> queue;
    for (std::size_t i = 0; i < goals.size(); ++i) breadth_first_distances(g, goals[i], expected[i], queue);
    const DistanceTable table(shared(g), goals, 6 << 10, sources);
    ASSERT_FALSE(table.dense());
    for (int k = 0; k < 4000; ++k) {
        const int i = rng.between(0, static_cast<int>(goals.size()) - 1);
        const int v = rng.between(0, g.cell_count() - 1);
        ASSERT_EQ(table.distance(i, v), expected[static_cast<std::size_t>(i)][static_cast<std::size_t>(v)]) << "goal " << i << " cell " << v;
    }
    EXPECT_GT(table.evictions(), 0);
}

TEST(DistanceTable, NothingReachesABlockedGoal) {
    const Grid g(3, 1, {1, 0, 1});
    const std::vector<int> goals = {1};
    for (const std::size_t budget : {kDefaultDistanceMemory, std::size_t{1}}) {
        const DistanceTable table(shared(g), goals, budget);
        for (int v = 0; v < 3; ++v) EXPECT_EQ(table.distance(0, v), kUnreachable) << "cell " << v << " budget " << budget;
    }
}

TEST(DistanceTable, SearchesOnlyAsFarAsLookupsNeed) {
    const Grid g = generate_empty_map(1000, 1000).value();
    const std::vector<int> goals = {g.vertex(500, 500)};
    const DistanceTable table(shared(g), goals, 1 << 20);  // too small for a dense row: chunks
    ASSERT_FALSE(table.dense());
    EXPECT_EQ(table.distance(0, g.vertex(503, 501)), 4);
    // A BFS to radius 5 touches a handful of rows of the map, not the million cells.
    EXPECT_LT(table.memory_bytes(), std::size_t{64} << 10);
    EXPECT_EQ(table.distance(0, g.vertex(0, 0)), 1000);
    EXPECT_EQ(table.distance(0, g.vertex(999, 999)), 998);
}

TEST(DistanceTable, DenseRowsTakeTwoBytesPerFreeCell) {
    const Grid g = generate_empty_map(50, 40).value();
    const std::vector<int> goals = {0, 7, 99};
    const DistanceTable table(shared(g), goals);
    ASSERT_TRUE(table.dense());
    // Rows are made when first read and hold one extra slot shared by blocked cells.
    const std::size_t row_bytes = (50u * 40u + 1u) * 2u;
    const std::size_t empty = table.memory_bytes();
    EXPECT_LT(empty, row_bytes);
    EXPECT_EQ(table.distance(1, g.vertex(39, 49)), 39 + 42);
    const std::size_t one = table.memory_bytes();
    EXPECT_GE(one, empty + row_bytes);
    EXPECT_EQ(table.distance(2, 5), 1 + 44);
    EXPECT_GE(table.memory_bytes(), one + row_bytes);
    EXPECT_LT(table.memory_bytes(), empty + 5 * row_bytes);  // two rows and their BFS frontiers
}

TEST(DistanceTable, LongCorridorsKeepFourByteDistances) {
    // A serpentine corridor longer than 65534 steps: distances do not fit in 2 bytes.
    const int width = 400;
    const int height = 401;
    std::vector<std::uint8_t> passable(static_cast<std::size_t>(width * height), 0);
    for (int r = 0; r < height; r += 2) {
        for (int c = 0; c < width; ++c) passable[static_cast<std::size_t>(r * width + c)] = 1;
        if (r + 1 < height) passable[static_cast<std::size_t>((r + 1) * width + ((r / 2) % 2 == 0 ? width - 1 : 0))] = 1;
    }
    const Grid g(width, height, passable);
    const std::vector<int> goals = {0};
    std::vector<int> expected;
    std::vector<int> queue;
    breadth_first_distances(g, 0, expected, queue);
    for (const std::size_t budget : {kDefaultDistanceMemory, std::size_t{1}}) {
        const DistanceTable table(shared(g), goals, budget);
        const int far = g.vertex(height - 1, (((height - 1) / 2) % 2 == 0) ? width - 1 : 0);
        // 200 laps of (row + 2 connector steps) and the last row: 200 * (width + 1) + width - 1.
        EXPECT_EQ(table.distance(0, far), 200 * (width + 1) + width - 1);
        EXPECT_EQ(table.distance(0, g.vertex(2, width - 1)), width + 1);
        EXPECT_EQ(table.distance(0, g.vertex(1, 0)), kUnreachable);  // blocked cell
        for (int v = 0; v < g.cell_count(); v += 7) ASSERT_EQ(table.distance(0, v), expected[static_cast<std::size_t>(v)]);
    }
}

}  // namespace
}  // namespace lnslab
