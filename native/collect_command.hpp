#pragma once
// `lnslab collect`: Neural-LNS training data. On scenes lnslab generates for a map, each LNS
// iteration proposes candidate neighborhoods, labels every one by replanning it (PP, or PBS in
// Yan & Wu's setting), writes the state, the candidates and the labels to a dataset file
// (nns/nns_dataset.hpp), and advances with the best improving candidate, as the paper's
// data collection does. With --model it also ranks a trained network's pick at every state
// (how well the model does on fresh scenes, and with --advance model on its own trajectory).

#include <cstdint>
#include <string>

#include "lnslab/learn/nns_model.hpp"

namespace CLI {
class App;
}

namespace lnslab::native {

/// Options of `lnslab collect`.
struct CollectOptions {
    std::string map_path;
    int agents = 0;
    int scenes = 1;
    std::uint64_t first_seed = 1000;
    int iterations = 100;
    std::string init = "lns2";
    double init_time_limit = 10.0;
    std::string strategy;  ///< empty: the map's default (unified setting)
    int size = 0;          ///< 0: the map's default
    bool ori = false;
    int candidates = kNnsCandidates;
    int runs = 0;  ///< 0: 6 PP replans, 1 with --ori (PBS)
    double run_time_cap = kCandidateReplanCap;
    std::string out_path;
    std::uint64_t seed = 0;
    bool resume = false;
    std::string model_path;    ///< a Neural-LNS sidecar whose pick is ranked at every state (empty: none)
    bool advance_model = false;  ///< advance with the model's pick instead of the best candidate
};

/// Registers `collect` on `app`, filling `options` when parsed.
CLI::App& add_collect_command(CLI::App& app, CollectOptions& options);

/// Runs `lnslab collect`; returns the process exit code.
int run_collect(const CollectOptions& options);

}  // namespace lnslab::native
