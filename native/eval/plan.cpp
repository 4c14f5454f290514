#include "plan.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "file_io.hpp"
#include "number_text.hpp"
#include "lnslab/lns/parameters.hpp"
#include "lnslab/lns/session_config.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"

namespace lnslab::native {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr const char* kScenarioField = "{scenario}";

// Settings eval sets itself, per kind of run; a plan giving them is a mistake.
const std::set<std::string> kSetByEvalForLns = {"map", "scen", "agents", "seed", "init", "init-time-limit",
                                                "init-paths", "out", "paths", "log", "time-limit", "strategy",
                                                "neighborhood-size", "replan", "profile"};
const std::set<std::string> kSetByEvalForInitial = {"map", "scen", "agents", "seed", "init", "init-time-limit",
                                                    "init-paths", "out", "paths", "log", "time-limit", "profile"};

// Names become file names and table labels: keep them plain.
bool plain_name(const std::string& name) {
    return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '+';
    });
}

std::string absolute_from(const std::string& base, const std::string& path) {
    const fs::path p(path);
    return (p.is_absolute() ? p : fs::path(base) / p).lexically_normal().string();
}

// Reads one JSON object's fields, remembering which were used so unknown keys are reported.
class Fields {
public:
    Fields(const json& object, std::string where) : object_(object), where_(std::move(where)) {}

    const json* get(const std::string& key) {
        used_.insert(key);
        const auto it = object_.find(key);
        return it == object_.end() ? nullptr : &*it;
    }
    Status error(const std::string& key, const std::string& what) const {
        return Status::error(where_ + (where_.empty() ? "" : ".") + key + ": " + what);
    }
    Status unknown_keys() const {
        for (const auto& [key, value] : object_.items()) {
            if (!used_.count(key)) return error(key, "unknown field");
        }
        return Status::ok();
    }

private:
    const json& object_;
    std::string where_;
    std::set<std::string> used_;
};

Status read_string(Fields& f, const std::string& key, std::string& out) {
    const json* v = f.get(key);
    if (v == nullptr) return Status::ok();
    if (!v->is_string()) return f.error(key, "must be a string");
    out = v->get<std::string>();
    return Status::ok();
}

Status read_number(Fields& f, const std::string& key, double& out, double min, bool min_open) {
    const json* v = f.get(key);
    if (v == nullptr) return Status::ok();
    if (!v->is_number()) return f.error(key, "must be a number");
    const double x = v->get<double>();
    if (!std::isfinite(x) || x < min || (min_open && x == min)) {
        return f.error(key, std::string("must be ") + (min_open ? "greater than " : "at least ") + format_number(min));
    }
    out = x;
    return Status::ok();
}

Status read_integer(Fields& f, const std::string& key, std::int64_t& out, std::int64_t min) {
    const json* v = f.get(key);
    if (v == nullptr) return Status::ok();
    if (!v->is_number_integer() || v->get<std::int64_t>() < min) {
        return f.error(key, "must be an integer of at least " + std::to_string(min));
    }
    out = v->get<std::int64_t>();
    return Status::ok();
}

// A list of integers ≥ min, or (when ranges are allowed) text like "1-25" or "1-3,7".
Status read_integer_list(Fields& f, const std::string& key, std::vector<int>& out, int min, bool ranges) {
    const json* v = f.get(key);
    if (v == nullptr) return Status::ok();
    const std::string shape = ranges ? "a list of integers or a range like \"1-25\"" : "a list of integers";
    std::vector<int> values;
    if (v->is_array()) {
        for (const json& item : *v) {
            if (!item.is_number_integer() || item.get<long long>() < min || item.get<long long>() > 1000000000) {
                return f.error(key, "must be " + shape + " of at least " + std::to_string(min));
            }
            values.push_back(item.get<int>());
        }
    } else if (ranges && v->is_string()) {
        const std::string text = v->get<std::string>();
        std::size_t at = 0;
        while (at <= text.size()) {
            const std::size_t comma = std::min(text.find(',', at), text.size());
            const std::string part = text.substr(at, comma - at);
            int first = 0;
            int last = 0;
            char tail = 0;
            const int n = std::sscanf(part.c_str(), "%d-%d%c", &first, &last, &tail);
            if (n == 1) last = first;
            if ((n != 1 && n != 2) || first < min || last < first) return f.error(key, "must be " + shape);
            for (int x = first; x <= last; ++x) values.push_back(x);
            at = comma + 1;
        }
    } else {
        return f.error(key, "must be " + shape);
    }
    if (values.empty()) return f.error(key, "must not be empty");
    std::sort(values.begin(), values.end());
    if (std::adjacent_find(values.begin(), values.end()) != values.end()) return f.error(key, "lists a value twice");
    out = values;
    return Status::ok();
}

