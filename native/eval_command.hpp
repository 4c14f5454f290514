#pragma once
// `lnslab eval PLAN`: runs an evaluation plan locally (--jobs N), estimates it (--dry-run), or
// runs it on Slurm (--slurm, then --collect; --status; --task is what each array task runs).

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace lnslab::native {

/// Options of `lnslab eval`.
struct EvalOptions {
    std::string plan;
    std::string run_dir;           ///< overrides the plan's
    int jobs = 1;
    bool dry_run = false;
    bool retry_failed = false;     ///< failed runs get their attempts back
    long long memory_cap_mib = -1; ///< overrides the plan's when ≥ 0
    std::string lnslab;            ///< solver binary; default this executable
    bool slurm = false;
    int chunk = 0;
    std::vector<std::string> sbatch_args;
    bool no_submit = false;
    bool collect = false;
    bool status = false;
    int task = -1;
    std::string task_list;
};

/// Registers the `eval` subcommand on `app`, filling `options` when parsed.
CLI::App& add_eval_command(CLI::App& app, EvalOptions& options);

/// Runs `lnslab eval`; returns the process exit code.
int run_eval(const EvalOptions& options);

}  // namespace lnslab::native
