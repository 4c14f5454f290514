// lnslab: anytime MAPF by large neighborhood search, from the command line.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <new>
#include <string>

#include "collect_command.hpp"
#include "eval_command.hpp"
#include "exit_codes.hpp"
#include "gen_command.hpp"
#include "nns_train_command.hpp"
#include "report_command.hpp"
#include "solve_command.hpp"
#include "train_command.hpp"

int main(int argc, char** argv) {
    using namespace lnslab::native;
    CLI::App app("lnslab: anytime multi-agent path finding by large neighborhood search", "lnslab");
    app.require_subcommand(1);
    SolveOptions solve;
    GenMapOptions gen_map;
    GenScenarioOptions gen_scenario;
    EvalOptions eval;
    ReportOptions report;
    CLI::App& solve_cmd = add_solve_command(app, solve);
    CLI::App& gen_cmd = add_gen_command(app, gen_map, gen_scenario);
    CLI::App& eval_cmd = add_eval_command(app, eval);
    CLI::App& report_cmd = add_report_command(app, report);
    std::string command_line;  // recorded in the files that trainings and --save-learned write
    for (int i = 0; i < argc; ++i) command_line += (i == 0 ? "lnslab" : std::string(" ") + argv[i]);
    solve.command = command_line;
    TrainSvmOptions train_svm;
    train_svm.command = command_line;
    CLI::App& train_cmd = add_train_command(app, train_svm);
    TrainNnsOptions train_nns;
    train_nns.command = command_line;
    CLI::App& train_nns_cmd = add_train_nns_command(train_cmd, train_nns);
    CollectOptions collect;
    CLI::App& collect_cmd = add_collect_command(app, collect);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "lnslab: error: %s (see 'lnslab --help')\n", printable(e.what()).c_str());
        return kExitUsage;
    }
    // The core reports its errors as values; an allocation that fails (a huge instance, a
    // `ulimit -v`) is the one exception that can reach here.
    try {
        if (solve_cmd.parsed()) return run_solve(solve);
        if (eval_cmd.parsed()) return run_eval(eval);
        if (report_cmd.parsed()) return run_report(report);
        if (collect_cmd.parsed()) return run_collect(collect);
        if (train_nns_cmd.parsed()) return run_train_nns(train_nns);
        if (train_cmd.parsed()) return run_train_svm(train_svm);
        if (gen_cmd.parsed()) {
            if (gen_cmd.get_subcommand("map")->parsed()) return run_gen_map(gen_map);
            return run_gen_scenario(gen_scenario);
        }
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "lnslab: error: out of memory while %s\n", current_activity());
        return kExitNoSolution;
    }
    return kExitUsage;
}
