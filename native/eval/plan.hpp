#pragma once
// An evaluation plan: the grid of `lnslab solve` runs behind the paper's tables (maps × agent
// counts × scenarios × initial solvers × seeds for the fixed initial states; × methods × sizes ×
// time limits for the LNS cells), read from a JSON file. The format is documented in
// bench/plans/README.md.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lnslab/base/status.hpp"

namespace lnslab::native {

/// `--name value` pairs passed through to `lnslab solve`; an empty value is a bare flag.
using SolveOptionList = std::vector<std::pair<std::string, std::string>>;

/// One benchmark map with the agent counts and scenarios it is run at.
struct PlanMap {
    std::string name;                ///< e.g. "den520d": names cells and tables
    std::string map_path;            ///< absolute path of the .map file
    std::string scenario_pattern;    ///< absolute path with "{scenario}" standing for the number
    std::vector<int> agents;         ///< agent counts, ascending
    std::vector<int> scenarios;      ///< scenario numbers

    /// The scenario file of number `scenario`.
    std::string scenario_path(int scenario) const;
};

/// One method: a strategy with its options, run once per neighborhood size.
struct PlanMethod {
    std::string name;                ///< e.g. "RW": names cells and table rows
    std::string strategy;            ///< a strategy registry name
    std::vector<int> sizes;          ///< one cell per size; empty: the strategy chooses sizes
    std::string replan;              ///< a replan solver registry name
    SolveOptionList options;         ///< the plan's options, then the method's (later ones win)
    std::string profile;             ///< passed as `--profile X` when not empty
};

/// How the fixed initial states are found.
struct PlanInitial {
    std::vector<std::string> solvers;  ///< initial solver registry names
    double time_limit_s = 10.0;        ///< `--init-time-limit`
    SolveOptionList options;           ///< more `lnslab solve` options for the initial solve
    std::string profile;               ///< passed as `--profile X` when not empty
};

/// A whole plan.
struct Plan {
    std::string name;                ///< names the default run folder (runs/<name>)
    std::string file;                ///< the plan file, absolute
    std::string run_dir;             ///< absolute
    std::vector<PlanMap> maps;
    PlanInitial initial;
    std::vector<PlanMethod> methods;
    std::vector<double> time_limits_s;
    std::vector<std::uint64_t> seeds;
    std::int64_t memory_cap_mib = 2048;  ///< RLIMIT_AS of every run; 0: none
    double guard_factor = 2.0;           ///< wall-clock guard: factor × budget + slack
    double guard_slack_s = 60.0;
    int retries = 2;                     ///< further attempts after a failure
    /// A hold-up of lnslab eval itself longer than this (seconds; 0: never) means the machine
    /// stalled, and the runs' clocks may have counted the stall: the runs in flight run again.
    double stall_limit_s = 1.0;

    /// Attempts a run may use in all.
    int max_attempts() const { return 1 + retries; }
};

/// `text` with every "{map}" replaced by `map_name`: in the map and scenario file patterns and in
/// the methods' option values (e.g. "maps/models/{map}-contextual.json").
std::string with_map_name(std::string text, const std::string& map_name);

/// Where the plan's relative paths start and what the environment says.
struct PlanContext {
    std::string plan_file;           ///< as given on the command line
    std::string maps_env;            ///< $LNSLAB_MAPS, empty when unset
    std::string default_maps;        ///< the build's default maps folder
    std::string working_dir;         ///< where relative run folders and $LNSLAB_MAPS start
};

/// Parses plan `text` (JSON). Every name, option and value is checked against the core's
/// registries and parameters, so a plan that parses runs; the message names the bad field.
Result<Plan> parse_plan(const std::string& text, const PlanContext& context);

/// Fails naming the first map or scenario file of `plan` that does not exist (before a run, so a
/// wrong maps folder is one message rather than a database of failed runs).
Status check_plan_files(const Plan& plan);

/// Reads and parses the plan file `context.plan_file`.
Result<Plan> load_plan(const PlanContext& context);

}  // namespace lnslab::native
