#include "cells.hpp"

#include <filesystem>

#include "number_text.hpp"

namespace lnslab::native {
namespace {

namespace fs = std::filesystem;

// Seconds a run needs besides its budget: starting, reading the map, the distance tables.
constexpr double kStartupEstimateS = 1.0;

std::string initial_key(const PlanMap& map, int agents, int scenario, std::uint64_t seed, const std::string& solver) {
    return "init/" + map.name + "/a" + std::to_string(agents) + "/s" + std::to_string(scenario) + "/seed" +
           std::to_string(seed) + "/" + solver;
}

void append_options(std::vector<std::string>& args, const SolveOptionList& options, const std::string& map_name) {
    for (const auto& [name, value] : options) {
        args.push_back("--" + name);
        if (!value.empty()) args.push_back(with_map_name(value, map_name));
    }
}

// The arguments that define a run, without files: the key's fields and every option.
std::vector<std::string> defining_arguments(const Plan& plan, const Cell& cell) {
    std::vector<std::string> args = {"--agents", std::to_string(cell.agents), "--seed", std::to_string(cell.seed)};
    if (cell.kind == CellKind::kInitial) {
        if (!plan.initial.profile.empty()) args.insert(args.end(), {"--profile", plan.initial.profile});
        args.insert(args.end(), {"--init", cell.init_solver, "--init-time-limit", format_number(plan.initial.time_limit_s),
                                 "--time-limit", "0"});
        append_options(args, plan.initial.options, cell.map);
        return args;
    }
    const PlanMethod* method = nullptr;
    for (const PlanMethod& m : plan.methods) {
        if (m.name == cell.method) method = &m;
    }
    if (!method->profile.empty()) args.insert(args.end(), {"--profile", method->profile});
    args.insert(args.end(), {"--strategy", cell.strategy});
    if (cell.size) args.insert(args.end(), {"--neighborhood-size", std::to_string(*cell.size)});
    args.insert(args.end(), {"--replan", cell.replan, "--time-limit", format_number(cell.time_limit_s)});
    append_options(args, method->options, cell.map);
    return args;
}

std::string variant_text(const PlanMethod& method) {
    std::string text = method.profile.empty() ? "" : "--profile " + method.profile;
    for (const auto& [name, value] : method.options) text += (text.empty() ? "--" : " --") + name + (value.empty() ? "" : " " + value);
    return text;
}

std::string file_stem(const std::string& key) {
    std::string stem = key;
    for (char& c : stem) {
        if (c == '/') c = '~';
    }
    return stem;
}

}  // namespace

std::vector<Cell> expand_cells(const Plan& plan) {
    std::vector<Cell> initial;
    std::vector<Cell> lns;
    for (const PlanMap& map : plan.maps) {
        for (const int agents : map.agents) {
            for (const int scenario : map.scenarios) {
                for (const std::string& solver : plan.initial.solvers) {
                    for (const std::uint64_t seed : plan.seeds) {
                        Cell state;
                        state.key = initial_key(map, agents, scenario, seed, solver);
                        state.kind = CellKind::kInitial;
                        state.map = map.name;
                        state.agents = agents;
                        state.scenario = scenario;
                        state.seed = seed;
                        state.init_solver = solver;
                        state.time_limit_s = plan.initial.time_limit_s;
                        state.guard_s = plan.guard_factor * plan.initial.time_limit_s + plan.guard_slack_s;
                        state.estimate_s = plan.initial.time_limit_s + kStartupEstimateS;
                        state.settings = command_line_text(defining_arguments(plan, state));
                        initial.push_back(state);
                        for (const PlanMethod& method : plan.methods) {
                            std::vector<std::optional<int>> sizes(method.sizes.begin(), method.sizes.end());
                            if (sizes.empty()) sizes.push_back(std::nullopt);
                            for (const std::optional<int> size : sizes) {
                                for (const double limit : plan.time_limits_s) {
                                    Cell cell = state;
                                    cell.kind = CellKind::kLns;
                                    cell.initial_key = state.key;
                                    cell.method = method.name;
                                    cell.strategy = method.strategy;
                                    cell.replan = method.replan;
                                    cell.size = size;
                                    cell.time_limit_s = limit;
                                    cell.variant = variant_text(method);
                                    cell.key = "lns" + state.key.substr(4) + "/" + method.name + "/" +
                                               (size ? "m" + std::to_string(*size) : std::string("m-")) + "/t" +
                                               format_number(limit);
                                    cell.guard_s = plan.guard_factor * limit + plan.guard_slack_s;
                                    cell.estimate_s = limit + kStartupEstimateS;
                                    cell.settings = command_line_text(defining_arguments(plan, cell));
                                    lns.push_back(std::move(cell));
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    initial.insert(initial.end(), lns.begin(), lns.end());
    for (std::size_t i = 0; i < initial.size(); ++i) initial[i].ordinal = static_cast<int>(i);
    return initial;
}

CellFiles cell_files(const Plan& plan, const Cell& cell) {
    const fs::path base = fs::path(plan.run_dir) / (cell.kind == CellKind::kInitial ? "initial" : "cells") / file_stem(cell.key);
    CellFiles files;
    files.result = base.string() + ".json";
    files.log = base.string() + ".log";
    if (cell.kind == CellKind::kInitial) {
        files.paths = base.string() + ".paths";
        files.paths_partial = base.string() + ".paths.partial";
    }
    return files;
}

std::vector<std::string> solve_command(const Plan& plan, const Cell& cell, const std::string& lnslab) {
    const PlanMap* map = nullptr;
    for (const PlanMap& m : plan.maps) {
        if (m.name == cell.map) map = &m;
    }
    std::vector<std::string> argv = {lnslab, "solve", "--map", map->map_path, "--scen", map->scenario_path(cell.scenario)};
    const std::vector<std::string> defining = defining_arguments(plan, cell);
    argv.insert(argv.end(), defining.begin(), defining.end());
    const CellFiles files = cell_files(plan, cell);
    if (cell.kind == CellKind::kInitial) {
        argv.insert(argv.end(), {"--paths", files.paths_partial});
    } else {
        Cell state = cell;
        state.kind = CellKind::kInitial;
        state.key = cell.initial_key;
        argv.insert(argv.end(), {"--init-paths", cell_files(plan, state).paths});
    }
    argv.insert(argv.end(), {"--out", files.result});
    return argv;
}

std::string command_line_text(const std::vector<std::string>& argv) {
    std::string line;
    for (const std::string& arg : argv) {
        if (!line.empty()) line += ' ';
        const bool plain = !arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                                 "0123456789_-.,/:=+~@") == std::string::npos;
        if (plain) {
            line += arg;
            continue;
        }
        line += '\'';
        for (const char c : arg) {
            if (c == '\'') {
                line += "'\\''";
            } else {
                line += c;
            }
        }
        line += '\'';
    }
    return line;
}

}  // namespace lnslab::native
