#include "solve_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "exit_codes.hpp"
#include "file_io.hpp"
#include "option_checks.hpp"
#include "lnslab/instance.hpp"
#include "lnslab/paths_format.hpp"
#include "lnslab/prioritized_planning.hpp"
#include "lnslab/validator.hpp"
#include "steady_clock.hpp"

namespace lnslab::native {
namespace {

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string hex(std::uint64_t value) {
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
    return buffer;
}

}  // namespace

CLI::App& add_solve_command(CLI::App& app, SolveOptions& o) {
    CLI::App& cmd = *app.add_subcommand("solve", "Solve a MovingAI instance and report the solution");
    cmd.add_option("--map", o.map_path, "MovingAI .map file")->required();
    cmd.add_option("--scen", o.scenario_path, "MovingAI .scen file")->required();
    cmd.add_option("--agents", o.agents, "Use the first K agents of the scenario")->required()->check(positive());
    cmd.add_option("--seed", o.seed, "Random seed")->capture_default_str();
    cmd.add_option("--init", o.init, "Initial solver")->check(CLI::IsMember({"pp"}))->capture_default_str();
    cmd.add_option("--init-time-limit", o.init_time_limit, "Seconds for the initial solver")
        ->check(positive())
        ->capture_default_str();
    cmd.add_option("--out", o.out_path, "Write the result as JSON to this file");
    cmd.add_option("--paths", o.paths_path, "Write the paths ('Agent i: (x,y)->...') to this file");
    cmd.add_flag("--validate,!--no-validate", o.validate, "Check the solution with the independent validator (default on)");
    return cmd;
}

int run_solve(const SolveOptions& o) {
    Result<std::string> map_text = read_text_file(o.map_path);
    if (!map_text.is_ok()) return fail_input(map_text.message());
    Result<std::string> scen_text = read_text_file(o.scenario_path);
    if (!scen_text.is_ok()) return fail_input(scen_text.message());
    Result<Instance> loaded = load_instance(map_text.value(), scen_text.value(), o.agents);
    if (!loaded.is_ok()) {
        return fail_input(loaded.message());
    }
    const Instance& instance = loaded.value();

    SteadyClock clock;
    Rng rng(o.seed);
    Solution solution;
    InitialSolveStats init_stats;
    const Status solved = solve_prioritized(instance, rng, Deadline(clock, o.init_time_limit), solution, init_stats);

    Violation violation;
    if (solved.is_ok() && o.validate) violation = validate_solution(instance, solution);
    const std::int64_t soc = solved.is_ok() ? sum_of_costs(solution) : -1;
    const std::int64_t delay = solved.is_ok() ? soc - instance.sum_of_distances() : -1;
    const Grid& grid = instance.grid();

    std::printf("instance        %s / %s, %d agents (%dx%d map, %d free cells)\n", file_name(o.map_path).c_str(),
                file_name(o.scenario_path).c_str(), instance.agent_count(), grid.width(), grid.height(),
                grid.free_cell_count());
    std::printf("seed            %llu\n", static_cast<unsigned long long>(o.seed));
    std::printf("sum of dists    %lld\n", static_cast<long long>(instance.sum_of_distances()));
    if (solved.is_ok()) {
        std::printf("initial (%s)    %.3f s, %d priority order%s, %.1f us per agent planned\n", o.init.c_str(),
                    init_stats.seconds, init_stats.attempts, init_stats.attempts == 1 ? "" : "s",
                    1e6 * init_stats.seconds / static_cast<double>(std::max<std::int64_t>(1, init_stats.planner.calls)));
        std::printf("sum of costs    %lld\n", static_cast<long long>(soc));
        std::printf("delay           %lld\n", static_cast<long long>(delay));
        std::printf("valid           %s\n", !o.validate ? "not checked" : violation.ok() ? "yes" : violation.message.c_str());
    } else {
        std::printf("initial (%s)    failed after %.3f s: %s\n", o.init.c_str(), init_stats.seconds, solved.message().c_str());
    }

    if (!o.out_path.empty()) {
        nlohmann::ordered_json j;
        j["map"] = o.map_path;
        j["scen"] = o.scenario_path;
        j["agents"] = instance.agent_count();
        j["seed"] = o.seed;
        j["sum_of_distances"] = instance.sum_of_distances();
        nlohmann::ordered_json init;
        init["solver"] = o.init;
        init["solved"] = solved.is_ok();
        init["sum_of_costs"] = solved.is_ok() ? nlohmann::ordered_json(soc) : nlohmann::ordered_json(nullptr);
        init["delay"] = solved.is_ok() ? nlohmann::ordered_json(delay) : nlohmann::ordered_json(nullptr);
        init["time_s"] = init_stats.seconds;
        init["attempts"] = init_stats.attempts;
        init["planner_calls"] = init_stats.planner.calls;
        init["planner_expansions"] = init_stats.planner.expansions;
        if (!solved.is_ok()) init["error"] = solved.message();
        j["initial"] = init;
        j["valid"] = solved.is_ok() && o.validate ? nlohmann::ordered_json(violation.ok()) : nlohmann::ordered_json(nullptr);
        if (!violation.ok()) j["validation_error"] = violation.message;
        if (solved.is_ok()) j["solution_hash"] = hex(solution_hash(solution));
        if (Status s = write_text_file(o.out_path, j.dump(2) + "\n"); !s.is_ok()) return fail_input(s.message());
    }
    if (!o.paths_path.empty() && solved.is_ok()) {
        if (Status s = write_text_file(o.paths_path, write_paths(grid, solution)); !s.is_ok()) return fail_input(s.message());
    }
    if (!solved.is_ok()) return kExitNoSolution;
    if (!violation.ok()) return kExitInvalidSolution;
    return kExitOk;
}

}  // namespace lnslab::native
