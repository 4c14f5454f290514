#include "solve_report.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "lnslab/lns/parameters.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"

namespace lnslab::native {
namespace {

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// The options of the chosen strategy and replan solver, with the values in force (a text
// setting as the file it was read from).
nlohmann::ordered_json part_options(const SessionConfig& c, const std::vector<OptionFile>& files) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const Parameter& p : session_parameters()) {
        const bool used = std::find_if(p.used_by.begin(), p.used_by.end(), [&c](std::string_view user) {
                              return user == c.lns.strategy || user == c.lns.replanner;
                          }) != p.used_by.end();
        if (!used) continue;
        const auto file = std::find_if(files.begin(), files.end(), [&p](const OptionFile& f) { return f.option == p.name; });
        out[std::string(p.name)] = file != files.end() ? file->path : parameter_value(c, p.name);
    }
    return out;
}

double percent(double part, double whole) { return whole > 0.0 ? 100.0 * part / whole : 0.0; }
}  // namespace

void print_summary(const SolveReport& r) {
    const SolveOptions& o = r.options;
    const SessionConfig& c = r.config;
    const Grid& grid = r.instance.grid();
    std::printf("instance        %s / %s, %d agents (%dx%d map, %d free cells)\n", file_name(o.map_path).c_str(),
                file_name(o.scenario_path).c_str(), r.instance.agent_count(), grid.width(), grid.height(),
                grid.free_cell_count());
    std::printf("seed            %llu\n", static_cast<unsigned long long>(c.seed));
    std::printf("sum of dists    %lld\n", static_cast<long long>(r.instance.sum_of_distances()));
    if (!r.initial_status.is_ok()) {
        std::printf("initial         %s failed after %.3f s: %s\n", c.initial_solver.c_str(), r.initial.seconds,
                    r.initial_status.message().c_str());
        return;
    }
    const std::int64_t initial_delay = r.initial_sum_of_costs - r.instance.sum_of_distances();
    if (!o.init_paths.empty()) {
        std::printf("initial         delay %lld, read from %s\n", static_cast<long long>(initial_delay), o.init_paths.c_str());
    } else {
        std::printf("initial         %s, delay %lld in %.3f s (%s", c.initial_solver.c_str(),
                    static_cast<long long>(initial_delay), r.initial.seconds,
                    describe_attempts(c.initial_solver, r.initial.attempts).c_str());
        if (r.initial.planner.calls > 0) {
            std::printf(", %.1f us per agent planned", 1e6 * r.initial.seconds / static_cast<double>(r.initial.planner.calls));
        }
        std::printf(")\n");
    }
    if (r.lns != nullptr) {
        const Lns& lns = *r.lns;
        const StrategyEntry* strategy = find_strategy(c.lns.strategy);
        const std::string size = strategy != nullptr && strategy->chooses_size
                                     ? "its own sizes"
                                     : "M=" + std::to_string(c.lns.neighborhood_size);
        std::printf("lns             %s, %s, %s, %s; stopped by %s\n", c.lns.strategy.c_str(), size.c_str(),
                    c.lns.replanner.c_str(), std::string(acceptance_name(c.lns.acceptance)).c_str(),
                    std::string(stop_reason_name(lns.stop_reason())).c_str());
        std::printf("iterations      %lld in %.2f s core (%.2f s wall): %.1f per second, %lld accepted\n",
                    static_cast<long long>(lns.iterations()), lns.core_time(), lns.wall_time(),
                    lns.iterations_per_second(), static_cast<long long>(lns.accepted_iterations()));
        std::printf("auc             %.1f (%.2f x 1e4)\n", lns.area_under_curve(), lns.area_under_curve() / 1e4);
        if (strategy != nullptr && strategy->learned) {
            const double proposition = lns.selection_time() - lns.prediction_time();
            std::printf("overhead        proposition %.1f %%, prediction %.1f %% of core time; %.2f neighborhoods replanned "
                        "per iteration\n",
                        percent(proposition, lns.core_time()), percent(lns.prediction_time(), lns.core_time()),
                        static_cast<double>(lns.neighborhoods_tried()) / static_cast<double>(lns.iterations()));
        }
    }
    const std::int64_t soc = sum_of_costs(*r.solution);
    std::printf("final           sum of costs %lld, delay %lld\n", static_cast<long long>(soc),
                static_cast<long long>(soc - r.instance.sum_of_distances()));
    std::printf("valid           %s\n", r.violation == nullptr ? "not checked"
                                        : r.violation->ok()     ? "yes"
                                                                : r.violation->message.c_str());
}

