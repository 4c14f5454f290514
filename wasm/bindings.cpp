// The JavaScript face of lnslab: Embind bindings around lnslab::Session. This is the only file
// with Embind code. Only 32-bit integers, doubles, strings, plain objects and typed arrays cross
// the boundary (64-bit counts travel as doubles, exact below 2^53; the 64-bit solution hash as a
// hex string). Nothing throws into JavaScript: fallible calls return {ok, message}.
//
// Packed paths (paths(), lastReplacedPaths()): one Int32Array
//   [n, offset_0, ..., offset_n, vertices...]
// where path i is vertices[offset_i .. offset_{i+1}) and vertices start at index n + 2.
// Curve points (curve()): a Float64Array of [core_time_ms, wall_time_ms, iteration, delay] per point.
// Conflicts (conflicts()): an Int32Array of [kind, first, second, vertex, time] per conflict, kind
// 0 = vertex, 1 = swap, 2 = target (see lnslab/conflicts.hpp).

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "browser_clock.hpp"
#include "lnslab/check/conflicts.hpp"
#include "lnslab/io/generators.hpp"
#include "lnslab/io/map_format.hpp"
#include "lnslab/io/paths_format.hpp"
#include "lnslab/io/scenario_format.hpp"
#include "lnslab/io/scenes.hpp"
#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/lns/parameters.hpp"
#include "lnslab/lns/session.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/replan/replanner_registry.hpp"
#include "lnslab/check/validator.hpp"

