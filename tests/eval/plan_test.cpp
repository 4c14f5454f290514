// Plans: parsing, defaults, the errors a bad plan gets, and how a plan expands into initial
// states and LNS cells with their command lines.

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>

#include "eval/cells.hpp"
#include "eval/plan.hpp"
#include "eval/plan_estimate.hpp"
#include "eval_support.hpp"
#include "lnslab/lns/parameters.hpp"

namespace lnslab::testing {
namespace {

namespace fs = std::filesystem;
using native::Cell;
using native::CellKind;
using native::Plan;

constexpr const char* kMethods =
    R"("methods": [{"name": "RW", "strategy": "random-walk", "sizes": [4, 8]},
                   {"name": "BANDIT", "strategy": "bandit"}], "time_limits": [60, 300])";

Plan parsed(const std::string& text) {
    TempDir dir;
    Result<Plan> plan = parse_test_plan(text, dir.path());
    EXPECT_TRUE(plan.is_ok()) << plan.message();
    return plan.is_ok() ? plan.value() : Plan{};
}

std::string parse_error(const std::string& text) {
    TempDir dir;
    Result<Plan> plan = parse_test_plan(text, dir.path());
    return plan.is_ok() ? "parsed" : plan.message();
}

TEST(EvalPlan, DefaultsFillWhatThePlanLeavesOut) {
    const Plan plan = parsed(R"({"maps": {"den520d": {"agents": [700, 500]}}, "scenarios": "1-3",
                                 "methods": [{"name": "RW", "strategy": "random-walk"}], "time_limits": [60]})");
    ASSERT_EQ(plan.maps.size(), 1u);
    EXPECT_EQ(plan.maps[0].map_path, bundled_maps() + "/den520d.map");
    EXPECT_EQ(plan.maps[0].scenario_path(3), bundled_maps() + "/den520d-random-3.scen");
    EXPECT_EQ(plan.maps[0].agents, (std::vector<int>{500, 700}));
    EXPECT_EQ(plan.maps[0].scenarios, (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(plan.name, "plan");
    EXPECT_EQ(plan.initial.solvers, std::vector<std::string>{"lns2"});
    EXPECT_EQ(plan.initial.time_limit_s, 10.0);
    EXPECT_EQ(plan.methods[0].replan, "pp");
    EXPECT_TRUE(plan.methods[0].sizes.empty());
    EXPECT_EQ(plan.seeds, std::vector<std::uint64_t>{0});
    EXPECT_EQ(plan.memory_cap_mib, 2048);
    EXPECT_EQ(plan.guard_factor, 2.0);
    EXPECT_EQ(plan.guard_slack_s, 60.0);
    EXPECT_EQ(plan.max_attempts(), 3);
}

TEST(EvalPlan, ReadsEveryField) {
    const Plan plan = parsed(R"({
      "name": "grid", "maps_root": "/data/maps", "profile": "paper",
      "maps": {"Paris_1_256": {"map": "city/{map}.map", "scen": "/elsewhere/{map}-even-{scenario}.scen",
                               "agents": [550], "scenarios": [2, 4]},
               "empty-32-32": {"agents": [400]}},
      "scenarios": "1-2,5",
      "initial": {"solver": ["lns2", "lacam2"], "time_limit": 5, "options": {"no-validate": true}},
      "options": {"accept": "strict", "clock": "core"},
      "methods": [{"name": "RWP", "strategy": "random-walk-prob", "sizes": [16, 8], "replan": "pbs",
                   "options": {"accept": "non-worsening", "pbs-node-limit": 500}, "profile": "lnslab"},
                  {"name": "ADP", "strategy": "adaptive", "sizes": [8]}],
      "time_limits": [300, 60], "seeds": [3, 1], "memory_mib": 1024,
      "wall_guard": {"factor": 1.5, "slack_s": 20}, "retries": 0, "run_dir": "out/grid"})");
    EXPECT_EQ(plan.name, "grid");
    EXPECT_EQ(plan.maps[0].name, "Paris_1_256");
    EXPECT_EQ(plan.maps[0].map_path, "/data/maps/city/Paris_1_256.map");
    EXPECT_EQ(plan.maps[0].scenario_path(4), "/elsewhere/Paris_1_256-even-4.scen");
    EXPECT_EQ(plan.maps[0].scenarios, (std::vector<int>{2, 4}));
    EXPECT_EQ(plan.maps[1].scenarios, (std::vector<int>{1, 2, 5}));
    EXPECT_EQ(plan.initial.solvers, (std::vector<std::string>{"lns2", "lacam2"}));
    EXPECT_EQ(plan.initial.profile, "paper");
    EXPECT_EQ(plan.initial.time_limit_s, 5.0);
    EXPECT_EQ(plan.initial.options, (native::SolveOptionList{{"no-validate", ""}}));
    const native::SolveOptionList rwp_options = {{"clock", "core"}, {"accept", "non-worsening"}, {"pbs-node-limit", "500"}};
    EXPECT_EQ(plan.methods[0].options, rwp_options);
    EXPECT_EQ(plan.methods[0].sizes, (std::vector<int>{8, 16}));
    EXPECT_EQ(plan.methods[0].replan, "pbs");
    EXPECT_EQ(plan.methods[0].profile, "lnslab");
    EXPECT_EQ(plan.methods[1].profile, "paper");
    EXPECT_EQ(plan.methods[1].options, (native::SolveOptionList{{"accept", "strict"}, {"clock", "core"}}));
    EXPECT_EQ(plan.time_limits_s, (std::vector<double>{60, 300}));
    EXPECT_EQ(plan.seeds, (std::vector<std::uint64_t>{3, 1}));
    EXPECT_EQ(plan.memory_cap_mib, 1024);
    EXPECT_EQ(plan.guard_factor, 1.5);
    EXPECT_EQ(plan.guard_slack_s, 20.0);
    EXPECT_EQ(plan.max_attempts(), 1);
}