// `--name value` options: values are strings or numbers; `true` is a bare flag.
Status read_options(Fields& f, const std::string& key, const std::set<std::string>& set_by_eval, SolveOptionList& out) {
    const json* v = f.get(key);
    if (v == nullptr) return Status::ok();
    if (!v->is_object()) return f.error(key, "must be an object of option names and values");
    const std::vector<Parameter> parameters = session_parameters();
    SessionConfig probe;
    for (const auto& [name, value] : v->items()) {
        const std::string where = key + "." + name;
        if (set_by_eval.count(name)) return f.error(where, "is set by the plan's own fields, not as an option");
        std::string text;
        if (value.is_string()) {
            text = value.get<std::string>();
        } else if (value.is_number()) {
            text = format_number(value.get<double>());
        } else if (!value.is_boolean() || !value.get<bool>()) {
            return f.error(where, "must be a string, a number, or true for a flag");
        }
        if (name == "no-validate") {
            if (!value.is_boolean()) return f.error(where, "is a flag: give true");
        } else if (find_parameter(parameters, name) == nullptr) {
            return f.error(where, "lnslab solve has no option --" + name);
        } else if (Status s = set_parameter(probe, name, text); !s.is_ok()) {
            return f.error(where, s.message());
        }
        auto existing = std::find_if(out.begin(), out.end(), [&name](const auto& o) { return o.first == name; });
        if (existing != out.end()) out.erase(existing);
        out.emplace_back(name, text);
    }
    return Status::ok();
}

// Checks `value` as setting `setting` (a strategy, replan or initial solver name).
Status check_setting(Fields& f, const std::string& key, const std::string& setting, const std::string& value) {
    SessionConfig probe;
    if (Status s = set_parameter(probe, setting, value); !s.is_ok()) return f.error(key, s.message());
    return Status::ok();
}

Status read_map(const std::string& name, const json& entry, const std::string& maps_root,
                const std::vector<int>& default_scenarios, PlanMap& map) {
    if (!plain_name(name)) return Status::error("maps." + name + ": names are letters, digits and _ - . +");
    if (!entry.is_object()) return Status::error("maps." + name + ": must be an object");
    Fields f(entry, "maps." + name);
    map.name = name;
    std::string map_file = "{map}.map";
    std::string scenario_pattern = "{map}-random-{scenario}.scen";
    if (Status s = read_string(f, "map", map_file); !s.is_ok()) return s;
    if (Status s = read_string(f, "scen", scenario_pattern); !s.is_ok()) return s;
    if (scenario_pattern.find(kScenarioField) == std::string::npos) return f.error("scen", "must contain {scenario}");
    map.map_path = absolute_from(maps_root, with_map_name(map_file, name));
    map.scenario_pattern = absolute_from(maps_root, with_map_name(scenario_pattern, name));
    if (Status s = read_integer_list(f, "agents", map.agents, 1, false); !s.is_ok()) return s;
    if (map.agents.empty()) return f.error("agents", "missing (a list of agent counts)");
    map.scenarios = default_scenarios;
    if (Status s = read_integer_list(f, "scenarios", map.scenarios, 1, true); !s.is_ok()) return s;
    if (map.scenarios.empty()) return f.error("scenarios", "missing here and at the top level");
    return f.unknown_keys();
}

Status read_method(const json& entry, std::size_t index, const SolveOptionList& plan_options,
                   const std::string& plan_profile, PlanMethod& method) {
    if (!entry.is_object()) return Status::error("methods[" + std::to_string(index) + "]: must be an object");
    const auto name = entry.find("name");
    if (name == entry.end() || !name->is_string() || !plain_name(name->get<std::string>())) {
        return Status::error("methods[" + std::to_string(index) + "].name: missing or not letters, digits and _ - . +");
    }
    method.name = name->get<std::string>();
    Fields f(entry, "methods." + method.name);
    f.get("name");
    if (Status s = read_string(f, "strategy", method.strategy); !s.is_ok()) return s;
    if (method.strategy.empty()) return f.error("strategy", "missing");
    if (Status s = check_setting(f, "strategy", "strategy", method.strategy); !s.is_ok()) return s;
    if (Status s = read_integer_list(f, "sizes", method.sizes, 1, false); !s.is_ok()) return s;
    // A strategy's own replan solver (ori-nns: PBS), as `lnslab solve` applies it.
    const StrategyEntry* strategy = find_strategy(method.strategy);
    method.replan = strategy != nullptr && !strategy->default_replanner.empty() ? std::string(strategy->default_replanner) : "pp";
    if (Status s = read_string(f, "replan", method.replan); !s.is_ok()) return s;
    if (Status s = check_setting(f, "replan", "replan", method.replan); !s.is_ok()) return s;
    method.options = plan_options;
    if (Status s = read_options(f, "options", kSetByEvalForLns, method.options); !s.is_ok()) return s;
    method.profile = plan_profile;
    if (Status s = read_string(f, "profile", method.profile); !s.is_ok()) return s;
    return f.unknown_keys();
}