namespace lnslab::wasm {
namespace {

using emscripten::val;

// Largest integer a double holds exactly: the limit of seeds and counts at the boundary.
constexpr double kMaxExactInteger = 9007199254740992.0;

val status_object(const Status& status) {
    val out = val::object();
    out.set("ok", status.is_ok());
    out.set("message", status.message());
    return out;
}

val error_object(const std::string& message) { return status_object(Status::error(message)); }

template <class T>
val typed_array_copy(const char* type, std::span<const T> items) {
    // typed_memory_view aliases wasm memory; the constructor copies it out, so later memory
    // growth cannot invalidate what JavaScript holds.
    return val::global(type).new_(emscripten::typed_memory_view(items.size(), items.data()));
}

val int32_array(std::span<const int> items) { return typed_array_copy<int>("Int32Array", items); }

// Packs `count` paths, the k-th being path_at(k) (a const Path&), in the layout above.
template <class PathAt>
val packed_paths(std::size_t count, PathAt path_at) {
    std::vector<std::int32_t> packed;
    std::size_t total = 0;
    for (std::size_t k = 0; k < count; ++k) total += path_at(k).size();
    packed.reserve(count + 2 + total);
    packed.push_back(static_cast<std::int32_t>(count));
    std::int32_t offset = 0;
    packed.push_back(offset);
    for (std::size_t k = 0; k < count; ++k) {
        offset += static_cast<std::int32_t>(path_at(k).size());
        packed.push_back(offset);
    }
    for (std::size_t k = 0; k < count; ++k) packed.insert(packed.end(), path_at(k).begin(), path_at(k).end());
    return typed_array_copy<std::int32_t>("Int32Array", packed);
}

val packed_paths(std::span<const Path> paths) {
    return packed_paths(paths.size(), [paths](std::size_t k) -> const Path& { return paths[k]; });
}

val conflict_array(const std::vector<Conflict>& conflicts) {
    std::vector<int> flat;
    flat.reserve(conflicts.size() * 5);
    for (const Conflict& c : conflicts) {
        flat.insert(flat.end(), {static_cast<int>(c.kind), c.first, c.second, c.vertex, c.time});
    }
    return int32_array(flat);
}

val string_array(const std::vector<std::string_view>& names) {
    val out = val::array();
    for (const std::string_view name : names) out.call<void>("push", std::string(name));
    return out;
}

bool has(const val& object, const char* key) { return !object[key].isUndefined() && !object[key].isNull(); }

// Reads a whole number in [low, high] from object[key] into `out`, or explains what is wrong.
Status read_integer(const val& object, const char* key, double low, double high, double& out) {
    if (!has(object, key)) return Status::ok();
    const val value = object[key];
    if (!value.isNumber()) return Status::error(std::string(key) + " must be a number");
    const double number = value.as<double>();
    if (!(number >= low && number <= high) || std::floor(number) != number) {
        return Status::error(std::string(key) + " must be a whole number in [" + std::to_string(static_cast<long long>(low)) +
                             ", " + std::to_string(static_cast<long long>(high)) + "]");
    }
    out = number;
    return Status::ok();
}

Status read_number(const val& object, const char* key, double& out) {
    if (!has(object, key)) return Status::ok();
    const val value = object[key];
    if (!value.isNumber()) return Status::error(std::string(key) + " must be a number");
    out = value.as<double>();
    return Status::ok();
}

// The JavaScript key of a setting: its command-line name in camelCase ("neighborhood-size" ->
// "neighborhoodSize").
std::string js_key(std::string_view name) {
    std::string key;
    bool upper = false;
    for (const char c : name) {
        if (c == '-') {
            upper = true;
        } else {
            key += upper ? static_cast<char>(c - 'a' + 'A') : c;
            upper = false;
        }
    }
    return key;
}

// A JavaScript setting value as the text the core parses: strings as they are, numbers in full
// precision (Infinity as "none"), arrays of numbers comma-separated.
Result<std::string> setting_text(const val& value, const std::string& key) {
    if (value.isString()) return value.as<std::string>();
    if (value.isNumber()) {
        const double x = value.as<double>();
        if (std::isinf(x) && x > 0) return std::string("none");
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.17g", x);
        return std::string(buffer);
    }
    if (value.isArray()) {
        std::string text;
        const int n = value["length"].as<int>();
        for (int i = 0; i < n; ++i) {
            Result<std::string> item = setting_text(value[i], key);
            if (!item.is_ok()) return item;
            text += (i > 0 ? "," : "") + item.value();
        }
        return text;
    }
    return Status::error(key + " must be a string or a number");
}

// The session configuration described by a JavaScript object whose keys are the settings' js
// keys (see parameters()); absent keys keep the core's defaults.
Result<SessionConfig> config_from(const val& o) {
    SessionConfig config;
    for (const Parameter& p : session_parameters()) {
        const std::string key = js_key(p.name);
        if (!has(o, key.c_str())) continue;
        Result<std::string> text = setting_text(o[key], key);
        if (!text.is_ok()) return text.status();
        if (Status s = set_parameter(config, p.name, text.value()); !s.is_ok()) return s;
    }
    return config;
}

}  // namespace

/// One instance, one configuration, one anytime search, for JavaScript.
class WebSession {
public:
    WebSession() : session_(clock_) {}

    /// Parses a MovingAI map and scenario and takes the first `agents` agents.
    val load(const std::string& map_text, const std::string& scenario_text, int agents) {
        return status_object(session_.load(map_text, scenario_text, agents));
    }

    /// Sets solver options from an object keyed by the settings' `key`s (see parameters(), e.g.
    /// {strategy, neighborhoodSize, timeLimit, adaptiveReaction}); absent keys keep the core's
    /// defaults; takes effect at the next start().
    val configure(const val& options) {
        Result<SessionConfig> config = config_from(options);
        if (!config.is_ok()) return status_object(config.status());
        return status_object(session_.configure(config.value()));
    }

    /// Runs the initial solver; the result also tells what it did.
    val start() {
        const Status started = session_.start();
        val out = status_object(started);
        const InitialSolveStats& stats = session_.initial_stats();
        out.set("attempts", stats.attempts);
        if (started.is_ok()) out.set("attemptsText", describe_attempts(session_.config().initial_solver, stats.attempts));
        out.set("initialTimeMs", stats.seconds * 1000.0);
        out.set("plannerCalls", static_cast<double>(stats.planner.calls));
        return out;
    }

