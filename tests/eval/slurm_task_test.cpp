// The Slurm side without Slurm: result lines and task lists round trip, the sbatch script's
// resource lines come from the plan, and running the tasks of a written submission by hand then
// collecting gives the rows of a local run; collecting twice changes nothing.

#include <filesystem>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "eval/cells.hpp"
#include "eval/slurm_submit.hpp"
#include "eval/slurm_task.hpp"
#include "eval_support.hpp"

namespace lnslab::testing {
namespace {

namespace fs = std::filesystem;
using native::AttemptOutcome;
using native::CellStatus;

TEST(EvalSlurm, ResultLinesRoundTrip) {
    AttemptOutcome o;
    o.status = CellStatus::kTimeout;
    o.signal = 9;
    o.message = "killed by the wall-clock guard after 180 s";
    o.command = "lnslab solve --map 'a b.map'";
    o.started_at = "2025-01-01T00:00:00.000Z";
    o.finished_at = "2025-01-01T00:03:00.000Z";
    o.wall_s = 180.5;
    o.result = "{\n  \"final\": {\n    \"delay\": 12\n  }\n}\n";
    const std::string line = native::outcome_line("lns/m/a1/s1/seed0/lns2/RW/m4/t60", o);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    const auto parsed = native::parse_outcome_line(line);
    ASSERT_TRUE(parsed.is_ok()) << parsed.message();
    EXPECT_EQ(parsed.value().first, "lns/m/a1/s1/seed0/lns2/RW/m4/t60");
    const AttemptOutcome& p = parsed.value().second;
    EXPECT_EQ(p.status, o.status);
    EXPECT_EQ(p.signal, 9);
    EXPECT_FALSE(p.exit_code.has_value());
    EXPECT_EQ(p.message, o.message);
    EXPECT_EQ(p.command, o.command);
    EXPECT_EQ(p.started_at, o.started_at);
    EXPECT_EQ(p.finished_at, o.finished_at);
    EXPECT_EQ(p.wall_s, 180.5);
    EXPECT_EQ(p.result, o.result);
    EXPECT_FALSE(native::parse_outcome_line("{\"key\": 1}").is_ok());
    EXPECT_FALSE(native::parse_outcome_line("{\"key\": \"k\", \"status\": \"odd\"}").is_ok());
}

TEST(EvalSlurm, TaskListsRoundTrip) {
    native::TaskList list;
    list.chunks = {{{"a", "--seed 0"}, {"b", "--seed 1"}}, {{"c", ""}}};
    const auto parsed = native::parse_task_list(native::task_list_text(list));
    ASSERT_TRUE(parsed.is_ok());
    EXPECT_EQ(parsed.value().chunks, list.chunks);
    EXPECT_EQ(native::task_result_path("/r/slurm/1/lns.tasks", 3), "/r/slurm/1/lns-3.jsonl");
}

TEST(EvalSlurm, ChunksHoldAboutTenMinutesAndAtMostAThousandTasks) {
    std::vector<native::Cell> cells(50);
    for (std::size_t i = 0; i < cells.size(); ++i) {
        cells[i].key = "k" + std::to_string(i);
        cells[i].estimate_s = 61.0;
    }
    EXPECT_EQ(native::chunk_cells(cells, 0).size(), 6u) << "9 cells of 61 s a task";
    EXPECT_EQ(native::chunk_cells(cells, 20).size(), 3u);
    EXPECT_EQ(native::chunk_cells(cells, 20).back().size(), 10u);
    cells.resize(30000);
    for (native::Cell& c : cells) c.estimate_s = 1.0;
    EXPECT_EQ(native::chunk_cells(cells, 0).size(), 50u);
    for (native::Cell& c : cells) c.estimate_s = 601.0;
    EXPECT_EQ(native::chunk_cells(cells, 0).size(), 1000u);
}

TEST(EvalSlurm, TheScriptAsksForOneCpuTheCapPlusAMarginAndTheChunksTime) {
    TempDir dir;
    Result<native::Plan> plan = parse_test_plan(
        R"({"name": "p", "maps": {"m": {"agents": [5]}}, "scenarios": [1], "memory_mib": 1024,
            "methods": [{"name": "R", "strategy": "random"}], "time_limits": [60]})",
        dir.path());
    ASSERT_TRUE(plan.is_ok()) << plan.message();
    native::SlurmArray array;
    array.kind = "lns";
    array.task_list = "/runs/p/slurm/2/lns.tasks";
    array.tasks = 4;
    array.cells = 35;
    array.minutes = 21;
    native::SlurmSubmitOptions options;
    options.lnslab = "/opt/lnslab";
    options.eval_args = {"--memory-cap", "1024"};
    const std::string script = native::sbatch_script(plan.value(), array, options);
    for (const std::string line : {"#SBATCH --job-name=lnslab-p-lns\n", "#SBATCH --array=0-3\n", "#SBATCH --cpus-per-task=1\n",
                                   "#SBATCH --mem=1536M\n", "#SBATCH --time=21\n", "#SBATCH --output=/runs/p/slurm/2/lns-%a.out\n"}) {
        EXPECT_NE(script.find(line), std::string::npos) << line << "\n" << script;
    }
    EXPECT_NE(script.find("\nexec /opt/lnslab eval " + dir.file("plan.json") + " --run-dir " + dir.file("run") +
                          " --task-list /runs/p/slurm/2/lns.tasks --memory-cap 1024 --task \"$SLURM_ARRAY_TASK_ID\"\n"),
              std::string::npos)
        << script;
}

