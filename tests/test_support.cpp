#include "test_support.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "lnslab/io/map_format.hpp"
#include "lnslab/learn/svm_features.hpp"

namespace lnslab::testing {

std::string maps_dir() {
    if (const char* env = std::getenv("LNSLAB_MAPS"); env != nullptr && *env != '\0') return env;
    return LNSLAB_DEFAULT_MAPS;
}

bool have_map_file(const std::string& file) { return std::ifstream(maps_dir() + "/" + file).good(); }

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

Grid grid_from_rows(const std::vector<std::string>& rows) {
    const int height = static_cast<int>(rows.size());
    const int width = height == 0 ? 0 : static_cast<int>(rows[0].size());
    std::vector<std::uint8_t> passable;
    for (const std::string& row : rows) {
        for (const char c : row) passable.push_back(c == '@' ? 0 : 1);
    }
    return Grid(width, height, std::move(passable));
}

Result<Instance> instance_from_rows(const std::vector<std::string>& rows, const std::vector<std::vector<int>>& agents) {
    Grid grid = grid_from_rows(rows);
    std::vector<Agent> list;
    for (const auto& a : agents) list.push_back({grid.vertex(a[1], a[0]), grid.vertex(a[3], a[2]), 0});
    return Instance::create(std::move(grid), std::move(list));
}

Result<Instance> benchmark_instance(const std::string& map, int scenario, int agents) {
    const std::string map_text = read_file(maps_dir() + "/" + map + ".map");
    const std::string scen_text = read_file(maps_dir() + "/" + map + "-random-" + std::to_string(scenario) + ".scen");
    return load_instance(map_text, scen_text, agents);
}

std::string svm_test_model(const Grid& grid, SvmSetting setting) {
    SvmModel model;
    model.setting = setting;
    model.weights.assign(kNeighborhoodFeatureCount, 0.0);
    model.weights[2 * kAgentFeatureCount + 6] = 1.0;  // sum of the neighborhood's delays
    SvmTraining& t = model.training;
    t.map = MapIdentity::of(grid, "test");
    t.agents = 10;
    t.source = setting == SvmSetting::kOri ? ori_candidate_source() : CandidateSource{{"random-walk-prob"}, 6, 6, 20};
    t.runs = 1;
    t.scenes = 1;
    t.validation_scenes = 1;
    t.iterations = 1;
    t.best_iteration = 1;
    t.c = 0.1;
    t.command = "handmade for the tests";
    return write_svm_model(model);
}

OptionValues strategy_options(const StrategyEntry& entry, const Instance& instance) {
    OptionValues values;
    if (entry.learned && !entry.neural) {
        const SvmSetting setting = entry.name == "ori-svm" ? SvmSetting::kOri : SvmSetting::kUnified;
        for (const OptionSpec& spec : entry.options) {
            if (spec.name == kModelOption) values.set(spec, svm_test_model(instance.grid(), setting));
        }
    }
    return values;
}

}  // namespace lnslab::testing
