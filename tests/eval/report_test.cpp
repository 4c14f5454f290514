// lnslab report on a synthetic database: best sizes, means over scenarios, ranks and their marks,
// agent levels, PP vs PBS, initial-solver delays, overheads when results carry them, the
// resampled curves of summary.json, and the report command's files (figures when matplotlib is
// there).

#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "eval/cells.hpp"
#include "eval/result_db.hpp"
#include "eval_support.hpp"
#include "report/report_input.hpp"
#include "report/report_model.hpp"
#include "report/report_writers.hpp"

namespace lnslab::testing {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using native::Cell;
using native::CellKind;
using native::CellStatus;

// Builds a database row by row, as lnslab eval would have filled it.
class SyntheticDb {
public:
    explicit SyntheticDb(const std::string& path) : db_(native::ResultDb::open(path).value()) {}

    void initial(const std::string& map, int agents, int scenario, const std::string& solver, std::optional<int> delay, double time_s = 0.5) {
        Cell c = base(map, agents, scenario, solver);
        c.kind = CellKind::kInitial;
        c.key = "init/" + map + "/a" + std::to_string(agents) + "/s" + std::to_string(scenario) + "/seed0/" + solver;
        json result = {{"initial", {{"delay", delay ? json(*delay) : json(nullptr)}, {"time_s", time_s}}}};
        if (delay) result["final"] = {{"delay", *delay}};
        add(c, delay ? CellStatus::kDone : CellStatus::kUnsolved, result);
    }

    // An LNS cell whose curve falls linearly from `start` to `end` in ten steps over its time limit.
    void lns(const std::string& map, int agents, int scenario, const std::string& method, const std::string& replan,
             std::optional<int> size, double limit, double end, double auc, double iterations, json extra = json::object(),
             CellStatus status = CellStatus::kDone) {
        Cell c = base(map, agents, scenario, "lns2");
        c.kind = CellKind::kLns;
        c.method = method;
        c.strategy = method.rfind("RW-", 0) == 0 || method == "RW" ? "random-walk" : method == "RWP" ? "random-walk-prob" : "adaptive";
        c.replan = replan;
        c.size = size;
        c.time_limit_s = limit;
        c.key = "lns/" + map + "/a" + std::to_string(agents) + "/s" + std::to_string(scenario) + "/" + method + "/" + replan + "/m" +
                (size ? std::to_string(*size) : "-") + "/t" + std::to_string(limit);
        json curve = json::array();
        const double start = end + 100;
        for (int k = 0; k <= 10; ++k) {
            curve.push_back({{"core_time_s", limit * k / 10}, {"iteration", iterations * k / 10}, {"delay", start - (start - end) * k / 10}});
        }
        // Delays and iterations are integers, as lnslab solve writes them.
        json result = {{"initial", {{"delay", static_cast<long long>(start)}}}, {"final", {{"delay", static_cast<long long>(end)}}},
                       {"auc_1e4", auc}, {"iterations", static_cast<long long>(iterations)},
                       {"core_time_s", limit}, {"curve", curve}};
        result.update(extra);
        add(c, status, result);
    }

    native::ResultDb& db() { return db_; }

private:
    Cell base(const std::string& map, int agents, int scenario, const std::string& solver) {
        Cell c;
        c.map = map;
        c.agents = agents;
        c.scenario = scenario;
        c.init_solver = solver;
        c.ordinal = next_++;
        c.settings = "s";
        return c;
    }
    void add(const Cell& c, CellStatus status, const json& result) {
        ASSERT_TRUE(db_.sync_cells({c}).is_ok());
        ASSERT_TRUE(db_.mark_running(c.key, "cmd", "t0").is_ok());
        native::AttemptOutcome o;
        o.status = status;
        o.result = result.dump();
        ASSERT_TRUE(db_.finish_attempt(c.key, o).is_ok());
    }