TEST(EvalSlurm, TasksRunByHandThenCollectedMatchALocalRun) {
    TempDir dir;
    write_file(dir.file("plan.json"), bundled_plan(R"("scenarios": [1, 2], "options": {"max-iterations": 200},
        "methods": [{"name": "RW", "strategy": "random-walk", "sizes": [4, 8]}, {"name": "RWP", "strategy": "random-walk-prob", "sizes": [8]}],
        "time_limits": [30])"));
    const std::string plan = dir.file("plan.json");
    ASSERT_EQ(run_lnslab({"eval", plan, "--run-dir", dir.file("local"), "--jobs", "2"}, dir.file("local.log")), 0)
        << read_file(dir.file("local.log"));
    ASSERT_EQ(run_lnslab({"eval", plan, "--run-dir", dir.file("slurm"), "--slurm", "--no-submit", "--chunk", "4"}, dir.file("submit.log")), 0)
        << read_file(dir.file("submit.log"));
    const std::string submission = dir.file("slurm/slurm/1");
    EXPECT_TRUE(fs::exists(submission + "/initial.sbatch"));
    EXPECT_NE(read_file(submission + "/lns.sbatch").find("#SBATCH --array=0-1\n"), std::string::npos) << "6 cells in chunks of 4";
    // An LNS task run before the initial states records its cells as no-initial.
    EXPECT_EQ(run_lnslab({"eval", plan, "--run-dir", dir.file("slurm"), "--task-list", submission + "/lns.tasks", "--task", "1"},
                         dir.file("early.log")),
              0);
    EXPECT_NE(read_file(submission + "/lns-1.jsonl").find("\"status\":\"no-initial\""), std::string::npos);
    fs::remove(submission + "/lns-1.jsonl");
    ASSERT_EQ(run_lnslab({"eval", plan, "--run-dir", dir.file("slurm"), "--task-list", submission + "/initial.tasks", "--task", "0"},
                         dir.file("task.log")),
              0)
        << read_file(dir.file("task.log"));
    for (const char* task : {"0", "1"}) {
        ASSERT_EQ(run_lnslab({"eval", plan, "--run-dir", dir.file("slurm"), "--task-list", submission + "/lns.tasks", "--task", task},
                             dir.file("task.log")),
                  0)
            << read_file(dir.file("task.log"));
    }
    for (const auto& [key, row] : rows_by_key(dir.file("slurm/results.sqlite"))) {
        EXPECT_EQ(row.status, CellStatus::kPending) << key << ": tasks never write the database";
    }
    for (int pass = 0; pass < 2; ++pass) {
        ASSERT_EQ(run_lnslab({"eval", plan, "--run-dir", dir.file("slurm"), "--collect"}, dir.file("collect.log")), 0);
        EXPECT_NE(read_file(dir.file("collect.log")).find(pass == 0 ? "collected 8 new result lines from 3 files" : "collected 0 new"),
                  std::string::npos)
            << read_file(dir.file("collect.log"));
    }
    const auto local = rows_by_key(dir.file("local/results.sqlite"));
    const auto slurm = rows_by_key(dir.file("slurm/results.sqlite"));
    ASSERT_EQ(local.size(), slurm.size());
    for (const auto& [key, row] : local) {
        const native::CellRow& other = slurm.at(key);
        EXPECT_EQ(other.status, CellStatus::kDone) << key;
        EXPECT_EQ(other.attempts, 1) << key << ": collected once";
        const auto a = nlohmann::json::parse(row.last.result);
        const auto b = nlohmann::json::parse(other.last.result);
        EXPECT_EQ(a.at("solution_hash"), b.at("solution_hash")) << key;
        EXPECT_EQ(a.at("final"), b.at("final")) << key;
        EXPECT_EQ(a.value("iterations", -1), b.value("iterations", -1)) << key;
    }
    // Everything is done: a new submission has nothing to do.
    ASSERT_EQ(run_lnslab({"eval", plan, "--run-dir", dir.file("slurm"), "--slurm", "--no-submit"}, dir.file("again.log")), 0);
    EXPECT_NE(read_file(dir.file("again.log")).find("nothing to submit"), std::string::npos) << read_file(dir.file("again.log"));
}

}  // namespace
}  // namespace lnslab::testing
