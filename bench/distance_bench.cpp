// One agent's whole distance row: a full BFS from its goal (the most a planner ever makes the
// lazy table search for one agent).

#include <benchmark/benchmark.h>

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

}  // namespace

void register_distance_benchmarks(const std::vector<LoadedScene>& scenes) {
    for (const LoadedScene& scene : scenes) {
        benchmark::RegisterBenchmark(("distance_table/" + scene.label).c_str(), distance_table, &scene)
            ->Unit(benchmark::kMicrosecond);
    }
}

}  // namespace lnslab::bench
