#pragma once
// `lnslab solve`: load an instance, find a solution, check it, report it.

#include <cstdint>
#include <string>

namespace CLI {
class App;
}

namespace lnslab::native {

/// Options of `lnslab solve`.
struct SolveOptions {
    std::string map_path;
    std::string scenario_path;
    int agents = 0;
    std::uint64_t seed = 0;
    std::string init = "pp";
    double init_time_limit = 10.0;
    std::string out_path;
    std::string paths_path;
    bool validate = true;
};

/// Registers the `solve` subcommand on `app`, filling `options` when parsed.
CLI::App& add_solve_command(CLI::App& app, SolveOptions& options);

/// Runs `lnslab solve`; returns the process exit code.
int run_solve(const SolveOptions& options);

}  // namespace lnslab::native
