#include "eval_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "eval/command_output.hpp"
#include "eval/local_runner.hpp"
#include "eval/plan_estimate.hpp"
#include "eval/run_lock.hpp"
#include "eval/slurm_collect.hpp"
#include "eval/slurm_submit.hpp"
#include "eval/slurm_task.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"

#ifndef LNSLAB_DEFAULT_MAPS
#define LNSLAB_DEFAULT_MAPS "../shared/maps"
#endif

namespace lnslab::native {
namespace {

namespace fs = std::filesystem;

// Exit code when runs are left that did not finish (failed for good, not run or interrupted).
constexpr int kExitIncomplete = 1;

int fail(const std::string& message) {
    std::fprintf(stderr, "lnslab: error: %s\n", message.c_str());
    return kExitUsage;
}

std::string this_executable() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("lnslab") : self.string();
}

std::string database_path(const Plan& plan) { return (fs::path(plan.run_dir) / "results.sqlite").string(); }

Result<Plan> plan_for(const EvalOptions& o) {
    PlanContext context;
    context.plan_file = o.plan;
    const char* maps = std::getenv("LNSLAB_MAPS");
    context.maps_env = maps != nullptr ? maps : "";
    context.default_maps = LNSLAB_DEFAULT_MAPS;
    context.working_dir = fs::current_path().string();
    Result<Plan> plan = load_plan(context);
    if (!plan.is_ok()) return plan;
    if (!o.run_dir.empty()) plan.value().run_dir = fs::absolute(o.run_dir).lexically_normal().string();
    if (o.memory_cap_mib >= 0) plan.value().memory_cap_mib = o.memory_cap_mib;
    return plan;
}

// The stored rows, or none when the database does not exist yet (nothing is created).
std::vector<CellRow> stored_rows(const Plan& plan) {
    if (!fs::exists(database_path(plan))) return {};
    Result<ResultDb> db = ResultDb::open(database_path(plan), true);
    if (!db.is_ok()) return {};
    Result<std::vector<CellRow>> rows = db.value().rows();
    return rows.is_ok() ? std::move(rows).value() : std::vector<CellRow>();
}

int run_dry(const Plan& plan, const std::vector<Cell>& cells, int jobs) {
    std::fputs(dry_run_text(plan, estimate_plan(cells, stored_rows(plan)), jobs).c_str(), stdout);
    return kExitOk;
}

int run_status(const Plan& plan, const std::vector<Cell>& cells) {
    std::fputs(slurm_status_text(plan, cells, stored_rows(plan)).c_str(), stdout);
    return kExitOk;
}

// A plan with profiles needs a solver that has --profile: better one message now than every
// run failing on it.
Status check_profile_support(const Plan& plan, const std::string& lnslab) {
    bool profiles = !plan.initial.profile.empty();
    for (const PlanMethod& m : plan.methods) profiles |= !m.profile.empty();
    if (!profiles) return Status::ok();
    const CommandOutput help = capture_command({lnslab, "solve", "--help"});
    if (help.output.find("--profile") != std::string::npos) return Status::ok();
    return Status::error("the plan sets a profile, but '" + lnslab + " solve' has no --profile option");
}

// Opens the database under the run folder's lock, with rows for every cell of the plan.
struct OpenRun {
    RunLock lock;
    ResultDb db;
};

Result<OpenRun> open_run(const Plan& plan, const std::vector<Cell>& cells) {
    Result<RunLock> lock = RunLock::acquire(plan.run_dir);
    if (!lock.is_ok()) return lock.status();
    Result<ResultDb> db = ResultDb::open(database_path(plan));
    if (!db.is_ok()) return db.status();
    if (Status s = db.value().sync_cells(cells); !s.is_ok()) return s;
    return OpenRun{std::move(lock).value(), std::move(db).value()};
}

int run_collect(const Plan& plan, ResultDb& db) {
    Result<CollectSummary> summary = collect_slurm(plan, db);
    if (!summary.is_ok()) return fail(summary.message());
    std::printf("collected %d new result lines from %d files into %s", summary.value().lines, summary.value().files,
                database_path(plan).c_str());
    if (summary.value().unknown > 0) std::printf(" (%d for runs this plan does not have, ignored)", summary.value().unknown);
    std::printf("\n");
    return kExitOk;
}

int run_submit(const Plan& plan, const std::vector<Cell>& cells, ResultDb& db, const EvalOptions& o, const std::string& lnslab) {
    if (int code = run_collect(plan, db); code != kExitOk) return code;
    SlurmSubmitOptions options;
    options.chunk = o.chunk;
    options.lnslab = lnslab;
    options.sbatch_args = o.sbatch_args;
    options.submit = !o.no_submit;
    if (o.memory_cap_mib >= 0) options.eval_args = {"--memory-cap", std::to_string(o.memory_cap_mib)};
    if (!o.lnslab.empty()) options.eval_args.insert(options.eval_args.end(), {"--lnslab", lnslab});
    Result<std::vector<SlurmArray>> arrays = submit_slurm(plan, cells, db, options);
    if (!arrays.is_ok()) return fail(arrays.message());
    if (arrays.value().empty()) std::printf("nothing to submit: every run is done or failed for good\n");
    for (const SlurmArray& a : arrays.value()) {
        std::printf("%s: %d %s in %d tasks of up to %d min, %s%s\n", a.script.c_str(), a.cells,
                    a.kind == "initial" ? "initial states" : "LNS cells", a.tasks, a.minutes,
                    a.job_id.empty() ? "not submitted" : "job ", a.job_id.c_str());
    }
    if (!arrays.value().empty() && !o.no_submit) {
        std::printf("when the jobs have ended: lnslab eval %s --run-dir %s --collect\n", plan.file.c_str(), plan.run_dir.c_str());
    }
    return kExitOk;
}

int run_here(const Plan& plan, const std::vector<Cell>& cells, ResultDb& db, int jobs, const std::string& lnslab) {
    LocalRunOptions options;
    options.jobs = jobs;
    options.lnslab = lnslab;
    options.terminal = isatty(STDERR_FILENO) != 0;
    Result<LocalRunSummary> summary = run_local(plan, cells, db, options);
    if (!summary.is_ok()) return fail(summary.message());
    const LocalRunSummary& s = summary.value();
    std::printf("%d of %d runs done; results in %s\n", s.done, s.total, database_path(plan).c_str());
    if (s.stop_signal != 0) {
        std::printf("stopped by signal %d: the runs in flight are marked interrupted; run the plan again to go on\n", s.stop_signal);
        return 128 + s.stop_signal;
    }
    if (s.not_done > 0) {
        std::printf("%d runs are not done (failed for good or without an initial state): see the database\n", s.not_done);
        return kExitIncomplete;
    }
    return kExitOk;
}

}  // namespace

