#include "solve_command.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>

#include "cpu_clock.hpp"
#include "exit_codes.hpp"
#include "file_io.hpp"
#include "iteration_log.hpp"
#include "lnslab/check/validator.hpp"
#include "lnslab/io/paths_format.hpp"
#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/learn/neural_runtime.hpp"
#include "lnslab/lns/parameters.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/replan/replanner_registry.hpp"
#include "lnslab/lns/session.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "solve_report.hpp"
#include "steady_clock.hpp"
#include "torch_plugin.hpp"

namespace lnslab::native {
namespace {

std::string progress_text(const Lns& lns) {
    char line[160];
    std::snprintf(line, sizeof line, "lns %8.2f s core  %9lld iterations  delay %lld", lns.core_time(),
                  static_cast<long long>(lns.iterations()), static_cast<long long>(lns.delay()));
    return line;
}

// What the strategy learned, with the map's name and the command that made it.
Status write_learned(const SolveOptions& o, const Lns& lns) {
    nlohmann::ordered_json learned = nlohmann::ordered_json::parse(lns.learned_state(), nullptr, false);
    if (learned.is_discarded() || !learned.is_object()) return Status::error("--save-learned: the strategy wrote no JSON object");
    learned["map"] = std::filesystem::path(o.map_path).stem().string();
    learned["command"] = o.command;
    return write_text_file(o.learned_path, learned.dump(2) + "\n");
}

Status write_result(const SolveOptions& o, const SolveReport& report) {
    if (o.out_path.empty()) return Status::ok();
    return write_text_file(o.out_path, result_json(report).dump(2) + "\n");
}

// The help group of a setting: general ones under "Solver", a part's options under its users.
std::string help_group(const Parameter& p) {
    if (p.part.empty()) return "Solver";
    std::string users;
    for (const std::string_view user : p.used_by) users += (users.empty() ? "" : ", ") + std::string(user);
    const std::string kind = p.part == "strategy" ? "Strategy" : p.part == "replan" ? "Replan solver" : "Initial solver";
    return kind + " options (" + users + ")";
}

template <class Entry>
void list_entries(std::string& out, const char* title, std::span<const Entry> entries) {
    out += std::string("\n") + title + ":\n";
    for (const Entry& e : entries) {
        std::string name(e.name);
        name.resize(std::max<std::size_t>(name.size() + 2, 20), ' ');
        std::string note;
        if constexpr (requires { e.neural; }) note = e.neural ? " (needs a native build with LibTorch)" : "";
        out += "  " + name + std::string(e.description) + note + "\n";
    }
}

// What the registries hold, for the end of the help text.
std::string registry_help() {
    std::string out;
    list_entries(out, "Initial solvers (--init)", initial_solver_registry());
    list_entries(out, "Strategies (--strategy)", strategy_registry());
    list_entries(out, "Replan solvers (--replan)", replanner_registry());
    return out;
}

}  // namespace

CLI::App& add_solve_command(CLI::App& app, SolveOptions& o) {
    CLI::App& cmd = *app.add_subcommand("solve", "Solve a MovingAI instance: initial solution, then anytime LNS");
    cmd.add_option("--map", o.map_path, "MovingAI .map file")->required();
    cmd.add_option("--scen", o.scenario_path, "MovingAI .scen file")->required();
    cmd.add_option("--agents", o.agents, "Use the first K agents of the scenario")->required()->check(positive());
    cmd.add_option("--init-paths", o.init_paths,
                   "Start the LNS from this solution (a --paths file) instead of running an initial solver");
    const std::vector<Parameter> parameters = session_parameters();
    o.settings.assign(parameters.size(), std::string());
    o.given.assign(parameters.size(), 0);
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        const Parameter& p = parameters[i];
        // A text setting (a model) is given as a file whose contents are the value.
        const bool file = p.type == OptionType::kText;
        const std::string help = std::string(p.description) + "; " + (file ? "a file" : describe_option_range(p.spec()));
        cmd.add_option("--" + std::string(p.name), o.settings[i], help)
            ->default_str(p.default_value)
            ->type_name(file ? "FILE" : std::string(option_type_name(p.type)))
            ->group(help_group(p))
            ->each([&o, i](const std::string&) { o.given[i] = 1; });
    }
    cmd.add_option("--out", o.out_path, "Write the result as JSON to this file")->group("Output");
    cmd.add_option("--paths", o.paths_path, "Write the final paths ('Agent i: (x,y)->...') to this file")->group("Output");
    cmd.add_option("--log", o.log_path, "Write one CSV row per LNS iteration to this file")->group("Output");
    cmd.add_option("--save-learned", o.learned_path,
                   "Write what the strategy learned (contextual: its prior, for a later run's --model) to this file")
        ->group("Output");
    cmd.add_flag("--validate,!--no-validate", o.validate, "Check the solution with the independent validator (default on)")
        ->group("Output");
    cmd.footer(registry_help());
    return cmd;
}