TEST(EvalPlan, RunFolderDefaultsToRunsAndTheName) {
    TempDir dir;
    native::PlanContext context;
    context.plan_file = dir.file("paper-60s.json");
    context.working_dir = "/work/here";
    Result<Plan> plan = native::parse_plan(
        R"({"maps": {"m": {"agents": [1]}}, "scenarios": [1], "methods": [{"name": "R", "strategy": "random"}], "time_limits": [1]})",
        context);
    ASSERT_TRUE(plan.is_ok()) << plan.message();
    EXPECT_EQ(plan.value().name, "paper-60s");
    EXPECT_EQ(plan.value().run_dir, "/work/here/runs/paper-60s");
    EXPECT_EQ(plan.value().maps[0].map_path, "/work/here/m.map") << "no maps folder at all: the working folder";
}

TEST(EvalPlan, MapsFolderComesFromTheEnvironmentBeforeTheDefault) {
    TempDir dir;
    native::PlanContext context;
    context.plan_file = dir.file("p.json");
    context.maps_env = "/from/env";
    context.default_maps = "/built/in";
    Result<Plan> plan = native::parse_plan(
        R"({"maps": {"m": {"agents": [1]}}, "scenarios": [1], "methods": [{"name": "R", "strategy": "random"}], "time_limits": [1]})",
        context);
    ASSERT_TRUE(plan.is_ok()) << plan.message();
    EXPECT_EQ(plan.value().maps[0].map_path, "/from/env/m.map");
    context.maps_env = "shared/maps";
    context.working_dir = "/repo";
    plan = native::parse_plan(
        R"({"maps": {"m": {"agents": [1]}}, "scenarios": [1], "methods": [{"name": "R", "strategy": "random"}], "time_limits": [1]})",
        context);
    EXPECT_EQ(plan.value().maps[0].map_path, "/repo/shared/maps/m.map") << "a relative $LNSLAB_MAPS starts where lnslab runs";
    plan = native::parse_plan(
        R"({"maps_root": "../maps", "maps": {"m": {"agents": [1]}}, "scenarios": [1], "methods": [{"name": "R", "strategy": "random"}], "time_limits": [1]})",
        context);
    EXPECT_EQ(plan.value().maps[0].map_path, fs::path(dir.path()).parent_path().string() + "/maps/m.map") << "the plan's own folder wins, relative to the plan";
}

