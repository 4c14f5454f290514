#pragma once
// `lnslab solve`: load an instance, find an initial solution, improve it by LNS, check it, report it.

#include <string>
#include <vector>

#include "lnslab/lns/session_config.hpp"

namespace CLI {
class App;
}

namespace lnslab::native {

/// Options of `lnslab solve`. Solver settings are not fields here: every setting the core lists
/// (session_parameters()) becomes a `--name` flag, collected in `settings` and applied to the
/// core's default configuration. A text setting (e.g. --model) names a file whose contents are
/// the value.
struct SolveOptions {
    std::string map_path;
    std::string scenario_path;
    int agents = 0;
    std::string init_paths;
    std::string out_path;
    std::string paths_path;
    std::string log_path;
    std::string learned_path;  ///< where to write what the strategy learned (empty: nowhere)
    std::string command;       ///< the command line, recorded in that file
    bool validate = true;
    /// Text given for each setting, index-aligned with session_parameters().
    std::vector<std::string> settings;
    /// Whether each setting was given.
    std::vector<char> given;
};

/// Registers the `solve` subcommand on `app`, filling `options` when parsed.
CLI::App& add_solve_command(CLI::App& app, SolveOptions& options);

/// The file a text setting's value was read from.
struct OptionFile {
    std::string option;  ///< setting name, e.g. "model"
    std::string path;
};

/// The configuration `options` ask for: the core's defaults with the given settings applied (an
/// iteration limit alone lifts the time limit), text settings read from the files they name
/// (listed in `files`). A learned strategy without --model gets its shipped model for the map,
/// <models folder>/<map name>-<strategy>.json, where the folder is $LNSLAB_MODELS or the
/// project's maps/models. Fails naming the first bad setting or unreadable file.
Result<SessionConfig> solve_config(const SolveOptions& options, std::vector<OptionFile>& files);

/// Runs `lnslab solve`; returns the process exit code.
int run_solve(const SolveOptions& options);

}  // namespace lnslab::native