nlohmann::ordered_json result_json(const SolveReport& r) {
    using json = nlohmann::ordered_json;
    const SolveOptions& o = r.options;
    const SessionConfig& c = r.config;
    json j;
    j["map"] = o.map_path;
    j["scen"] = o.scenario_path;
    j["agents"] = r.instance.agent_count();
    j["seed"] = c.seed;
    j["sum_of_distances"] = r.instance.sum_of_distances();
    const bool solved = r.initial_status.is_ok();
    json init;
    init["solver"] = o.init_paths.empty() ? c.initial_solver : "file";
    if (!o.init_paths.empty()) init["paths"] = o.init_paths;
    init["solved"] = solved;
    init["sum_of_costs"] = solved ? json(r.initial_sum_of_costs) : json(nullptr);
    init["delay"] = solved ? json(r.initial_sum_of_costs - r.instance.sum_of_distances()) : json(nullptr);
    init["time_s"] = r.initial.seconds;
    init["attempts"] = r.initial.attempts;
    init["planner_calls"] = r.initial.planner.calls;
    init["planner_expansions"] = r.initial.planner.expansions;
    json collisions = json::array();
    for (const CollisionCurvePoint& p : r.initial.collision_curve) {
        collisions.push_back({{"time_s", p.seconds}, {"colliding_pairs", p.colliding_pairs}});
    }
    init["collision_curve"] = collisions;
    if (!solved) init["error"] = r.initial_status.message();
    j["initial"] = init;
    // Every key below is always written: null or zero when there is no search (the initial
    // solver failed); the LNS keys describe the search also when it ran no iteration.
    const Lns* lns = r.lns;
    json settings;
    settings["profile"] = c.profile;
    settings["strategy"] = c.lns.strategy;
    settings["neighborhood_size"] = c.lns.neighborhood_size;
    settings["replan"] = c.lns.replanner;
    settings["accept"] = std::string(acceptance_name(c.lns.acceptance));
    settings["clock"] = std::string(budget_clock_name(c.lns.budget_clock));
    settings["time_limit_s"] = std::isfinite(c.lns.time_limit) ? json(c.lns.time_limit) : json(nullptr);
    settings["max_iterations"] = c.lns.max_iterations >= 0 ? json(c.lns.max_iterations) : json(nullptr);
    settings["options"] = part_options(c, r.option_files);
    settings["stop_reason"] = lns != nullptr ? json(std::string(stop_reason_name(lns->stop_reason()))) : json(nullptr);
    j["lns"] = settings;
    if (r.solution != nullptr) {
        const std::int64_t soc = sum_of_costs(*r.solution);
        j["final"] = {{"sum_of_costs", soc}, {"delay", soc - r.instance.sum_of_distances()}};
    } else {
        j["final"] = nullptr;
    }
    j["iterations"] = lns != nullptr ? lns->iterations() : 0;
    j["accepted_iterations"] = lns != nullptr ? lns->accepted_iterations() : 0;
    j["failed_selections"] = lns != nullptr ? lns->failed_selections() : 0;
    j["iterations_per_second"] = lns != nullptr ? lns->iterations_per_second() : 0.0;
    j["auc"] = lns != nullptr ? lns->area_under_curve() : 0.0;
    j["auc_1e4"] = lns != nullptr ? lns->area_under_curve() / 1e4 : 0.0;
    j["core_time_s"] = lns != nullptr ? lns->core_time() : 0.0;
    j["wall_time_s"] = lns != nullptr ? lns->wall_time() : 0.0;
    j["overhead"] = {{"proposition_s", lns != nullptr ? lns->selection_time() - lns->prediction_time() : 0.0},
                     {"prediction_s", lns != nullptr ? lns->prediction_time() : 0.0},
                     {"replan_s", lns != nullptr ? lns->replan_time() : 0.0}};
    j["neighborhoods_tried"] = lns != nullptr ? lns->neighborhoods_tried() : 0;
    json curve = json::array();
    if (lns != nullptr) {
        for (const CurvePoint& p : lns->curve()) {
            curve.push_back({{"core_time_s", p.core_time}, {"wall_time_s", p.wall_time}, {"iteration", p.iteration},
                             {"delay", p.delay}});
        }
    }
    j["curve"] = curve;
    json arms = json::array();
    if (lns != nullptr) {
        const ArmReport report = lns->arms();
        for (std::size_t a = 0; a < report.names.size(); ++a) {
            arms.push_back({{"name", report.names[a]}, {"choices", report.choices[a]}});
        }
    }
    j["arms"] = arms;
    j["valid"] = r.violation != nullptr ? json(r.violation->ok()) : json(nullptr);
    if (r.violation != nullptr && !r.violation->ok()) j["validation_error"] = r.violation->message;
    j["solution_hash"] = r.solution != nullptr ? json(solution_hash_hex(*r.solution)) : json(nullptr);
    return j;
}

}  // namespace lnslab::native