TEST(EvalPlan, BadPlansNameTheField) {
    const std::string maps = R"("maps": {"m": {"agents": [10]}}, "scenarios": [1], )";
    const std::string rw = R"("methods": [{"name": "RW", "strategy": "random-walk"}], )";
    EXPECT_EQ(parse_error("[1]"), "the plan must be a JSON object");
    EXPECT_EQ(parse_error("{").rfind("not valid JSON: ", 0), 0u) << parse_error("{");
    EXPECT_EQ(parse_error(R"({"methods": []})"), "maps: missing (an object of map names and their agent counts)");
    EXPECT_EQ(parse_error(R"({"maps": {"m": {"agents": [10]}}, )" + rw + R"("time_limits": [1]})"),
              "maps.m.scenarios: missing here and at the top level");
    EXPECT_EQ(parse_error("{" + maps + rw + R"("time_limits": [1], "seed": [1]})"), "seed: unknown field");
    EXPECT_EQ(parse_error("{" + maps + rw + R"("time_limits": []})"), "time_limits: missing (a list of LNS seconds, e.g. [60, 300])");
    EXPECT_EQ(parse_error("{" + maps + rw + R"("time_limits": [0]})"), "time_limits: must be positive numbers");
    EXPECT_EQ(parse_error("{" + maps + R"("time_limits": [1]})"), "methods: missing (a list; [] runs the initial states only)");
    EXPECT_EQ(parse_error("{" + maps + R"("methods": [], "time_limits": [60]})"),
              "time_limits: must be absent or [] in a plan without methods (initial states only)");
    EXPECT_EQ(parse_error("{" + maps + R"("methods": [{"name": "X", "strategy": "nope"}], "time_limits": [1]})"),
              "methods.X.strategy: " + [] {
                  SessionConfig c;
                  return set_parameter(c, "strategy", "nope").message();
              }());
    EXPECT_EQ(parse_error("{" + maps + R"("methods": [{"name": "X", "strategy": "random", "options": {"time-limit": 5}}], "time_limits": [1]})"),
              "methods.X.options.time-limit: is set by the plan's own fields, not as an option");
    EXPECT_EQ(parse_error("{" + maps + R"("methods": [{"name": "X", "strategy": "random", "options": {"warp": 5}}], "time_limits": [1]})"),
              "methods.X.options.warp: lnslab solve has no option --warp");
    EXPECT_EQ(parse_error("{" + maps + R"("methods": [{"name": "X", "strategy": "random", "sizes": [0]}], "time_limits": [1]})"),
              "methods.X.sizes: must be a list of integers of at least 1");
    EXPECT_EQ(parse_error("{" + maps + R"("methods": [{"name": "a/b", "strategy": "random"}], "time_limits": [1]})"),
              "methods[0].name: missing or not letters, digits and _ - . +");
    EXPECT_EQ(parse_error("{" + maps + R"("methods": [{"name": "X", "strategy": "random"}, {"name": "X", "strategy": "random"}], "time_limits": [1]})"),
              "methods: two methods are named 'X'");
    EXPECT_EQ(parse_error(R"({"maps": {"m": {"agents": [10], "scen": "m.scen"}}, "scenarios": [1], )" + rw + R"("time_limits": [1]})"),
              "maps.m.scen: must contain {scenario}");
    EXPECT_EQ(parse_error(R"({"maps": {"m": {"agents": [10]}}, "scenarios": "3-1", )" + rw + R"("time_limits": [1]})"),
              "scenarios: must be a list of integers or a range like \"1-25\"");
    EXPECT_EQ(parse_error("{" + maps + rw + R"("time_limits": [1], "wall_guard": {"factor": -1}})"),
              "wall_guard.factor: must be at least 0");
}

TEST(EvalPlan, ExpandsInitialStatesThenCells) {
    const Plan plan = parsed(bundled_plan(std::string(R"("scenarios": [1, 2], "seeds": [0, 7], )") + kMethods));
    const std::vector<Cell> cells = native::expand_cells(plan);
    // 2 scenarios × 2 seeds initial states; per state (RW at 2 sizes + BANDIT) × 2 time limits.
    ASSERT_EQ(cells.size(), 4u + 4u * 3u * 2u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(cells[i].kind, CellKind::kInitial);
    EXPECT_EQ(cells[0].key, "init/lnslab-random-32-32-15/a100/s1/seed0/lns2");
    EXPECT_EQ(cells[1].key, "init/lnslab-random-32-32-15/a100/s1/seed7/lns2");
    EXPECT_EQ(cells[4].key, "lns/lnslab-random-32-32-15/a100/s1/seed0/lns2/RW/m4/t60");
    EXPECT_EQ(cells[4].initial_key, cells[0].key);
    EXPECT_EQ(cells[5].key, "lns/lnslab-random-32-32-15/a100/s1/seed0/lns2/RW/m4/t300");
    EXPECT_EQ(cells[8].key, "lns/lnslab-random-32-32-15/a100/s1/seed0/lns2/BANDIT/m-/t60");
    EXPECT_FALSE(cells[8].size.has_value());
    std::vector<std::string> keys;
    for (const Cell& c : cells) keys.push_back(c.key);
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end()) << "keys are unique";
    for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(cells[i].ordinal, static_cast<int>(i));
    EXPECT_EQ(cells[5].guard_s, 2.0 * 300 + 60);
    EXPECT_EQ(cells[0].guard_s, 2.0 * 10 + 60);
}