CLI::App& add_eval_command(CLI::App& app, EvalOptions& o) {
    CLI::App& cmd = *app.add_subcommand("eval", "Run an evaluation plan: fixed initial states, one lnslab solve per cell, results in SQLite");
    cmd.add_option("plan", o.plan, "The plan (JSON; see bench/plans/README.md)")->required();
    cmd.add_option("--run-dir", o.run_dir, "Run folder (database, initial states, logs); default the plan's run_dir or runs/<name>");
    cmd.add_option("--jobs,-j", o.jobs, "Runs at once on this machine")->check(positive())->capture_default_str();
    cmd.add_flag("--dry-run", o.dry_run, "Print the number of runs and the estimated core hours, run nothing");
    cmd.add_flag("--retry-failed", o.retry_failed,
                 "Give runs that failed (failed, crashed, timeout, oom) all their attempts again, e.g. after fixing the cause");
    cmd.add_option("--memory-cap", o.memory_cap_mib, "Address-space cap of every run in MiB (0: none); default the plan's")
        ->check(CLI::NonNegativeNumber);
    cmd.add_option("--lnslab", o.lnslab, "The lnslab binary the runs use (default: this one)");
    cmd.add_flag("--slurm", o.slurm, "Write sbatch array scripts for what is left and submit them")->group("Slurm");
    cmd.add_option("--chunk", o.chunk, "Runs per array task (default: about ten minutes of work)")->check(positive())->group("Slurm");
    cmd.add_option("--sbatch-arg", o.sbatch_args, "One more sbatch argument (repeatable), e.g. --sbatch-arg=--partition=long")
        ->group("Slurm");
    cmd.add_flag("--no-submit", o.no_submit, "With --slurm: write the scripts only")->group("Slurm");
    cmd.add_flag("--collect", o.collect, "Merge the Slurm tasks' result files into the database")->group("Slurm");
    cmd.add_flag("--status", o.status, "Summarise the Slurm submissions (squeue, sacct) and the database")->group("Slurm");
    cmd.add_option("--task", o.task, "Run task K of --task-list (what each array task runs)")->group("Slurm");
    cmd.add_option("--task-list", o.task_list, "The task list of a submission")->group("Slurm");
    return cmd;
}

int run_eval(const EvalOptions& o) {
    const int modes = o.dry_run + o.slurm + o.collect + o.status + (o.task >= 0);
    if (modes > 1) return fail("--dry-run, --slurm, --collect, --status and --task exclude each other (see 'lnslab eval --help')");
    if ((o.task >= 0) != !o.task_list.empty()) return fail("--task and --task-list go together");
    Result<Plan> plan = plan_for(o);
    if (!plan.is_ok()) return fail(plan.message());
    const std::vector<Cell> cells = expand_cells(plan.value());
    const std::string lnslab = o.lnslab.empty() ? this_executable() : fs::absolute(o.lnslab).string();
    if (o.dry_run) return run_dry(plan.value(), cells, o.jobs);
    if (o.task >= 0) return run_slurm_task(plan.value(), o.task_list, o.task, lnslab);
    if (o.status) return run_status(plan.value(), cells);
    if (!o.collect) {
        if (Status s = check_plan_files(plan.value()); !s.is_ok()) return fail(o.plan + ": " + s.message());
        if (Status s = check_profile_support(plan.value(), lnslab); !s.is_ok()) return fail(o.plan + ": " + s.message());
    }
    Result<OpenRun> run = open_run(plan.value(), cells);
    if (!run.is_ok()) return fail(run.message());
    ResultDb& db = run.value().db;
    if (o.retry_failed && !o.collect) {
        Result<long long> reset = db.grant_fresh_attempts();
        if (!reset.is_ok()) return fail(reset.message());
        std::printf("%lld failed runs get their attempts again\n", reset.value());
    }
    if (o.collect) return run_collect(plan.value(), db);
    if (o.slurm) return run_submit(plan.value(), cells, db, o, lnslab);
    return run_here(plan.value(), cells, db, o.jobs, lnslab);
}

}  // namespace lnslab::native