namespace {

// Where shipped models are looked for: $LNSLAB_MODELS, else the project's maps/models.
std::filesystem::path models_folder() {
    const char* env = std::getenv("LNSLAB_MODELS");
    return env != nullptr && *env != '\0' ? env : LNSLAB_DEFAULT_MODELS;
}

}  // namespace

Result<SessionConfig> solve_config(const SolveOptions& o, std::vector<OptionFile>& files) {
    SessionConfig config;
    files.clear();
    const std::vector<Parameter> parameters = session_parameters();
    bool time_limit_given = false;
    bool max_iterations_given = false;
    bool replan_given = false;
    for (std::size_t i = 0; i < parameters.size() && i < o.settings.size(); ++i) {
        if (!o.given[i]) continue;
        const std::string_view name = parameters[i].name;
        std::string value = o.settings[i];
        if (parameters[i].type == OptionType::kText) {
            Result<std::string> text = read_text_file(o.settings[i]);
            if (!text.is_ok()) return Status::error("--" + std::string(name) + ": " + text.message());
            value = std::move(text).value();
            files.push_back({std::string(name), o.settings[i]});
        }
        if (Status s = set_parameter(config, name, value); !s.is_ok()) return Status::error("--" + s.message());
        time_limit_given |= name == "time-limit";
        max_iterations_given |= name == "max-iterations";
        replan_given |= name == "replan";
    }
    // An iteration limit alone means no time limit.
    if (max_iterations_given && !time_limit_given) config.lns.time_limit = std::numeric_limits<double>::infinity();
    const StrategyEntry* strategy = find_strategy(config.lns.strategy);
    // A strategy whose setting replans its own way (ori-nns: PBS) unless the user says otherwise.
    if (strategy != nullptr && !strategy->default_replanner.empty() && !replan_given) {
        config.lns.replanner = std::string(strategy->default_replanner);
    }
    if (!o.learned_path.empty() && strategy != nullptr && !strategy->keeps_learned_state) {
        return Status::error("--save-learned: --strategy " + std::string(strategy->name) + " keeps nothing it learns");
    }
    const bool model_given = std::any_of(files.begin(), files.end(), [](const OptionFile& f) { return f.option == kModelOption; });
    if (strategy != nullptr && strategy->learned && !model_given) {
        const std::string map = std::filesystem::path(o.map_path).stem().string();
        const std::filesystem::path shipped = models_folder() / (map + "-" + std::string(strategy->name) + ".json");
        if (!std::filesystem::exists(shipped)) {
            return Status::error("--strategy " + std::string(strategy->name) + " needs a trained model: give --model F (there is no " +
                                 shipped.string() + "; lnslab train " + (strategy->neural ? "nns" : "svm") + " makes one)");
        }
        Result<std::string> text = read_text_file(shipped.string());
        if (!text.is_ok()) return text.status();
        if (Status s = set_parameter(config, kModelOption, text.value()); !s.is_ok()) return s;
        files.push_back({std::string(kModelOption), shipped.string()});
    }
    return config;
}