    /// Starts the LNS from a solution in the `--paths` text format (checked by the validator).
    val start_from(const std::string& paths_text) {
        return status_object(session_.start_from_paths_text(paths_text));
    }

    /// Runs LNS iterations for `budget_ms` of wall time (at most `max_iterations`, negative: no
    /// cap) and reports where the search stands.
    val step_capped(double budget_ms, int max_iterations) {
        Result<StepReport> stepped = session_.step(budget_ms / 1000.0, max_iterations);
        if (!stepped.is_ok()) return status_object(stepped.status());
        const StepReport& r = stepped.value();
        const Lns& lns = *session_.search();
        val out = status_object(Status::ok());
        out.set("iterationsDone", r.iterations_done);
        out.set("iterations", static_cast<double>(r.iterations));
        out.set("acceptedIterations", static_cast<double>(lns.accepted_iterations()));
        out.set("delay", static_cast<double>(r.delay));
        out.set("sumOfCosts", static_cast<double>(r.sum_of_costs));
        out.set("coreTimeMs", r.core_time * 1000.0);
        out.set("wallTimeMs", r.wall_time * 1000.0);
        out.set("improved", r.improved);
        out.set("pathsChanged", r.paths_changed);
        out.set("finished", r.finished);
        out.set("stopReason", std::string(stop_reason_name(lns.stop_reason())));
        const IterationRecord& last = lns.last_iteration();
        out.set("lastAccepted", last.accepted);
        out.set("lastStrategy", std::string(last.strategy));
        out.set("lastNeighborhood", int32_array(lns.last_neighborhood()));
        out.set("lastArm", lns.arms().last);
        return out;
    }

    /// The arms of a learning strategy: {names, choices (Float64Array of counts), last (-1:
    /// none)}; names is empty for strategies that do not learn.
    val arms() const {
        val out = val::object();
        const Lns* lns = session_.search();
        const ArmReport report = lns != nullptr ? lns->arms() : ArmReport{};
        val names = val::array();
        for (const std::string& name : report.names) names.call<void>("push", name);
        std::vector<double> choices(report.choices.begin(), report.choices.end());
        out.set("names", names);
        out.set("choices", typed_array_copy<double>("Float64Array", choices));
        out.set("last", report.last);
        return out;
    }

    /// step_capped() without an iteration cap.
    val step(double budget_ms) { return step_capped(budget_ms, -1); }

    /// The current solution, packed (see the top of this file); empty before start().
    val paths() const {
        const Solution* solution = session_.solution();
        return packed_paths(solution != nullptr ? std::span<const Path>(*solution) : std::span<const Path>());
    }

    /// The old paths of the last neighborhood, packed, in the order of lastNeighborhood; empty
    /// unless the last iteration was accepted.
    val last_replaced_paths() const {
        const Lns* lns = session_.search();
        return packed_paths(lns != nullptr ? lns->last_replaced_paths() : std::span<const Path>());
    }

    /// The current paths of the last neighborhood, packed, in the order of lastNeighborhood (its
    /// new paths when the last iteration was accepted, the unchanged ones otherwise).
    val neighborhood_paths() const {
        const Lns* lns = session_.search();
        if (lns == nullptr) return packed_paths({});
        const std::span<const int> agents = lns->last_neighborhood();
        return packed_paths(agents.size(), [lns, agents](std::size_t k) -> const Path& {
            return lns->solution()[static_cast<std::size_t>(agents[k])];
        });
    }

    /// Curve points from index `first` on (see the top of this file).
    val curve_from(int first) const {
        std::vector<double> flat;
        if (const Lns* lns = session_.search()) {
            const std::vector<CurvePoint>& curve = lns->curve();
            for (std::size_t i = static_cast<std::size_t>(std::max(first, 0)); i < curve.size(); ++i) {
                const CurvePoint& p = curve[i];
                flat.insert(flat.end(), {p.core_time * 1000.0, p.wall_time * 1000.0, static_cast<double>(p.iteration),
                                         static_cast<double>(p.delay)});
            }
        }
        return typed_array_copy<double>("Float64Array", flat);
    }

