// One agent's whole distance row: a full BFS from its goal (the most a planner ever makes the
// lazy table search for one agent). And the chunked rows of a large map: an A* row searched as
// far as a planner's first look around the agent's start takes it.

#include <benchmark/benchmark.h>

#include "lnslab/base/rng.hpp"
#include "lnslab/io/generators.hpp"
#include "lnslab/search/distance_table.hpp"
#include "registrations.hpp"

namespace lnslab::bench {
namespace {

void distance_table(benchmark::State& state, const LoadedScene* scene) {
    if (scene->instance.agent_count() == 0) {
        state.SkipWithError(scene->error.c_str());
        return;
    }
    const Instance& instance = scene->instance;
    const auto grid = std::make_shared<const Grid>(instance.grid());
    int agent = 0;
    for (auto _ : state) {
        const int goal = instance.agent(agent).goal;
        const DistanceTable table(grid, std::span<const int>(&goal, 1));
        const DistanceRow row = table.row(0);
        int farthest = 0;
        for (int v = 0; v < instance.grid().cell_count(); ++v) {
            if (const int d = row[v]; d != kUnreachable && d > farthest) farthest = d;
        }
        benchmark::DoNotOptimize(farthest);
        agent = (agent + 1) % instance.agent_count();
    }
}

// The issue-14 scale case's map (1024 x 1024, 10% obstacles) with 2000 goals and starts, so rows
// are chunked. Each iteration searches one fresh row from its goal to its start and to the start's
// neighbours, one of which lies off every shortest path: the search then closes all the cells
// on shortest paths between goal and start, which is most of the work an LNS2 initial solution
// spends in distances there.
void distance_rows_chunked(benchmark::State& state) {
    Rng rng(1);
    const auto grid = std::make_shared<const Grid>(generate_random_map(1024, 1024, 10.0, rng).value());
    std::vector<int> goals;
    std::vector<int> starts;
    while (goals.size() < 2000) {
        const int goal = rng.between(0, grid->cell_count() - 1);
        const int start = rng.between(0, grid->cell_count() - 1);
        if (grid->passable(goal) && grid->passable(start)) {
            goals.push_back(goal);
            starts.push_back(start);
        }
    }
    auto table = std::make_unique<DistanceTable>(grid, goals, kDefaultDistanceMemory, starts);
    std::size_t row = 0;
    for (auto _ : state) {
        if (row == goals.size()) {
            state.PauseTiming();
            table = std::make_unique<DistanceTable>(grid, goals, kDefaultDistanceMemory, starts);
            row = 0;
            state.ResumeTiming();
        }
        const int index = static_cast<int>(row);
        int sum = table->source_distance(index);
        for (const int v : grid->neighbors(starts[row])) sum += table->distance(index, v);
        benchmark::DoNotOptimize(sum);
        ++row;
    }
}

}  // namespace

void register_distance_benchmarks(const std::vector<LoadedScene>& scenes) {
    for (const LoadedScene& scene : scenes) {
        benchmark::RegisterBenchmark(("distance_table/" + scene.label).c_str(), distance_table, &scene)
            ->Unit(benchmark::kMicrosecond);
    }
    benchmark::RegisterBenchmark("distance_rows_chunked/random-1024-1024-10/2000", distance_rows_chunked)->Unit(benchmark::kMicrosecond);
}

}  // namespace lnslab::bench
