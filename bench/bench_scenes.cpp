#include "bench_scenes.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "lnslab/initial_solver.hpp"
#include "steady_clock.hpp"

namespace lnslab::bench {
namespace {

constexpr InitialSolverKind kInitialSolvers[] = {InitialSolverKind::kPrioritized, InitialSolverKind::kLacam2};

bool read(const std::string& path, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream s;
    s << in.rdbuf();
    out = s.str();
    return true;
}

// Loads one scene from `folder`; false when its files are absent.
bool load(const Scene& scene, const std::string& folder, std::vector<LoadedScene>& out) {
    std::string map_text;
    std::string scen_text;
    if (!read(folder + "/" + std::string(scene.map) + ".map", map_text) ||
        !read(folder + "/" + std::string(scene.scenario), scen_text)) {
        return false;
    }
    Result<Instance> instance = load_instance(map_text, scen_text, scene.agents);
    LoadedScene loaded;
    loaded.label = std::string(scene.map) + "/" + std::to_string(scene.agents);
    if (!instance.is_ok()) {
        loaded.error = instance.message();
        out.push_back(std::move(loaded));
        return true;
    }
    loaded.instance = std::move(instance).value();
    // The CLI's initial stream for seed 0; prioritized planning first, then the fallbacks for
    // instances it cannot solve in 10 s (e.g. random-32-32-20/250).
    native::SteadyClock clock;
    for (const InitialSolverKind kind : kInitialSolvers) {
        Rng rng(Rng::derive_seed(0, 0));
        InitialSolveStats stats;
        const Status solved = solve_initial(kind, loaded.instance, rng, Deadline(clock, 10.0), loaded.initial, stats);
        if (solved.is_ok()) {
            loaded.initial_solver = std::string(initial_solver_name(kind));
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

}  // namespace lnslab::bench