int run_solve(const SolveOptions& o) {
    std::vector<OptionFile> files;
    Result<SessionConfig> config = solve_config(o, files);
    if (!config.is_ok()) return fail_usage(config.message());
    current_activity() = "reading the map";
    Result<std::string> map_text = read_text_file(o.map_path);
    if (!map_text.is_ok()) return fail_input(map_text.message());
    current_activity() = "reading the scenario";
    Result<std::string> scen_text = read_text_file(o.scenario_path);
    if (!scen_text.is_ok()) return fail_input(scen_text.message());
    // A neural strategy's network runs on LibTorch, finding the weights beside the sidecar.
    std::unique_ptr<NeuralRuntime> neural;
    if (const StrategyEntry* strategy = find_strategy(config.value().lns.strategy); strategy != nullptr && strategy->neural) {
        std::string model_path;
        for (const OptionFile& f : files) {
            if (f.option == kModelOption) model_path = f.path;
        }
        Result<std::unique_ptr<NeuralRuntime>> runtime = torch_runtime_for(model_path);
        if (!runtime.is_ok()) return fail_usage("--strategy " + std::string(strategy->name) + " needs LibTorch: " + runtime.message());
        neural = std::move(runtime).value();
        config.value().lns.neural_runtime = neural.get();
    }
    // Core time is CPU time, so the machine's other work and a stopped process do not use up
    // the budget; not with a network, whose threads would each be counted.
    SampledCpuClock cpu_clock;
    SteadyClock clock;
    const Clock& core_clock = neural ? static_cast<const Clock&>(clock) : cpu_clock;
    Session session(RunClocks(core_clock, clock));
    current_activity() = "loading the instance";
    if (Status s = session.load(map_text.value(), scen_text.value(), o.agents); !s.is_ok()) return fail_input(s.message());
    if (Status s = session.configure(config.value()); !s.is_ok()) {
        // A refused model is a bad input file: name it.
        for (const OptionFile& f : files) {
            const std::string prefix = f.option + ": ";
            if (s.message().rfind(prefix, 0) == 0) return fail_input(f.path + ": " + s.message().substr(prefix.size()));
        }
        return fail_usage(s.message());
    }
    IterationLog log;
    if (!o.log_path.empty()) {
        if (Status s = log.open(o.log_path); !s.is_ok()) return fail_input(s.message());
    }
    const Instance& instance = *session.instance();

    Status started = Status::ok();
    current_activity() = "finding the initial solution";
    if (o.init_paths.empty()) {
        started = session.start();
    } else {
        Result<std::string> text = read_text_file(o.init_paths);
        if (!text.is_ok()) return fail_input(text.message());
        // Options were checked by configure(), so a refusal here is about the file.
        if (Status s = session.start_from_paths_text(text.value()); !s.is_ok()) return fail_input(o.init_paths + ": " + s.message());
    }
    SolveReport report{o, session.config(), instance, session.initial_stats(), started, files};
    if (!started.is_ok()) {
        print_summary(report);
        if (Status s = write_result(o, report); !s.is_ok()) return fail_input(s.message());
        return kExitNoSolution;
    }
    report.initial_sum_of_costs = sum_of_costs(*session.initial_solution());
    const Lns& lns = *session.search();
    current_activity() = "searching (LNS)";
    ProgressLine progress;
    while (!lns.finished()) {
        session.step(std::numeric_limits<double>::infinity(), 1);
        if (log.is_open()) log.write(lns.last_iteration());
        if (const double now = clock.now_seconds(); progress.due(now)) progress.draw(now, progress_text(lns));
    }
    progress.finish();
    if (Status s = log.close(); !s.is_ok()) return fail_input(s.message());

    const Solution& solution = *session.solution();
    current_activity() = "checking and writing the results";
    report.lns = &lns;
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
    if (!o.learned_path.empty()) {
        if (Status s = write_learned(o, lns); !s.is_ok()) return fail_input(s.message());
    }
    if (!violation.ok()) return kExitInvalidSolution;
    if (const Status& failure = lns.strategy_failure(); !failure.is_ok()) {
        // The results of the iterations before the failure are written; the run is not complete.
        std::fprintf(stderr, "lnslab: error: --strategy %s stopped after %lld iterations: %s\n",
                     lns.options().strategy.c_str(), static_cast<long long>(lns.iterations()),
                     printable(failure.message()).c_str());
        return kExitNoSolution;
    }
    return kExitOk;
}

}  // namespace lnslab::native