Status read_initial(const json* entry, const std::string& plan_profile, PlanInitial& initial) {
    initial.solvers = {"lns2"};
    initial.profile = plan_profile;
    if (entry == nullptr) return Status::ok();
    if (!entry->is_object()) return Status::error("initial: must be an object");
    Fields f(*entry, "initial");
    if (const json* solver = f.get("solver")) {
        initial.solvers.clear();
        if (solver->is_string()) {
            initial.solvers.push_back(solver->get<std::string>());
        } else if (solver->is_array() && !solver->empty()) {
            for (const json& s : *solver) {
                if (!s.is_string()) return f.error("solver", "must be a name or a list of names");
                initial.solvers.push_back(s.get<std::string>());
            }
        } else {
            return f.error("solver", "must be a name or a list of names");
        }
        for (const std::string& s : initial.solvers) {
            if (Status st = check_setting(f, "solver", "init", s); !st.is_ok()) return st;
        }
    }
    if (Status s = read_number(f, "time_limit", initial.time_limit_s, 0.0, true); !s.is_ok()) return s;
    if (Status s = read_options(f, "options", kSetByEvalForInitial, initial.options); !s.is_ok()) return s;
    if (Status s = read_string(f, "profile", initial.profile); !s.is_ok()) return s;
    return f.unknown_keys();
}

}  // namespace

std::string with_map_name(std::string text, const std::string& map_name) {
    for (std::size_t at = text.find("{map}"); at != std::string::npos; at = text.find("{map}", at + map_name.size())) {
        text.replace(at, 5, map_name);
    }
    return text;
}

std::string PlanMap::scenario_path(int scenario) const {
    std::string path = scenario_pattern;
    path.replace(path.find(kScenarioField), std::string(kScenarioField).size(), std::to_string(scenario));
    return path;
}

