#pragma once
// `lnslab solve`: load an instance, find an initial solution, improve it by LNS, check it, report it.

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
    std::string init = "lns2";
    std::string init_paths;
    double init_time_limit = 10.0;
    std::string strategy = "random-walk-prob";
    int neighborhood_size = 8;
    double time_limit = 60.0;
    bool time_limit_given = false;
    std::int64_t max_iterations = -1;
    std::string accept = "non-worsening";
    std::string replan = "pp";
    int pbs_node_limit = 1000;
    double pbs_time_cap = 0.6;
    std::string clock = "core";
    double adaptive_reaction = 0.01;
    double adaptive_decay = 0.01;
    std::string out_path;
    std::string paths_path;
    std::string log_path;
    bool validate = true;
};

/// Registers the `solve` subcommand on `app`, filling `options` when parsed.
CLI::App& add_solve_command(CLI::App& app, SolveOptions& options);

/// Runs `lnslab solve`; returns the process exit code.
int run_solve(const SolveOptions& options);

}  // namespace lnslab::native