TEST(EvalPlan, CommandLinesStartCellsFromTheirStoredInitialState) {
    Plan plan = parsed(bundled_plan(R"("scenarios": [2], "profile": "paper", "initial": {"solver": "lacam2", "time_limit": 3},
        "options": {"max-iterations": 50, "no-validate": true},
        "methods": [{"name": "RW", "strategy": "random-walk", "sizes": [8], "replan": "pbs", "options": {"accept": "strict"}}],
        "time_limits": [60])"));
    plan.run_dir = "/runs/x";
    const std::vector<Cell> cells = native::expand_cells(plan);
    ASSERT_EQ(cells.size(), 2u);
    const std::string map = bundled_maps() + "/lnslab-random-32-32-15.map";
    const std::string scen = bundled_maps() + "/lnslab-random-32-32-15-2.scen";
    EXPECT_EQ(native::solve_command(plan, cells[0], "lnslab"),
              (std::vector<std::string>{"lnslab", "solve", "--map", map, "--scen", scen, "--agents", "100", "--seed", "0", "--profile",
                                        "paper", "--init", "lacam2", "--init-time-limit", "3", "--time-limit", "0", "--paths",
                                        "/runs/x/initial/init~lnslab-random-32-32-15~a100~s2~seed0~lacam2.paths.partial", "--out",
                                        "/runs/x/initial/init~lnslab-random-32-32-15~a100~s2~seed0~lacam2.json"}));
    EXPECT_EQ(native::solve_command(plan, cells[1], "lnslab"),
              (std::vector<std::string>{"lnslab", "solve", "--map", map, "--scen", scen, "--agents", "100", "--seed", "0",
                                        "--profile", "paper", "--strategy", "random-walk", "--neighborhood-size", "8", "--replan",
                                        "pbs", "--time-limit", "60", "--max-iterations", "50", "--no-validate", "--accept",
                                        "strict", "--init-paths",
                                        "/runs/x/initial/init~lnslab-random-32-32-15~a100~s2~seed0~lacam2.paths", "--out",
                                        "/runs/x/cells/lns~lnslab-random-32-32-15~a100~s2~seed0~lacam2~RW~m8~t60.json"}));
    EXPECT_EQ(cells[1].settings,
              "--agents 100 --seed 0 --profile paper --strategy random-walk --neighborhood-size 8 --replan pbs --time-limit 60 "
              "--max-iterations 50 --no-validate --accept strict");
    EXPECT_EQ(cells[1].variant, "--profile paper --max-iterations 50 --no-validate --accept strict");
}

TEST(EvalPlan, OptionValuesNameTheirCellsMapAndTheFilesTheyNameAreChecked) {
    Plan plan = parsed(bundled_plan(R"("scenarios": [1], "methods": [{"name": "C", "strategy": "contextual",
        "options": {"model": "no-such-folder/{map}-contextual.json"}}], "time_limits": [1])"));
    const std::vector<Cell> cells = native::expand_cells(plan);
    ASSERT_EQ(cells.size(), 2u);
    const std::vector<std::string> command = native::solve_command(plan, cells[1], "lnslab");
    const auto model = std::find(command.begin(), command.end(), "--model");
    ASSERT_NE(model, command.end());
    EXPECT_EQ(*(model + 1), "no-such-folder/lnslab-random-32-32-15-contextual.json");
    EXPECT_EQ(native::check_plan_files(plan).message(),
              "methods.C.options.model: no file 'no-such-folder/lnslab-random-32-32-15-contextual.json' for map "
              "lnslab-random-32-32-15");
}

TEST(EvalPlan, CommandLineTextQuotesForTheShell) {
    EXPECT_EQ(native::command_line_text({"lnslab", "--map", "a b.map", "it's", "x=1,2"}), "lnslab --map 'a b.map' 'it'\\''s' x=1,2");
}