Result<Plan> parse_plan(const std::string& text, const PlanContext& context) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        return Status::error(std::string("not valid JSON: ") + e.what());
    }
    if (!root.is_object()) return Status::error("the plan must be a JSON object");
    Plan plan;
    plan.file = fs::absolute(context.plan_file).lexically_normal().string();
    const std::string plan_dir = fs::path(plan.file).parent_path().string();
    Fields f(root, "");
    plan.name = fs::path(context.plan_file).stem().string();
    if (Status s = read_string(f, "name", plan.name); !s.is_ok()) return s;
    if (!plain_name(plan.name)) return f.error("name", "letters, digits and _ - . + only");

    // The plan's folder, else $LNSLAB_MAPS (relative to where lnslab runs), else the build's.
    std::string maps_root = absolute_from(context.working_dir, !context.maps_env.empty() ? context.maps_env : context.default_maps);
    if (const json* root_field = f.get("maps_root")) {
        if (!root_field->is_string()) return f.error("maps_root", "must be a string");
        maps_root = absolute_from(plan_dir, root_field->get<std::string>());
    }

    std::vector<int> scenarios;
    if (Status s = read_integer_list(f, "scenarios", scenarios, 1, true); !s.is_ok()) return s;
    const json* maps = f.get("maps");
    if (maps == nullptr || !maps->is_object() || maps->empty()) {
        return f.error("maps", "missing (an object of map names and their agent counts)");
    }
    for (const auto& [name, entry] : maps->items()) {
        PlanMap map;
        if (Status s = read_map(name, entry, maps_root, scenarios, map); !s.is_ok()) return s;
        plan.maps.push_back(std::move(map));
    }

    std::string profile;
    if (Status s = read_string(f, "profile", profile); !s.is_ok()) return s;
    SolveOptionList options;
    if (Status s = read_options(f, "options", kSetByEvalForLns, options); !s.is_ok()) return s;
    if (Status s = read_initial(f.get("initial"), profile, plan.initial); !s.is_ok()) return s;

    const json* methods = f.get("methods");
    if (methods == nullptr || !methods->is_array()) return f.error("methods", "missing (a list; [] runs the initial states only)");
    for (std::size_t i = 0; i < methods->size(); ++i) {
        PlanMethod method;
        if (Status s = read_method((*methods)[i], i, options, profile, method); !s.is_ok()) return s;
        for (const PlanMethod& other : plan.methods) {
            if (other.name == method.name) return Status::error("methods: two methods are named '" + method.name + "'");
        }
        plan.methods.push_back(std::move(method));
    }

    const json* limits = f.get("time_limits");
    const bool initial_only = plan.methods.empty();
    if (initial_only && limits != nullptr && !(limits->is_array() && limits->empty())) {
        return f.error("time_limits", "must be absent or [] in a plan without methods (initial states only)");
    }
    if (!initial_only && (limits == nullptr || !limits->is_array() || limits->empty())) {
        return f.error("time_limits", "missing (a list of LNS seconds, e.g. [60, 300])");
    }
    for (const json& t : initial_only ? json::array() : *limits) {
        if (!t.is_number() || !(t.get<double>() > 0.0) || !std::isfinite(t.get<double>())) {
            return f.error("time_limits", "must be positive numbers");
        }
        plan.time_limits_s.push_back(t.get<double>());
    }
    std::sort(plan.time_limits_s.begin(), plan.time_limits_s.end());
    plan.time_limits_s.erase(std::unique(plan.time_limits_s.begin(), plan.time_limits_s.end()), plan.time_limits_s.end());

    plan.seeds = {0};
    if (const json* seeds = f.get("seeds")) {
        plan.seeds.clear();
        if (!seeds->is_array() || seeds->empty()) return f.error("seeds", "must be a list of non-negative integers");
        for (const json& s : *seeds) {
            if (!s.is_number_unsigned()) return f.error("seeds", "must be a list of non-negative integers");
            plan.seeds.push_back(s.get<std::uint64_t>());
        }
    }

    if (Status s = read_integer(f, "memory_mib", plan.memory_cap_mib, 0); !s.is_ok()) return s;
    if (const json* guard = f.get("wall_guard")) {
        if (!guard->is_object()) return f.error("wall_guard", "must be an object {factor, slack_s}");
        Fields g(*guard, "wall_guard");
        if (Status s = read_number(g, "factor", plan.guard_factor, 0.0, false); !s.is_ok()) return s;
        if (Status s = read_number(g, "slack_s", plan.guard_slack_s, 0.0, false); !s.is_ok()) return s;
        if (Status s = g.unknown_keys(); !s.is_ok()) return s;
    }
    std::int64_t retries = plan.retries;
    if (Status s = read_integer(f, "retries", retries, 0); !s.is_ok()) return s;
    plan.retries = static_cast<int>(std::min<std::int64_t>(retries, 1000));
    if (Status s = read_number(f, "stall_limit_s", plan.stall_limit_s, 0.0, false); !s.is_ok()) return s;

    std::string run_dir = (fs::path("runs") / plan.name).string();
    if (Status s = read_string(f, "run_dir", run_dir); !s.is_ok()) return s;
    plan.run_dir = absolute_from(context.working_dir, run_dir);
    if (Status s = f.unknown_keys(); !s.is_ok()) return s;
    return plan;
}

Status check_plan_files(const Plan& plan) {
    for (const PlanMap& map : plan.maps) {
        std::vector<std::string> files = {map.map_path};
        for (const int scenario : map.scenarios) files.push_back(map.scenario_path(scenario));
        for (const std::string& file : files) {
            std::error_code ec;
            if (!fs::is_regular_file(file, ec)) {
                return Status::error("maps." + map.name + ": no file '" + file + "' (set maps_root in the plan or $LNSLAB_MAPS)");
            }
        }
    }
    // Files that text options (models) name, on each map, from the folder lnslab eval runs in.
    const std::vector<Parameter> parameters = session_parameters();
    const auto check_options = [&](const std::string& where, const SolveOptionList& options) {
        for (const auto& [name, value] : options) {
            const Parameter* parameter = find_parameter(parameters, name);
            if (parameter == nullptr || parameter->type != OptionType::kText) continue;
            for (const PlanMap& map : plan.maps) {
                const std::string file = with_map_name(value, map.name);
                std::error_code ec;
                if (!fs::is_regular_file(file, ec)) {
                    return Status::error(where + ".options." + name + ": no file '" + file + "' for map " + map.name);
                }
            }
        }
        return Status::ok();
    };
    if (Status s = check_options("initial", plan.initial.options); !s.is_ok()) return s;
    for (const PlanMethod& method : plan.methods) {
        if (Status s = check_options("methods." + method.name, method.options); !s.is_ok()) return s;
    }
    return Status::ok();
}

Result<Plan> load_plan(const PlanContext& context) {
    Result<std::string> text = read_text_file(context.plan_file);
    if (!text.is_ok()) return text.status();
    Result<Plan> plan = parse_plan(text.value(), context);
    if (!plan.is_ok()) return Status::error(context.plan_file + ": " + plan.message());
    return plan;
}

}  // namespace lnslab::native
