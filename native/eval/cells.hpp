#pragma once
// The runs a plan asks for: one fixed initial state per (map, agents, scenario, initial solver,
// seed), solved once with `--time-limit 0`, and one LNS cell per (that state, method, size, time
// limit) starting from it with `--init-paths`. Each run is its own `lnslab solve` process.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "plan.hpp"

namespace lnslab::native {

enum class CellKind { kInitial, kLns };

/// One `lnslab solve` run of a plan.
struct Cell {
    std::string key;               ///< unique and stable, e.g. "lns/den520d/a700/s1/seed0/lns2/RW/m8/t60"
    int ordinal = 0;               ///< position in the plan: the report lists maps and methods in this order
    CellKind kind = CellKind::kLns;
    std::string map;
    int agents = 0;
    int scenario = 0;
    std::uint64_t seed = 0;
    std::string init_solver;
    std::string method;            ///< LNS cells only, as the rest of this block
    std::string strategy;
    std::string replan;
    std::optional<int> size;       ///< none: the strategy's own sizes (or the default M)
    double time_limit_s = 0.0;
    std::string variant;           ///< the method's options and profile, to pair PP with PBS runs
    std::string initial_key;       ///< the initial state an LNS cell starts from
    /// The solve arguments that define the run (no file names): a stored row whose settings
    /// differ was made by another plan and is run again.
    std::string settings;
    double guard_s = 0.0;          ///< the wall-clock guard: killed after this many seconds
    double estimate_s = 0.0;       ///< expected core seconds, for --dry-run and the ETA
};

/// The files of one run under the plan's run folder.
struct CellFiles {
    std::string result;            ///< the solve's --out JSON
    std::string log;               ///< its stdout and stderr
    std::string paths;             ///< initial states: the stored solution
    std::string paths_partial;     ///< initial states: written here, renamed to `paths` when done
};

/// Every run of `plan`: the initial states first, then the LNS cells, in plan order.
std::vector<Cell> expand_cells(const Plan& plan);

/// The files of `cell` under `plan.run_dir`.
CellFiles cell_files(const Plan& plan, const Cell& cell);

/// The full command line of `cell` with `lnslab` as the program, e.g. {lnslab, "solve", "--map", ...}.
std::vector<std::string> solve_command(const Plan& plan, const Cell& cell, const std::string& lnslab);

/// `argv` as one shell-quoted line, for the database and for people.
std::string command_line_text(const std::vector<std::string>& argv);

}  // namespace lnslab::native
