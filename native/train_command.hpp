#pragma once
// `lnslab train svm`: trains an SVM-LNS ranking model online, as the paper's pipeline does, on
// scenarios lnslab generates for the map, and writes it as a model file.

#include <cstdint>
#include <string>

#include "lnslab/learn/candidates.hpp"

namespace CLI {
class App;
}

namespace lnslab::native {

/// Options of `lnslab train svm`.
struct TrainSvmOptions {
    std::string map_path;
    int agents = 0;
    std::string setting = "unified";
    std::string base = "random-walk-prob";
    int size = 8;
    int candidates = 20;
    int runs = 6;
    int scenes = 16;
    int validation_scenes = 4;
    int iterations = 100;
    std::uint64_t seed = 0;
    double c = 0.1;
    std::string init = "lns2";
    double init_time_limit = 10.0;
    double run_time_cap = kCandidateReplanCap;
    std::string out_path;
    std::string log_path;
    std::string command;  ///< the whole command line, recorded in the model
};

/// Registers `train svm` under a `train` subcommand of `app`, filling `options` when parsed.
CLI::App& add_train_command(CLI::App& app, TrainSvmOptions& options);

/// Runs `lnslab train svm`; returns the process exit code.
int run_train_svm(const TrainSvmOptions& options);

}  // namespace lnslab::native
