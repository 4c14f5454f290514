// Neighborhood selection alone, on the scene's initial solution.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "file_io.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/search/path_table.hpp"
#include "neighborhood/contextual.hpp"
#include "registrations.hpp"

namespace lnslab::bench {
namespace {

// A learned strategy's shipped model for the scene's map (maps/models/<map>-<strategy>.json), or
// "" when there is none.
std::string shipped_model(const LoadedScene& scene, std::string_view strategy) {
    const std::string map = scene.label.substr(0, scene.label.find('/'));
    const std::filesystem::path path =
        std::filesystem::path(LNSLAB_PROJECT_MAPS) / "models" / (map + "-" + std::string(strategy) + ".json");
    Result<std::string> text = native::read_text_file(path.string());
    return text.is_ok() ? text.value() : std::string();
}

// Selection from the initial solution. A learned strategy gets its shipped model, and the state
// counts as changed in every iteration, so its features are recomputed as after an accepted
// iteration. For the others it never changes: ADDRESS and TACKLE, which rank the most delayed
// agents once per solution version, are timed without that ranking (as after a rejection).
void select_neighborhood(benchmark::State& state, const LoadedScene* scene, std::string_view name, std::string model) {
    if (scene->initial.empty()) {
        state.SkipWithError(scene->error.c_str());
        return;
    }
    const Instance& instance = scene->instance;
    const SceneState state_of_scene(*scene);
    const StrategyEntry& entry = *find_strategy(name);
    OptionValues values;
    for (const OptionSpec& spec : entry.options) {
        if (spec.name == kModelOption) values.set(spec, model);
    }
    Result<std::unique_ptr<NeighborhoodStrategy>> made = make_strategy(name, instance, values);
    if (!made.is_ok()) {
        state.SkipWithError(made.message().c_str());
        return;
    }
    auto strategy = std::move(made).value();
    Rng rng(1);
    std::vector<int> agents;
    std::int64_t chosen = 0;
    std::uint64_t version = 0;
    for (auto _ : state) {
        const SearchView view = state_of_scene.view(entry.learned ? ++version : 0);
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
            if (!strategy_available(entry, nullptr)) continue;
            std::string model = entry.learned ? shipped_model(scene, entry.name) : std::string();
            if (entry.learned && model.empty()) continue;  // no model for this map
            const std::string name = "select/" + scene.label + "/" + std::string(entry.name) + "/8";
            benchmark::RegisterBenchmark(name.c_str(), select_neighborhood, &scene, entry.name, std::move(model))
                ->Unit(benchmark::kMicrosecond);
        }
        const std::string name = "select/" + scene.label + "/contextual-bandit-only";
        benchmark::RegisterBenchmark(name.c_str(), contextual_bandit_only, &scene)->Unit(benchmark::kMicrosecond);
    }
}

}  // namespace lnslab::bench