    /// Every curve point.
    val curve() const { return curve_from(0); }

    /// Counters of the search: iterations, acceptedIterations, failedSelections, delay,
    /// initialDelay, sumOfCosts, coreTimeMs, wallTimeMs, areaUnderCurve (delay x seconds, as the
    /// CLI's `auc`), iterationsPerSecond (per core second), stopReason, finished.
    val stats() const {
        val out = val::object();
        const Lns* lns = session_.search();
        if (lns == nullptr) return out;
        out.set("iterations", static_cast<double>(lns->iterations()));
        out.set("acceptedIterations", static_cast<double>(lns->accepted_iterations()));
        out.set("failedSelections", static_cast<double>(lns->failed_selections()));
        out.set("delay", static_cast<double>(lns->delay()));
        out.set("initialDelay", static_cast<double>(lns->initial_delay()));
        out.set("sumOfCosts", static_cast<double>(lns->sum_of_costs()));
        out.set("coreTimeMs", lns->core_time() * 1000.0);
        out.set("wallTimeMs", lns->wall_time() * 1000.0);
        out.set("areaUnderCurve", lns->area_under_curve());
        out.set("iterationsPerSecond", lns->iterations_per_second());
        out.set("stopReason", std::string(stop_reason_name(lns->stop_reason())));
        out.set("finished", lns->finished());
        return out;
    }

    /// Current delay of each agent (empty before start()).
    val agent_delays() const {
        const Lns* lns = session_.search();
        return int32_array(lns != nullptr ? lns->agent_delays() : std::span<const int>());
    }

    /// The map and agents: {width, height, agents, freeCells, sumOfDistances, cells (Uint8Array,
    /// 1 = passable, row-major), starts, goals (Int32Array of vertices)}, or {} before load().
    val instance() const {
        val out = val::object();
        const Instance* instance = session_.instance();
        if (instance == nullptr) return out;
        const Grid& grid = instance->grid();
        out.set("width", grid.width());
        out.set("height", grid.height());
        out.set("agents", instance->agent_count());
        out.set("freeCells", grid.free_cell_count());
        out.set("sumOfDistances", static_cast<double>(instance->sum_of_distances()));
        out.set("cells", typed_array_copy<std::uint8_t>("Uint8Array", grid.passability()));
        std::vector<int> starts;
        std::vector<int> goals;
        for (const Agent& a : instance->agents()) {
            starts.push_back(a.start);
            goals.push_back(a.goal);
        }
        out.set("starts", int32_array(starts));
        out.set("goals", int32_array(goals));
        return out;
    }

    /// The current solution in the `--paths` text format ("" before start()).
    std::string export_paths() const {
        const Solution* solution = session_.solution();
        const Instance* instance = session_.instance();
        return solution != nullptr && instance != nullptr ? write_paths(instance->grid(), *solution) : std::string();
    }

    /// 64-bit FNV-1a hash of the current solution as 16 hex digits, as `lnslab solve --out`
    /// reports it ("" before start()).
    std::string solution_hash_hex() const {
        const Solution* solution = session_.solution();
        return solution != nullptr ? lnslab::solution_hash_hex(*solution) : std::string();
    }

    /// The validator's verdict on the current solution: {ok, message}.
    val validate() const {
        const Solution* solution = session_.solution();
        const Instance* instance = session_.instance();
        if (solution == nullptr || instance == nullptr) return error_object("no solution yet");
        const Violation v = validate_solution(*instance, *solution);
        return status_object(v.ok() ? Status::ok() : Status::error(v.message));
    }

    /// Up to `max_conflicts` conflicts of the current solution (see the top of this file).
    val conflicts(int max_conflicts) const {
        const Solution* solution = session_.solution();
        const Instance* instance = session_.instance();
        if (solution == nullptr || instance == nullptr) return int32_array({});
        return conflict_array(find_conflicts(*instance, *solution, max_conflicts));
    }

