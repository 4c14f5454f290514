#pragma once
// `lnslab train nns`: trains the Neural-LNS network (LibTorch) on data `lnslab collect` wrote,
// keeps the weights that rank validation states best, and writes them with a JSON sidecar
// (lnslab/learn/nns_model.hpp) for `lnslab solve --strategy nns|ori-nns --model`. Resumable from
// the checkpoint it keeps beside the model. Only in builds with LibTorch (LNSLAB_TORCH).

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "nns/nns_trainer_options.hpp"

namespace CLI {
class App;
}

namespace lnslab::native {

/// Options of `lnslab train nns`.
struct TrainNnsOptions {
    std::vector<std::string> data_paths;
    int validation_scenes = -1;  ///< -1: 1, or none with --validation
    std::vector<std::string> validation_paths;
    std::string out_path;
    NnsTrainerOptions trainer;  ///< widths, batch, learning rate, seed
    std::int64_t steps = 1000;
    int threads = 2;
    std::int64_t validate_every = 100;
    bool resume = false;
    std::string command;  ///< the whole command line, recorded in the model
};

/// Registers `nns` under the `train` subcommand `train`, filling `options` when parsed.
CLI::App& add_train_nns_command(CLI::App& train, TrainNnsOptions& options);

/// Runs `lnslab train nns` through the LibTorch plugin (torch_plugin.hpp); returns the process
/// exit code (a usage error when the plugin cannot be loaded).
int run_train_nns(const TrainNnsOptions& options);

/// Reports a usage error of `lnslab train nns`; returns its exit code.
inline int fail_train_nns(const std::string& message) {
    std::fprintf(stderr, "lnslab: error: %s (see 'lnslab train nns --help')\n", printable(message).c_str());
    return kExitUsage;
}

}  // namespace lnslab::native
