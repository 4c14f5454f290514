#pragma once
// Scenes for the benchmarks: lnslab::benchmark_scenes() from $LNSLAB_MAPS (default
// ../shared/maps) when present, plus the bundled scenes from the project's maps/, each loaded
// once with an initial solution built outside any timed region.

#include <string>
#include <vector>

#include "lnslab/neighborhood/strategy.hpp"
#include "lnslab/search/instance.hpp"
#include "lnslab/search/path_table.hpp"
#include "lnslab/search/path.hpp"
#include "lnslab/io/scenes.hpp"

namespace lnslab::bench {

/// A scene ready to benchmark.
struct LoadedScene {
    std::string label;  ///< "<map>/<agents>"
    Instance instance;
    Solution initial;   ///< empty when no initial solver succeeded
    std::string initial_solver;  ///< which one produced `initial`
    std::string error;  ///< why `initial` is empty (or the instance failed to load)
};

/// Every scene whose files exist, loaded (the paper's scenes first, then the bundled ones).
const std::vector<LoadedScene>& loaded_scenes();

/// The search state of a scene's initial solution, as strategies read it.
struct SceneState {
    explicit SceneState(const LoadedScene& scene);
    /// The view with version `version` (a new version makes strategies refresh what they cache).
    SearchView view(std::uint64_t version = 0) const;

    const LoadedScene& scene;
    PathTable table;
    std::vector<int> delays;
};

}  // namespace lnslab::bench
