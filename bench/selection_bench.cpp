// Neighborhood selection alone, on the scene's initial solution.

#include <benchmark/benchmark.h>

#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/search/path_table.hpp"
#include "neighborhood/contextual.hpp"
#include "registrations.hpp"

namespace lnslab::bench {
namespace {

void select_neighborhood(benchmark::State& state, const LoadedScene* scene, std::string_view name) {
    if (scene->initial.empty()) {
        state.SkipWithError(scene->error.c_str());
        return;
    }
    const SceneState state_of_scene(*scene);
    const SearchView view = state_of_scene.view();
    auto strategy = std::move(make_strategy(name, scene->instance)).value();
    Rng rng(1);
    std::vector<int> agents;
    std::int64_t chosen = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(strategy->select(view, 8, rng, agents));
        chosen += static_cast<std::int64_t>(agents.size());
    }
    state.counters["agents"] = static_cast<double>(chosen) / static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
}

// The contextual bandit's own work per iteration (building its context, scoring every pair, and
// the update), without the heuristic's selection: what the 2%-of-an-iteration budget covers.
void contextual_bandit_only(benchmark::State& state, const LoadedScene* scene) {
    if (scene->initial.empty()) {
        state.SkipWithError(scene->error.c_str());
        return;
    }
    const SceneState state_of_scene(*scene);
    const OptionValues values;
    const OptionReader reader(ContextualStrategy::kOptions, values);
    ContextualStrategy bandit(StrategyContext{scene->instance, reader});
    Rng rng(1);
    std::uint64_t version = 0;
    for (auto _ : state) {
        // A new version each time, so the delay features are recomputed as after an accepted
        // iteration (the worst case).
        benchmark::DoNotOptimize(bandit.choose_arm(state_of_scene.view(++version), rng));
        bandit.learn(rng.unit_real() < 0.3 ? 1.0 : 0.0);
    }
}

}  // namespace

void register_selection_benchmarks(const std::vector<LoadedScene>& scenes) {
    for (const LoadedScene& scene : scenes) {
        for (const StrategyEntry& entry : strategy_registry()) {
            const std::string name = "select/" + scene.label + "/" + std::string(entry.name) + "/8";
            benchmark::RegisterBenchmark(name.c_str(), select_neighborhood, &scene, entry.name)->Unit(benchmark::kMicrosecond);
        }
        const std::string name = "select/" + scene.label + "/contextual-bandit-only";
        benchmark::RegisterBenchmark(name.c_str(), contextual_bandit_only, &scene)->Unit(benchmark::kMicrosecond);
    }
}

}  // namespace lnslab::bench