    native::ResultDb db_;
    int next_ = 0;
};

native::Report report_of(native::ResultDb& db) {
    return native::build_report(db, 5).value();
}

// Two maps; on "warehouse" two agent counts. On empty+400 RW-PBS wins, RW (at M=8) is second;
// RWP wins warehouse+300.
void fill(SyntheticDb& s) {
    for (int scen = 1; scen <= 2; ++scen) {
        s.initial("empty", 400, scen, "lns2", 1000 + scen);
        s.initial("warehouse", 200, scen, "lns2", 500);
        s.initial("warehouse", 300, scen, "lns2", scen == 1 ? std::optional<int>(900) : std::nullopt);
        s.initial("warehouse", 300, scen, "lacam2", 2000);
        // empty+400: RW's M=8 mean 105 beats its M=4 (120); RWP 110; ADP 110 with lower AUC than RWP.
        s.lns("empty", 400, scen, "RW", "pp", 4, 60, 120, 2.0, 1000);
        s.lns("empty", 400, scen, "RW", "pp", 8, 60, scen == 1 ? 100 : 110, 1.5, 800);
        s.lns("empty", 400, scen, "RWP", "pp", 8, 60, 110, 1.4, 900);
        s.lns("empty", 400, scen, "ADP", "pp", 8, 60, 110, 1.2, 700);
        s.lns("empty", 400, scen, "RW-PBS", "pbs", 8, 60, 90, 1.0, 50);
        s.lns("warehouse", 200, scen, "RW", "pp", 8, 60, 50, 0.5, 500);
    }
    s.lns("warehouse", 300, 1, "RW", "pp", 8, 60, 300, 3.0, 400);
    s.lns("warehouse", 300, 1, "RWP", "pp", 8, 60, 200, 2.0, 400,
          {{"overhead", {{"proposition_s", 6.0}, {"prediction_s", 30.0}, {"calls", 7}}}});
    s.lns("warehouse", 300, 1, "ADP", "pp", 8, 60, 250, 2.5, 400, json::object(), CellStatus::kFailed);
}

TEST(EvalReport, AgentLevelsNameThePapersRows) {
    EXPECT_EQ(native::agent_level(0, 1), "");
    EXPECT_EQ(native::agent_level(4, 5), "highest");
    EXPECT_EQ(native::agent_level(2, 5), "medium");
    EXPECT_EQ(native::agent_level(0, 5), "lowest");
    EXPECT_EQ(native::agent_level(1, 5), "level 2 of 5");
    EXPECT_EQ(native::agent_level(1, 2), "highest");
    EXPECT_EQ(native::agent_level(0, 2), "lowest");
}

TEST(EvalReport, EachMethodAtItsBestSizeRankedPerSetting) {
    TempDir dir;
    SyntheticDb s(dir.file("results.sqlite"));
    fill(s);
    const native::Report r = report_of(s.db());
    EXPECT_EQ(r.lns_cells, 15);
    EXPECT_EQ(r.runs, 14);
    ASSERT_EQ(r.settings.size(), 3u);
    const native::SettingResult& empty = r.settings[0];
    EXPECT_EQ(empty.map, "empty");
    EXPECT_EQ(empty.level, "");
    ASSERT_EQ(empty.methods.size(), 4u);
    const native::MethodResult& rw = empty.methods[0];
    EXPECT_EQ(rw.best.method, "RW");
    EXPECT_EQ(rw.best.size, 8);
    EXPECT_EQ(rw.best.delay_mean, 105);
    EXPECT_EQ(rw.worst.size, 4);
    EXPECT_EQ(rw.delay_rank, 2);
    EXPECT_EQ(rw.auc_rank, 4);
    EXPECT_EQ(empty.methods[1].best.method, "RWP");
    EXPECT_EQ(empty.methods[2].best.method, "ADP");
    EXPECT_EQ(empty.methods[3].best.method, "RW-PBS");
    EXPECT_EQ(empty.methods[3].delay_rank, 1);
    EXPECT_EQ(empty.methods[1].delay_rank, 3);
    EXPECT_EQ(empty.methods[2].delay_rank, 3) << "ties share a rank";
    EXPECT_EQ(empty.methods[2].auc_rank, 2);
    EXPECT_EQ(empty.methods[1].auc_rank, 3);
    EXPECT_EQ(empty.sizes.size(), 5u);

    EXPECT_EQ(r.settings[1].map, "warehouse");
    EXPECT_EQ(r.settings[1].agents, 200);
    EXPECT_EQ(r.settings[1].level, "lowest");
    EXPECT_EQ(r.settings[2].level, "highest");
    ASSERT_EQ(r.settings[2].methods.size(), 2u) << "ADP's failed cell is left out";
    EXPECT_EQ(r.settings[2].methods[1].best.overhead_percent, (std::map<std::string, double>{{"prediction", 50.0}, {"proposition", 10.0}}));
    // Tables: empty+400 has one agent count (level ""), warehouse two.
    ASSERT_EQ(r.tables.size(), 3u);
    EXPECT_EQ(r.tables[0].settings, std::vector<int>{0});
    EXPECT_EQ(r.tables[0].methods, (std::vector<std::string>{"RW", "RWP", "ADP", "RW-PBS"}));
    ASSERT_EQ(r.replan_pairs.size(), 1u);
    EXPECT_EQ(r.replan_pairs[0].pp.method, "RW");
    EXPECT_EQ(r.replan_pairs[0].pbs.method, "RW-PBS");
}

TEST(EvalReport, CurvesAreStepFunctionsResampledWithABand) {
    TempDir dir;
    SyntheticDb s(dir.file("results.sqlite"));
    fill(s);
    const native::Report r = report_of(s.db());
    const native::MethodResult& rwp = r.settings[0].methods[1];
    // Two runs each falling 210 → 110 over 60 s; 5 grid points: 0, 15, 30, 45, 60 s. The curve
    // holds each value until the next point (every 6 s): at 15 s the value of 12 s.
    EXPECT_EQ(rwp.time_curve.x, (std::vector<double>{0, 15, 30, 45, 60}));
    EXPECT_EQ(rwp.time_curve.mean, (std::vector<double>{210, 190, 160, 140, 110}));
    const native::MethodResult& rw = r.settings[0].methods[0];
    EXPECT_EQ(rw.best.runs, 2);
    EXPECT_EQ(rw.time_curve.min.back(), 100);
    EXPECT_EQ(rw.time_curve.max.back(), 110);
    EXPECT_EQ(rw.time_curve.mean.back(), 105);
    const native::MethodResult& pbs = r.settings[0].methods[3];
    EXPECT_EQ(pbs.time_curve.min, pbs.time_curve.max) << "both PBS runs equal";
    const native::SettingResult& empty = r.settings[0];
    const native::MethodResult& adp = empty.methods[2];
    EXPECT_EQ(adp.iteration_curve.x, (std::vector<double>{0, 175, 350, 525, 700}));
    // RW at M=8 with pp (mean of 100 and 110) is in sizes, with its band.
    const auto rw8 = std::find_if(empty.sizes.begin(), empty.sizes.end(),
                                  [](const native::SizeStats& st) { return st.method == "RW" && st.replan == "pp" && st.size == 8; });
    ASSERT_NE(rw8, empty.sizes.end());
    EXPECT_EQ(rw8->delay_mean, 105);
    EXPECT_EQ(rw8->delay_min, 100);
    EXPECT_EQ(rw8->delay_max, 110);
}

TEST(EvalReport, MarkdownMarksFirstAndSecondAndListsEveryTable) {
    TempDir dir;
    SyntheticDb s(dir.file("results.sqlite"));
    fill(s);
    const native::Report r = report_of(s.db());
    const std::string md = native::report_markdown(r, "db");
    EXPECT_NE(md.find("From `db`: 14 of 15 LNS cells done."), std::string::npos) << md;
    EXPECT_NE(md.find("## Final delay and AUC (×10⁴): initial solver lns2, 60 s\n\n| Method | empty+400 delay | AUC |\n"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| RW | *105.0* | 1.5 |\n| RWP | 110.0 | 1.4 |\n| ADP | 110.0 | *1.2* |\n| RW-PBS | **90.0** | **1.0** |\n"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("initial solver lns2, 60 s, highest agent counts"), std::string::npos);
    EXPECT_NE(md.find("| RW | *300.0* | *3.0* |\n| RWP | **200.0** | **2.0** |\n"), std::string::npos) << md;
    EXPECT_NE(md.find("| RW | 8 (2) |\n"), std::string::npos) << md;
    EXPECT_NE(md.find("| RW | 105.0 (M=8) | 120.0 (M=4) |"), std::string::npos) << md;
    EXPECT_NE(md.find("## PP vs PBS"), std::string::npos);
    EXPECT_NE(md.find("| empty+400, lns2, 60 s | random-walk | 8 | 105.0 | **90.0** | 0.8 | 0.05 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| Solver | empty+400 | warehouse+200 | warehouse+300 |\n"), std::string::npos) << md;
    EXPECT_NE(md.find("| lns2 | 1001.5 | 500.0 | 900.0 (1/2) |\n| lacam2 | – | – | 2000.0 |\n"), std::string::npos) << md;
    EXPECT_NE(md.find("| RWP | 50.0% | 10.0% |"), std::string::npos) << md;
    EXPECT_NE(md.find("warehouse+300 prediction | warehouse+300 proposition |"), std::string::npos) << md;
}

TEST(EvalReport, NoOverheadsAndNoDoneCellsAreSaidPlainly) {
    TempDir dir;
    SyntheticDb s(dir.file("results.sqlite"));
    s.initial("empty", 400, 1, "lns2", 1000);
    const std::string md = native::report_markdown(report_of(s.db()), "db");
    EXPECT_NE(md.find("No LNS cell is done yet."), std::string::npos) << md;
    EXPECT_NE(md.find("No method reports overheads (result keys `overhead.<name>_s`)."), std::string::npos) << md;
}

TEST(EvalReport, CsvAndSummaryCarryTheSameNumbers) {
    TempDir dir;
    SyntheticDb s(dir.file("results.sqlite"));
    fill(s);
    const native::Report r = report_of(s.db());
    const auto csv = native::report_csv(r);
    EXPECT_EQ(csv.at("best.csv").substr(0, csv.at("best.csv").find('\n')),
              "initial,time_limit_s,level,map,agents,method,strategy,replan,variant,size,runs,final_delay_mean,final_delay_min,"
              "final_delay_max,auc_1e4_mean,iterations_mean,delay_rank,auc_rank,worst_size,worst_final_delay_mean");
    EXPECT_NE(csv.at("best.csv").find("\nlns2,60,,empty,400,RWP,random-walk-prob,pp,,8,2,110,110,110,1.4,900,3,3,8,110\n"), std::string::npos)
        << csv.at("best.csv");
    EXPECT_NE(csv.at("initial.csv").find("\nlns2,warehouse,300,2,1,900,0.5\n"), std::string::npos) << csv.at("initial.csv");
    EXPECT_NE(csv.at("replan.csv").find("\nlns2,60,,empty,400,random-walk,8,,105,90,800,50\n"), std::string::npos) << csv.at("replan.csv");
    EXPECT_NE(csv.at("overheads.csv").find("\nlns2,60,highest,warehouse,300,RWP,8,prediction,50\n"), std::string::npos);
    const json summary = json::parse(native::report_summary_json(r, "db"));
    EXPECT_EQ(summary["format"], "lnslab-report-1");
    EXPECT_EQ(summary["settings"].size(), 3u);
    const json& rwp = summary["settings"][0]["methods"][1];
    EXPECT_EQ(rwp["method"], "RWP");
    EXPECT_EQ(rwp["final_delay"]["mean"], 110.0);
    EXPECT_EQ(rwp["time_curve"]["mean"], json({210.0, 190.0, 160.0, 140.0, 110.0}));
    EXPECT_EQ(summary["tables"][2]["title"], "initial solver lns2, 60 s, highest agent counts");
    EXPECT_EQ(summary["initial"].size(), 4u);
}

TEST(EvalReport, TheCommandWritesTablesSummaryAndFigures) {
    TempDir dir;
    {
        SyntheticDb s(dir.file("results.sqlite"));
        fill(s);
    }
    ASSERT_EQ(run_lnslab({"report", dir.file("results.sqlite"), "--out", dir.file("report")}, dir.file("log")), 0) << read_file(dir.file("log"));
    for (const char* file : {"report.md", "best.csv", "sizes.csv", "initial.csv", "replan.csv", "overheads.csv", "summary.json"}) {
        EXPECT_TRUE(fs::exists(dir.file(std::string("report/") + file))) << file;
    }
    native::ResultDb db = native::ResultDb::open(dir.file("results.sqlite"), true).value();
    EXPECT_EQ(read_file(dir.file("report/report.md")), native::report_markdown(report_of(db), dir.file("results.sqlite")))
        << "the command writes what the model makes";
    if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") != 0) GTEST_SKIP() << "no python3-matplotlib here";
    for (const char* figure : {"delay-time-lns2-60s.svg", "delay-iteration-lns2-60s.svg", "size-best-worst-lns2-60s.svg",
                               "delay-time-lns2-60s-highest.svg", "delay-time-lns2-60s-lowest.svg"}) {
        const std::string svg = read_file(dir.file(std::string("report/") + figure));
        EXPECT_NE(svg.find("<svg"), std::string::npos) << figure << ": " << read_file(dir.file("log"));
    }
    EXPECT_FALSE(fs::exists(dir.file("report/size-best-worst-lns2-60s-highest.svg"))) << "one size per method there";
    EXPECT_EQ(run_lnslab({"report", dir.file("missing.sqlite"), "--out", dir.file("x")}, dir.file("missing.log")), 2);
}

}  // namespace
}  // namespace lnslab::testing
