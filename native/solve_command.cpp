#include "solve_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <limits>

#include "exit_codes.hpp"
#include "file_io.hpp"
#include "iteration_log.hpp"
#include "lnslab/paths_format.hpp"
#include "lnslab/session.hpp"
#include "lnslab/validator.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "solve_report.hpp"
#include "steady_clock.hpp"

namespace lnslab::native {
namespace {

SessionConfig session_config(const SolveOptions& o) {
    SessionConfig config;
    config.initial_solver = *parse_initial_solver(o.init);
    config.initial_time_limit = o.init_time_limit;
    config.seed = o.seed;
    LnsOptions& lns = config.lns;
    lns.strategy = *parse_strategy(o.strategy);
    lns.strategy_options.adaptive_reaction = o.adaptive_reaction;
    lns.strategy_options.adaptive_decay = o.adaptive_decay;
    lns.neighborhood_size = o.neighborhood_size;
    lns.replanner = *parse_replanner(o.replan);
    lns.pbs.node_limit = o.pbs_node_limit;
    lns.pbs.time_cap = o.pbs_time_cap;
    lns.acceptance = *parse_acceptance(o.accept);
    lns.budget_clock = *parse_budget_clock(o.clock);
    // An iteration limit alone means no time limit.
    const bool only_iterations = o.max_iterations >= 0 && !o.time_limit_given;
    lns.time_limit = only_iterations ? std::numeric_limits<double>::infinity() : o.time_limit;
    lns.max_iterations = o.max_iterations;
    return config;
}

std::string progress_text(const Lns& lns) {
    char line[160];
    std::snprintf(line, sizeof line, "lns %8.2f s core  %9lld iterations  delay %lld", lns.core_time(),
                  static_cast<long long>(lns.iterations()), static_cast<long long>(lns.delay()));
    return line;
}

Status write_result(const SolveOptions& o, const SolveReport& report) {
    if (o.out_path.empty()) return Status::ok();
    return write_text_file(o.out_path, result_json(report).dump(2) + "\n");
}

}  // namespace

CLI::App& add_solve_command(CLI::App& app, SolveOptions& o) {
    CLI::App& cmd = *app.add_subcommand("solve", "Solve a MovingAI instance: initial solution, then anytime LNS");
    cmd.add_option("--map", o.map_path, "MovingAI .map file")->required();
    cmd.add_option("--scen", o.scenario_path, "MovingAI .scen file")->required();
    cmd.add_option("--agents", o.agents, "Use the first K agents of the scenario")->required()->check(positive());
    cmd.add_option("--seed", o.seed, "Random seed")->capture_default_str();
    cmd.add_option("--init", o.init, "Initial solver")->check(one_of(initial_solver_names()))->capture_default_str();
    cmd.add_option("--init-paths", o.init_paths,
                   "Start the LNS from this solution (a --paths file) instead of running an initial solver");
    cmd.add_option("--init-time-limit", o.init_time_limit, "Seconds for the initial solver")
        ->check(positive())
        ->capture_default_str();
    cmd.add_option("--strategy", o.strategy, "Neighborhood selection")
        ->check(one_of(strategy_names()))
        ->capture_default_str();
    cmd.add_option("--neighborhood-size", o.neighborhood_size, "Agents replanned per iteration (M)")
        ->check(positive())
        ->capture_default_str();
    cmd.add_option("--time-limit", o.time_limit, "LNS seconds on --clock (0: initial solution only)")
        ->check(CLI::Range(0.0, 1e9))
        ->capture_default_str()
        ->each([&o](const std::string&) { o.time_limit_given = true; });
    cmd.add_option("--max-iterations", o.max_iterations, "Stop after this many LNS iterations (alone: no time limit)")
        ->check(CLI::Range(std::int64_t{0}, std::numeric_limits<std::int64_t>::max()));
    cmd.add_option("--accept", o.accept, "Accept a replanned neighborhood when its cost is lower (strict) or not higher")
        ->check(one_of(acceptance_names()))
        ->capture_default_str();
    cmd.add_option("--replan", o.replan, "Replan solver: prioritized planning or priority-based search")
        ->check(one_of(replanner_names()))
        ->capture_default_str();
    cmd.add_option("--pbs-node-limit", o.pbs_node_limit, "PBS: priority-tree nodes per replan before giving up")
        ->check(positive())
        ->capture_default_str();
    cmd.add_option("--pbs-time-cap", o.pbs_time_cap, "PBS: seconds per replan before giving up")
        ->check(positive())
        ->capture_default_str();
    cmd.add_option("--clock", o.clock, "What --time-limit counts: core (selection + replanning) or wall time")
        ->check(one_of(budget_clock_names()))
        ->capture_default_str();
    cmd.add_option("--adaptive-reaction", o.adaptive_reaction, "Adaptive: reaction factor r")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd.add_option("--adaptive-decay", o.adaptive_decay, "Adaptive: decay factor d")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd.add_option("--out", o.out_path, "Write the result as JSON to this file");
    cmd.add_option("--paths", o.paths_path, "Write the final paths ('Agent i: (x,y)->...') to this file");
    cmd.add_option("--log", o.log_path, "Write one CSV row per LNS iteration to this file");
    cmd.add_flag("--validate,!--no-validate", o.validate, "Check the solution with the independent validator (default on)");
    return cmd;
}

int run_solve(const SolveOptions& o) {
    Result<std::string> map_text = read_text_file(o.map_path);
    if (!map_text.is_ok()) return fail_input(map_text.message());
    Result<std::string> scen_text = read_text_file(o.scenario_path);
    if (!scen_text.is_ok()) return fail_input(scen_text.message());
    SteadyClock clock;
    Session session(clock);
    if (Status s = session.load(map_text.value(), scen_text.value(), o.agents); !s.is_ok()) return fail_input(s.message());
    if (Status s = session.configure(session_config(o)); !s.is_ok()) return fail_input(s.message());
    IterationLog log;
    if (!o.log_path.empty()) {
        if (Status s = log.open(o.log_path); !s.is_ok()) return fail_input(s.message());
    }
    const Instance& instance = *session.instance();

    Status started = Status::ok();
    if (o.init_paths.empty()) {
        started = session.start();
    } else {
        Result<std::string> text = read_text_file(o.init_paths);
        if (!text.is_ok()) return fail_input(text.message());
        // Options were checked by configure(), so a refusal here is about the file.
        if (Status s = session.start_from_paths_text(text.value()); !s.is_ok()) return fail_input(o.init_paths + ": " + s.message());
    }
    SolveReport report{o, instance, session.initial_stats(), started};
    if (!started.is_ok()) {
        print_summary(report);
        if (Status s = write_result(o, report); !s.is_ok()) return fail_input(s.message());
        return kExitNoSolution;
    }
    report.initial_sum_of_costs = sum_of_costs(*session.initial_solution());
    const Lns& lns = *session.search();
    ProgressLine progress;
    while (!lns.finished()) {
        session.step(std::numeric_limits<double>::infinity(), 1);
        if (log.is_open()) log.write(lns.last_iteration());
        if (const double now = clock.now_seconds(); progress.due(now)) progress.draw(now, progress_text(lns));
    }
    progress.finish();
    if (Status s = log.close(); !s.is_ok()) return fail_input(s.message());

    const Solution& solution = *session.solution();
    report.lns = lns.iterations() > 0 ? &lns : nullptr;
    report.solution = &solution;
    Violation violation;
    if (o.validate) {
        violation = validate_solution(instance, solution);
        report.violation = &violation;
    }
    print_summary(report);
    if (Status s = write_result(o, report); !s.is_ok()) return fail_input(s.message());
    if (!o.paths_path.empty()) {
        if (Status s = write_text_file(o.paths_path, write_paths(instance.grid(), solution)); !s.is_ok()) {
            return fail_input(s.message());
        }
    }
    return violation.ok() ? kExitOk : kExitInvalidSolution;
}

}  // namespace lnslab::native