TEST(EvalPlan, DryRunCountsRunsAndCoreHours) {
    const Plan plan = parsed(bundled_plan(std::string(R"("scenarios": "1-2", )") + kMethods));
    const std::vector<Cell> cells = native::expand_cells(plan);
    native::CellRow done;
    done.cell = cells[2];
    done.status = native::CellStatus::kDone;
    const native::PlanEstimate e = native::estimate_plan(cells, {done});
    EXPECT_EQ(e.initial, 2);
    EXPECT_EQ(e.lns, 12);
    EXPECT_EQ(e.lns_done, 1);
    // Initial states at their full 10 s, cells at their limit, each with a second of start-up.
    EXPECT_DOUBLE_EQ(e.total_s, 2 * 11.0 + 2 * 3 * (61.0 + 301.0));
    EXPECT_DOUBLE_EQ(e.left_s, e.total_s - cells[2].estimate_s);
    const std::string text = native::dry_run_text(plan, e, 2);
    EXPECT_NE(text.find("2 initial states (0 done)"), std::string::npos) << text;
    EXPECT_NE(text.find("12 LNS cells (1 done)"), std::string::npos) << text;
    EXPECT_NE(text.find("estimated 0.59 core hours left of 0.61"), std::string::npos) << text;
}

TEST(EvalPlan, MissingMapFilesAreNamedBeforeARun) {
    const Plan plan = parsed(R"({"maps": {"lnslab-random-32-32-15": {"scen": "{map}-{scenario}.scen", "agents": [10]}},
        "scenarios": [1, 3], "methods": [{"name": "R", "strategy": "random"}], "time_limits": [1]})");
    EXPECT_EQ(native::check_plan_files(plan).message(),
              "maps.lnslab-random-32-32-15: no file '" + bundled_maps() +
                  "/lnslab-random-32-32-15-3.scen' (set maps_root in the plan or $LNSLAB_MAPS)");
}

// The plans under bench/plans parse, and their sizes are what their documentation says.
TEST(EvalPlan, TheBenchPlansParse) {
    struct Expected {
        const char* file;
        int initial;
        int lns;
    };
    for (const Expected& e : {Expected{"tiny.json", 2, 6}, Expected{"paper-60s-medium-small.json", 12, 120},
                              Expected{"paper-60s-medium-small-lnslab.json", 12, 120}, Expected{"paper-full.json", 1500, 72000},
                              Expected{"svm-60s-medium.json", 30, 120}, Expected{"nns-60s-medium.json", 30, 120},
                              Expected{"contextual-prior-60s-medium.json", 30, 180},
                              Expected{"contextual-prior-60s-m16.json", 10, 20},
                              Expected{"contextual-8up-60s-medium.json", 30, 30},
                              Expected{"contextual-prior-8up-60s-medium.json", 30, 30},
                              Expected{"bandit-family-60s-medium.json", 30, 150},
                              Expected{"validation-60s-medium.json", 24, 72},
                              Expected{"seeds-60s-medium.json", 90, 270},
                              Expected{"seeds-60s-m16.json", 15, 30},
                              Expected{"seed0-60s-m16.json", 15, 30},
                              Expected{"init-max-lns2-lacam2.json", 240, 0},
                              Expected{"init-medium-eecbs.json", 360, 0},
                              Expected{"init-small-eecbs.json", 6, 0},
                              Expected{"lacam2-eecbs-60s-medium.json", 36, 108},
                              Expected{"lacam2-300s-max.json", 12, 12},
                              Expected{"eecbs-300s-medium.json", 12, 12}}) {
        native::PlanContext context;
        context.plan_file = std::string(LNSLAB_SOURCE_DIR) + "/bench/plans/" + e.file;
        context.working_dir = "/tmp";
        Result<Plan> plan = native::load_plan(context);
        ASSERT_TRUE(plan.is_ok()) << plan.message();
        const std::vector<Cell> cells = native::expand_cells(plan.value());
        const auto initial = std::count_if(cells.begin(), cells.end(), [](const Cell& c) { return c.kind == CellKind::kInitial; });
        EXPECT_EQ(initial, e.initial) << e.file;
        EXPECT_EQ(static_cast<int>(cells.size()) - initial, e.lns) << e.file;
    }
}

}  // namespace
}  // namespace lnslab::testing