    /// Reads a `--paths` text for viewing without starting from it: {ok (parsed), message,
    /// valid, violation, paths (packed), conflicts (up to `max_conflicts`)}.
    val inspect_paths(const std::string& paths_text, int max_conflicts) const {
        const Instance* instance = session_.instance();
        if (instance == nullptr) return error_object("no instance loaded");
        Result<Solution> parsed = parse_paths(paths_text, instance->grid());
        if (!parsed.is_ok()) return status_object(parsed.status());
        const Violation v = validate_solution(*instance, parsed.value());
        val out = status_object(Status::ok());
        out.set("valid", v.ok());
        out.set("violation", v.message);
        out.set("paths", packed_paths(parsed.value()));
        out.set("conflicts", conflict_array(find_conflicts(*instance, parsed.value(), max_conflicts)));
        return out;
    }

private:
    BrowserClock clock_;
    Session session_;
};

/// The names front ends offer: {initialSolvers, strategies, replanners, acceptances, clocks}.
val option_names() {
    const std::vector<Parameter> parameters = session_parameters();
    const auto choices = [&parameters](std::string_view name) {
        return string_array(find_parameter(parameters, name)->choices);
    };
    val out = val::object();
    out.set("initialSolvers", choices("init"));
    out.set("strategies", choices("strategy"));
    out.set("replanners", choices("replan"));
    out.set("acceptances", choices("accept"));
    out.set("clocks", choices("clock"));
    return out;
}

/// Every setting: [{name, key, type, default, description, min, max, minOpen, optional, choices,
/// part, usedBy}], general settings first; `key` is what configure() takes.
val parameter_list() {
    val out = val::array();
    for (const Parameter& p : session_parameters()) {
        val item = val::object();
        item.set("name", std::string(p.name));
        item.set("key", js_key(p.name));
        item.set("type", std::string(option_type_name(p.type)));
        item.set("default", p.default_value);
        item.set("description", std::string(p.description));
        item.set("min", p.min);
        item.set("max", p.max);
        item.set("minOpen", p.min_open);
        item.set("optional", p.optional);
        item.set("choices", string_array(p.choices));
        item.set("part", std::string(p.part));
        item.set("usedBy", string_array(p.used_by));
        out.call<void>("push", item);
    }
    return out;
}

template <class Entry>
val entry_list(std::span<const Entry> entries) {
    val out = val::array();
    for (const Entry& e : entries) {
        val item = val::object();
        item.set("name", std::string(e.name));
        item.set("description", std::string(e.description));
        std::vector<std::string_view> options;
        for (const OptionSpec& spec : e.options) options.push_back(spec.name);
        item.set("options", string_array(options));
        if constexpr (requires { e.chooses_size; }) item.set("choosesSize", e.chooses_size);
        if constexpr (requires { e.learned; }) item.set("learned", e.learned);
        if constexpr (requires { e.neural; }) item.set("neural", e.neural);
        out.call<void>("push", item);
    }
    return out;
}

/// The registries: {strategies, replanners, initialSolvers}, each [{name, description, options
/// (setting names), choosesSize, learned and neural (strategies)}], in the order menus list them.
/// A learned strategy needs its `model` setting: a model file's text. A neural one also needs a
/// network library, which the WebAssembly build has not: the page shows it as native-only.
val registry_list() {
    val out = val::object();
    out.set("strategies", entry_list(strategy_registry()));
    out.set("replanners", entry_list(replanner_registry()));
    out.set("initialSolvers", entry_list(initial_solver_registry()));
    return out;
}

// `scenes` as [{map, scenario, agents}].
val scene_list(std::span<const Scene> scenes) {
    val out = val::array();
    for (const Scene& scene : scenes) {
        val item = val::object();
        item.set("map", std::string(scene.map));
        item.set("scenario", std::string(scene.scenario));
        item.set("agents", scene.agents);
        out.call<void>("push", item);
    }
    return out;
}

/// lnslab's own instances in maps/: [{map, scenario, agents}].
val bundled_scene_list() { return scene_list(bundled_scenes()); }

/// The per-iteration benchmark scenes on the paper's maps (e.g. den520d with 700 agents):
/// [{map, scenario, agents}].
val benchmark_scene_list() { return scene_list(benchmark_scenes()); }

/// A generated map as MovingAI text, as `lnslab gen map` makes it: {ok, message, mapText} from
/// {type: empty|random|warehouse, width, height, obstacles (percent), seed}.
val generate_map(const val& o) {
    if (has(o, "type") && !o["type"].isString()) return error_object("type must be a string");
    const std::string type = has(o, "type") ? o["type"].as<std::string>() : "random";
    double width = 32;
    double height = 32;
    double seed = 0;
    double obstacles = 20.0;
    for (const Status& s : {read_integer(o, "width", 1, kMaxMapSide, width), read_integer(o, "height", 1, kMaxMapSide, height),
                            read_integer(o, "seed", 0, kMaxExactInteger, seed), read_number(o, "obstacles", obstacles)}) {
        if (!s.is_ok()) return status_object(s);
    }
    Rng rng(static_cast<std::uint64_t>(seed));
    Result<Grid> grid = type == "empty"    ? generate_empty_map(static_cast<int>(width), static_cast<int>(height))
                        : type == "random" ? generate_random_map(static_cast<int>(width), static_cast<int>(height), obstacles, rng)
                        : type == "warehouse" ? generate_warehouse_map(WarehouseLayout{})
                                              : Result<Grid>(Status::error("unknown map type '" + type + "'"));
    if (!grid.is_ok()) return status_object(grid.status());
    val out = status_object(Status::ok());
    out.set("mapText", write_map(grid.value()));
    return out;
}

/// A random scenario of `agents` agents on a map, as `lnslab gen scen --seed` makes it:
/// {ok, message, scenText}. `map_name` is written into each line (the map's file name).
val generate_scenario_text(const std::string& map_text, const std::string& map_name, int agents, double seed) {
    Result<Grid> grid = parse_map(map_text);
    if (!grid.is_ok()) return status_object(grid.status());
    if (!(seed >= 0 && seed <= kMaxExactInteger) || std::floor(seed) != seed) {
        return error_object("seed must be a whole number >= 0");
    }
    Rng rng(static_cast<std::uint64_t>(seed));
    Result<std::vector<ScenarioEntry>> entries = generate_scenario(grid.value(), map_name, agents, rng);
    if (!entries.is_ok()) return status_object(entries.status());
    val out = status_object(Status::ok());
    out.set("scenText", write_scenario(entries.value()));
    return out;
}

EMSCRIPTEN_BINDINGS(lnslab) {
    emscripten::class_<WebSession>("Session")
        .constructor<>()
        .function("load", &WebSession::load)
        .function("configure", &WebSession::configure)
        .function("start", &WebSession::start)
        .function("startFrom", &WebSession::start_from)
        .function("step", &WebSession::step)
        .function("step", &WebSession::step_capped)
        .function("paths", &WebSession::paths)
        .function("lastReplacedPaths", &WebSession::last_replaced_paths)
        .function("neighborhoodPaths", &WebSession::neighborhood_paths)
        .function("curve", &WebSession::curve)
        .function("curve", &WebSession::curve_from)
        .function("stats", &WebSession::stats)
        .function("arms", &WebSession::arms)
        .function("agentDelays", &WebSession::agent_delays)
        .function("instance", &WebSession::instance)
        .function("exportPaths", &WebSession::export_paths)
        .function("solutionHash", &WebSession::solution_hash_hex)
        .function("validate", &WebSession::validate)
        .function("conflicts", &WebSession::conflicts)
        .function("inspectPaths", &WebSession::inspect_paths);
    emscripten::function("optionNames", &option_names);
    emscripten::function("parameters", &parameter_list);
    emscripten::function("registries", &registry_list);
    emscripten::function("bundledScenes", &bundled_scene_list);
    emscripten::function("benchmarkScenes", &benchmark_scene_list);
    emscripten::function("generateMap", &generate_map);
    emscripten::function("generateScenario", &generate_scenario_text);
}

}  // namespace lnslab::wasm
