#include "bench_scenes.hpp"

#include <cstdlib>

#include "file_io.hpp"
#include "lnslab/lns/session.hpp"
#include "steady_clock.hpp"

namespace lnslab::bench {
namespace {

constexpr std::string_view kInitialSolvers[] = {"pp", "lacam2"};

// Loads one scene from `folder`; false when its files are absent.
bool load(const Scene& scene, const std::string& folder, std::vector<LoadedScene>& out) {
    const Result<std::string> map_text = native::read_text_file(folder + "/" + std::string(scene.map) + ".map");
    const Result<std::string> scen_text = native::read_text_file(folder + "/" + std::string(scene.scenario));
    if (!map_text.is_ok() || !scen_text.is_ok()) return false;
    Result<Instance> instance = load_instance(map_text.value(), scen_text.value(), scene.agents);
    LoadedScene loaded;
    loaded.label = std::string(scene.map) + "/" + std::to_string(scene.agents);
    if (!instance.is_ok()) {
        loaded.error = instance.message();
        out.push_back(std::move(loaded));
        return true;
    }
    loaded.instance = std::move(instance).value();
    // The initial solution `lnslab solve --seed 0 --init <kind>` computes: prioritized planning
    // first, then the fallback for instances it cannot solve in 10 s (e.g. random-32-32-20/250).
    native::SteadyClock clock;
    for (const std::string_view kind : kInitialSolvers) {
        Session session(clock);
        session.load(loaded.instance);
        SessionConfig config;
        config.initial_solver = std::string(kind);
        config.initial_time_limit = 10.0;
        Status solved = session.configure(config);
        if (solved.is_ok()) solved = session.start();
        if (solved.is_ok()) {
            loaded.initial = *session.initial_solution();
            loaded.initial_solver = std::string(kind);
            loaded.error.clear();
            break;
        }
        loaded.error += (loaded.error.empty() ? "no initial solution: " : "; ") + solved.message();
    }
    out.push_back(std::move(loaded));
    return true;
}

}  // namespace

const std::vector<LoadedScene>& loaded_scenes() {
    static const std::vector<LoadedScene> scenes = [] {
        std::vector<LoadedScene> list;
        const char* env = std::getenv("LNSLAB_MAPS");
        const std::string benchmark_folder = env != nullptr && *env != '\0' ? env : LNSLAB_DEFAULT_MAPS;
        for (const Scene& scene : benchmark_scenes()) load(scene, benchmark_folder, list);
        for (const Scene& scene : bundled_scenes()) load(scene, LNSLAB_PROJECT_MAPS, list);
        return list;
    }();
    return scenes;
}

SceneState::SceneState(const LoadedScene& loaded) : scene(loaded), table(loaded.instance.grid().cell_count()) {
    for (int i = 0; i < loaded.instance.agent_count(); ++i) {
        table.insert(i, loaded.initial[static_cast<std::size_t>(i)]);
        delays.push_back(agent_delay(loaded.instance, loaded.initial, i));
    }
}

SearchView SceneState::view(std::uint64_t version) const {
    return SearchView{scene.instance, scene.initial, table, delays, version};
}

}  // namespace lnslab::bench
