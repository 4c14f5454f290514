// lnslab eval runs for real: each cell a child `lnslab solve` from its stored initial state;
// failures classified (crashed, failed, oom, timeout, unsolved, no-initial) and retried up to the
// limit; a run killed with SIGKILL or stopped with SIGTERM leaves a consistent database and a
// rerun completes it with the same rows as an uninterrupted run; a stall of the whole machine
// reruns the runs it touched.

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>
#include <thread>

#include "eval/child_process.hpp"
#include "eval_support.hpp"

namespace lnslab::testing {
namespace {

namespace fs = std::filesystem;
using native::CellRow;
using native::CellStatus;

// 2 initial states and 8 LNS cells of about half a second each (an iteration limit, so every
// run is deterministic).
const std::string kResumePlan = bundled_plan(R"("scenarios": [1, 2], "options": {"max-iterations": 2000},
    "methods": [{"name": "RW", "strategy": "random-walk", "sizes": [4, 8]}, {"name": "RWP", "strategy": "random-walk-prob", "sizes": [8]},
                {"name": "ADP", "strategy": "adaptive", "sizes": [8]}],
    "time_limits": [60])");

std::vector<std::string> eval_args(const TempDir& dir, const std::string& run, std::vector<std::string> more = {}) {
    std::vector<std::string> args = {"eval", dir.file("plan.json"), "--run-dir", dir.file(run)};
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

// How many LNS cells of `db` have `status`.
int lns_cells(const std::string& db, CellStatus status) {
    int n = 0;
    for (const auto& [key, row] : rows_by_key(db)) n += row.cell.kind == native::CellKind::kLns && row.status == status;
    return n;
}

// Starts `lnslab eval` on `run`, waits until `done` LNS cells are done and another is in flight
// (a slow sanitizer build can be between two cells), then sends `signal`.
int interrupt_after(const TempDir& dir, const std::string& run, int done, int signal) {
    std::vector<std::string> argv = {lnslab_binary()};
    for (const std::string& a : eval_args(dir, run, {"--jobs", "2"})) argv.push_back(a);
    Result<pid_t> pid = native::spawn_child(argv, dir.file(run + ".log"), 0);
    if (!pid.is_ok()) return -1;
    const std::string db = dir.file(run + "/results.sqlite");
    for (int waited = 0; waited < 6000; ++waited) {
        if (native::poll_child(pid.value())) return -2;  // finished before the signal: the test's cells are too short
        if (fs::exists(db) && lns_cells(db, CellStatus::kDone) >= done && lns_cells(db, CellStatus::kRunning) >= 1) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid.value(), signal);
    const native::ChildExit exit = native::wait_child(pid.value());
    return exit.signaled ? 128 + exit.code : exit.code;
}

std::string integrity(const std::string& path) {
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* stmt = nullptr;
    sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &stmt, nullptr);
    std::string result = sqlite3_step(stmt) == SQLITE_ROW ? reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0)) : "no answer";
    sqlite3_finalize(stmt);
    sqlite3_close(db);
    return result;
}

// What must not depend on interruptions: each LNS cell's outcome.
void expect_same_results(const std::map<std::string, CellRow>& a, const std::map<std::string, CellRow>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (const auto& [key, row] : a) {
        const CellRow& other = b.at(key);
        EXPECT_EQ(row.status, CellStatus::kDone) << key;
        EXPECT_EQ(other.status, CellStatus::kDone) << key;
        EXPECT_EQ(row.attempts, 1) << key << ": interrupted attempts are not counted";
        EXPECT_EQ(other.attempts, 1) << key;
        const nlohmann::json ra = nlohmann::json::parse(row.last.result);
        const nlohmann::json rb = nlohmann::json::parse(other.last.result);
        EXPECT_EQ(ra.at("solution_hash"), rb.at("solution_hash")) << key;
        EXPECT_EQ(ra.at("final"), rb.at("final")) << key;
        EXPECT_EQ(ra.value("iterations", -1), rb.value("iterations", -1)) << key;
    }
}

TEST(EvalRun, RunsEveryCellOnceAndSkipsThemOnARerun) {
    TempDir dir;
    write_file(dir.file("plan.json"), bundled_plan(R"("scenarios": [1], "options": {"max-iterations": 100},
        "methods": [{"name": "RW", "strategy": "random-walk", "sizes": [4, 8]}], "time_limits": [30])"));
    ASSERT_EQ(run_lnslab(eval_args(dir, "run", {"--jobs", "2"}), dir.file("log")), 0) << read_file(dir.file("log"));
    auto rows = rows_by_key(dir.file("run/results.sqlite"));
    ASSERT_EQ(rows.size(), 3u);
    const CellRow& state = rows.at("init/lnslab-random-32-32-15/a100/s1/seed0/lns2");
    EXPECT_EQ(state.status, CellStatus::kDone);
    EXPECT_TRUE(fs::exists(dir.file("run/initial/init~lnslab-random-32-32-15~a100~s1~seed0~lns2.paths")));
    EXPECT_FALSE(fs::exists(dir.file("run/initial/init~lnslab-random-32-32-15~a100~s1~seed0~lns2.paths.partial")));
    for (const char* size : {"4", "8"}) {
        const CellRow& cell = rows.at(std::string("lns/lnslab-random-32-32-15/a100/s1/seed0/lns2/RW/m") + size + "/t30");
        EXPECT_EQ(cell.status, CellStatus::kDone);
        EXPECT_EQ(cell.attempts, 1);
        EXPECT_EQ(cell.last.exit_code, 0);
        EXPECT_NE(cell.last.command.find("--init-paths " + dir.file("run/initial/init~")), std::string::npos) << cell.last.command;
        EXPECT_NE(cell.last.command.find("--neighborhood-size " + std::string(size)), std::string::npos);
        EXPECT_FALSE(cell.last.started_at.empty());
        EXPECT_FALSE(cell.last.finished_at.empty());
        const nlohmann::json result = nlohmann::json::parse(cell.last.result);
        EXPECT_EQ(result["iterations"], 100);
        EXPECT_EQ(result["initial"]["solver"], "file");
        EXPECT_EQ(result["initial"]["delay"], nlohmann::json::parse(state.last.result)["final"]["delay"]) << "starts from the stored state";
        EXPECT_TRUE(result["curve"].is_array());
    }
    ASSERT_EQ(run_lnslab(eval_args(dir, "run"), dir.file("log2")), 0);
    EXPECT_NE(read_file(dir.file("log2")).find("3 of 3 runs done"), std::string::npos);
    EXPECT_EQ(read_file(dir.file("log2")).find("[1/3]"), std::string::npos) << "nothing ran again";
    EXPECT_EQ(rows_by_key(dir.file("run/results.sqlite")).at("lns/lnslab-random-32-32-15/a100/s1/seed0/lns2/RW/m4/t30").attempts, 1);
}

TEST(EvalRun, AChangedCellIsRunAgain) {
    TempDir dir;
    write_file(dir.file("plan.json"), bundled_plan(R"("scenarios": [1], "options": {"max-iterations": 50},
        "methods": [{"name": "RW", "strategy": "random-walk", "sizes": [4]}], "time_limits": [30])"));
    ASSERT_EQ(run_lnslab(eval_args(dir, "run"), dir.file("log")), 0);
    write_file(dir.file("plan.json"), bundled_plan(R"("scenarios": [1], "options": {"max-iterations": 60},
        "methods": [{"name": "RW", "strategy": "random-walk", "sizes": [4]}], "time_limits": [30])"));
    ASSERT_EQ(run_lnslab(eval_args(dir, "run"), dir.file("log")), 0);
    const auto rows = rows_by_key(dir.file("run/results.sqlite"));
    const CellRow& cell = rows.at("lns/lnslab-random-32-32-15/a100/s1/seed0/lns2/RW/m4/t30");
    EXPECT_EQ(nlohmann::json::parse(cell.last.result)["iterations"], 60);
    EXPECT_EQ(cell.attempts, 1) << "a new plan's cell starts counting afresh";
    EXPECT_EQ(rows.at("init/lnslab-random-32-32-15/a100/s1/seed0/lns2").attempts, 1) << "the unchanged initial state is kept";
}

TEST(EvalRun, KilledRunsResumeToTheSameRows) {
    TempDir dir;
    write_file(dir.file("plan.json"), kResumePlan);
    ASSERT_EQ(run_lnslab(eval_args(dir, "clean", {"--jobs", "2"}), dir.file("clean.log")), 0) << read_file(dir.file("clean.log"));

    // kill -9 twice at different points, then let it finish.
    for (const int done : {1, 4}) {
        ASSERT_EQ(interrupt_after(dir, "killed", done, SIGKILL), 128 + SIGKILL) << read_file(dir.file("killed.log"));
        EXPECT_EQ(integrity(dir.file("killed/results.sqlite")), "ok");
        const auto rows = rows_by_key(dir.file("killed/results.sqlite"));
        EXPECT_EQ(rows.size(), 10u);
        int running = 0;
        for (const auto& [key, row] : rows) {
            running += row.status == CellStatus::kRunning;
            if (row.status == CellStatus::kDone) {
                EXPECT_FALSE(row.last.result.empty()) << key;
            }
        }
        EXPECT_LE(running, 2) << "at most the cells in flight";
    }
    ASSERT_EQ(run_lnslab(eval_args(dir, "killed", {"--jobs", "2"}), dir.file("killed.log")), 0) << read_file(dir.file("killed.log"));
    expect_same_results(rows_by_key(dir.file("killed/results.sqlite")), rows_by_key(dir.file("clean/results.sqlite")));
}

TEST(EvalRun, SigtermStopsLaunchingAndMarksCellsInFlightInterrupted) {
    TempDir dir;
    write_file(dir.file("plan.json"), kResumePlan);
    ASSERT_EQ(interrupt_after(dir, "run", 1, SIGTERM), 128 + SIGTERM) << read_file(dir.file("run.log"));
    EXPECT_NE(read_file(dir.file("run.log")).find("stopped by signal 15"), std::string::npos) << read_file(dir.file("run.log"));
    const auto rows = rows_by_key(dir.file("run/results.sqlite"));
    int interrupted = 0;
    int pending = 0;
    for (const auto& [key, row] : rows) {
        EXPECT_NE(row.status, CellStatus::kRunning) << key;
        interrupted += row.status == CellStatus::kInterrupted;
        pending += row.status == CellStatus::kPending;
        if (row.status == CellStatus::kInterrupted) {
            EXPECT_EQ(row.attempts, 0) << key;
        }
    }
    EXPECT_GE(interrupted, 1);
    EXPECT_GE(pending, 1) << "no new cell was started after the signal";
    ASSERT_EQ(run_lnslab(eval_args(dir, "run", {"--jobs", "2"}), dir.file("run.log")), 0) << read_file(dir.file("run.log"));
    for (const auto& [key, row] : rows_by_key(dir.file("run/results.sqlite"))) {
        EXPECT_EQ(row.status, CellStatus::kDone) << key;
        EXPECT_EQ(row.attempts, 1) << key;
    }
}

// A stand-in for lnslab: by the seed, LNS cells crash, fail, run out of memory or hang; seed 5's
// initial state has no solution; everything else runs the real binary.
std::string fake_solver(const TempDir& dir) {
    const std::string path = dir.file("fake-lnslab.sh");
    write_file(path, "#!/bin/bash\n"
                     "seed=0; lns=0\n"
                     "for ((i = 1; i <= $#; i++)); do\n"
                     "  [ \"${!i}\" = --seed ] && { j=$((i + 1)); seed=${!j}; }\n"
                     "  [ \"${!i}\" = --init-paths ] && lns=1\n"
                     "done\n"
                     "if [ $lns = 1 ]; then\n"
                     "  case $seed in\n"
                     "    1) kill -SEGV $$ ;;\n"
                     "    2) echo 'lnslab: error: --warp: unknown setting' >&2; exit 2 ;;\n"
                     "    3) echo \"terminate called after throwing an instance of 'std::bad_alloc'\" >&2; kill -ABRT $$ ;;\n"
                     "    4) exec sleep 60 ;;\n"
                     "  esac\n"
                     "elif [ $seed = 5 ]; then\n"
                     "  echo 'initial         lns2 failed after 0.100 s: time limit' ; exit 1\n"
                     "fi\n"
                     "exec '" + lnslab_binary() + "' \"$@\"\n");
    fs::permissions(path, fs::perms::owner_all);
    return path;
}

TEST(EvalRun, FailuresAreClassifiedAndRetriedUpToTheLimit) {
    TempDir dir;
    // Guards: 1 × 1 s + 3 s for the cells, 1 × 5 s + 3 s for the initial states (room for a
    // loaded machine and a sanitizer build).
    const std::string plan = R"("scenarios": [1], "seeds": [0, 1, 2, 3, 4, 5], "options": {"max-iterations": 50},
        "initial": {"time_limit": 5}, "methods": [{"name": "RW", "strategy": "random-walk", "sizes": [4]}], "time_limits": [1],
        "wall_guard": {"factor": 1, "slack_s": 3}, "retries": )";
    write_file(dir.file("plan.json"), bundled_plan(plan + "1"));
    const std::vector<std::string> args = eval_args(dir, "run", {"--jobs", "2", "--lnslab", fake_solver(dir)});
    EXPECT_EQ(run_lnslab(args, dir.file("log")), 1) << read_file(dir.file("log"));
    auto rows = rows_by_key(dir.file("run/results.sqlite"));
    auto cell = [&rows](int seed) -> const CellRow& {
        return rows.at("lns/lnslab-random-32-32-15/a100/s1/seed" + std::to_string(seed) + "/lns2/RW/m4/t1");
    };
    EXPECT_EQ(cell(0).status, CellStatus::kDone);
    EXPECT_EQ(cell(0).attempts, 1);
    EXPECT_EQ(cell(1).status, CellStatus::kCrashed);
    EXPECT_EQ(cell(1).last.signal, SIGSEGV);
    EXPECT_EQ(cell(1).last.message, "killed by signal 11 (SIGSEGV)");
    EXPECT_EQ(cell(1).attempts, 2);
    EXPECT_EQ(cell(2).status, CellStatus::kFailed);
    EXPECT_EQ(cell(2).last.exit_code, 2);
    EXPECT_EQ(cell(2).last.message, "exit code 2: lnslab: error: --warp: unknown setting");
    EXPECT_EQ(cell(3).status, CellStatus::kOom);
    EXPECT_EQ(cell(4).status, CellStatus::kTimeout);
    EXPECT_EQ(cell(4).last.message, "killed by the wall-clock guard after 4 s");
    EXPECT_EQ(cell(4).attempts, 2);
    const CellRow& unsolved = rows.at("init/lnslab-random-32-32-15/a100/s1/seed5/lns2");
    EXPECT_EQ(unsolved.status, CellStatus::kUnsolved);
    EXPECT_EQ(unsolved.attempts, 1) << "no solution in time is an outcome, not retried";
    EXPECT_EQ(cell(5).status, CellStatus::kNoInitial);
    EXPECT_EQ(cell(5).attempts, 0);
    EXPECT_NE(read_file(dir.file("log")).find("6 runs are not done"), std::string::npos) << read_file(dir.file("log"));

    // A rerun launches nothing: every failure has used its attempts.
    EXPECT_EQ(run_lnslab(args, dir.file("log2")), 1);
    EXPECT_EQ(read_file(dir.file("log2")).find("] crashed"), std::string::npos) << read_file(dir.file("log2"));
    // One more retry in the plan: the failed cells get one more attempt each.
    write_file(dir.file("plan.json"), bundled_plan(plan + "2"));
    EXPECT_EQ(run_lnslab(args, dir.file("log3")), 1);
    rows = rows_by_key(dir.file("run/results.sqlite"));
    EXPECT_EQ(cell(1).attempts, 3);
    EXPECT_EQ(cell(3).attempts, 3);
    EXPECT_EQ(cell(0).attempts, 1);
    EXPECT_EQ(cell(5).status, CellStatus::kNoInitial);

    // --retry-failed gives the four failures (not the unsolved state, not the done cell) all
    // their attempts again: one each, with no retries in the plan.
    write_file(dir.file("plan.json"), bundled_plan(plan + "0"));
    std::vector<std::string> retry = args;
    retry.push_back("--retry-failed");
    EXPECT_EQ(run_lnslab(retry, dir.file("log4")), 1);
    EXPECT_NE(read_file(dir.file("log4")).find("4 failed runs get their attempts again"), std::string::npos) << read_file(dir.file("log4"));
    rows = rows_by_key(dir.file("run/results.sqlite"));
    for (const int seed : {1, 2, 3, 4}) EXPECT_EQ(cell(seed).attempts, 1) << seed;
    EXPECT_EQ(cell(1).status, CellStatus::kCrashed);
    EXPECT_EQ(cell(0).attempts, 1);
    EXPECT_EQ(rows.at("init/lnslab-random-32-32-15/a100/s1/seed5/lns2").attempts, 1);
}

TEST(EvalRun, TheMemoryCapTurnsABlowUpIntoOneOomCell) {
    if (sanitized_build()) GTEST_SKIP() << "sanitizer builds reserve terabytes of address space and cannot run under a cap";
    TempDir dir;
    // 500 agents on a 256x256 map need 64 MiB of distance tables alone: over a 24 MiB cap.
    ASSERT_EQ(run_lnslab({"gen", "map", "--type", "empty", "--width", "256", "--height", "256", "--out", dir.file("big.map")}, dir.file("gen.log")), 0)
        << read_file(dir.file("gen.log"));
    ASSERT_EQ(run_lnslab({"gen", "scen", "--map", dir.file("big.map"), "--agents", "500", "--out", dir.file("big-1.scen")}, dir.file("gen.log")), 0)
        << read_file(dir.file("gen.log"));
    write_file(dir.file("plan.json"), "{\"maps_root\": \"" + dir.path() + R"(", "maps": {"big": {"scen": "{map}-{scenario}.scen", "agents": [500]}},
        "scenarios": [1], "methods": [{"name": "RW", "strategy": "random-walk", "sizes": [4]}], "time_limits": [1],
        "memory_mib": 24, "retries": 0})");
    EXPECT_EQ(run_lnslab(eval_args(dir, "run"), dir.file("log")), 1) << read_file(dir.file("log"));
    const auto rows = rows_by_key(dir.file("run/results.sqlite"));
    EXPECT_EQ(rows.at("init/big/a500/s1/seed0/lns2").status, CellStatus::kOom) << rows.at("init/big/a500/s1/seed0/lns2").last.message;
    EXPECT_EQ(rows.at("lns/big/a500/s1/seed0/lns2/RW/m4/t1").status, CellStatus::kNoInitial);
}

TEST(EvalRun, OneRunnerPerRunFolder) {
    TempDir dir;
    write_file(dir.file("plan.json"), kResumePlan);
    std::vector<std::string> argv = {lnslab_binary()};
    for (const std::string& a : eval_args(dir, "run")) argv.push_back(a);
    Result<pid_t> first = native::spawn_child(argv, dir.file("first.log"), 0);
    ASSERT_TRUE(first.is_ok());
    while (!fs::exists(dir.file("run/results.sqlite"))) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_EQ(run_lnslab(eval_args(dir, "run"), dir.file("second.log")), 2);
    EXPECT_EQ(read_file(dir.file("second.log")), "lnslab: error: another lnslab eval is using the run folder '" + dir.file("run") + "'\n");
    kill(first.value(), SIGTERM);
    native::wait_child(first.value());
}

// The processes whose parent is `pid`.
std::vector<pid_t> children_of(pid_t pid) {
    std::vector<pid_t> children;
    for (const fs::directory_entry& entry : fs::directory_iterator("/proc")) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        // /proc/<pid>/stat: "pid (command) state ppid ..."; the command may hold spaces.
        const std::string stat = read_file(entry.path().string() + "/stat");
        const std::size_t close = stat.rfind(')');
        if (close == std::string::npos) continue;
        int parent = 0;
        if (std::sscanf(stat.c_str() + close + 1, " %*c %d", &parent) == 1 && parent == pid) {
            children.push_back(static_cast<pid_t>(std::stoi(name)));
        }
    }
    return children;
}

TEST(EvalRun, AMachineStallRestartsTheRunsInFlight) {
    TempDir dir;
    write_file(dir.file("plan.json"), bundled_plan(R"("scenarios": [1], "stall_limit_s": 0.5,
        "methods": [{"name": "RW", "strategy": "random-walk", "sizes": [4]}], "time_limits": [3])"));
    std::vector<std::string> argv = {lnslab_binary()};
    for (const std::string& a : eval_args(dir, "run")) argv.push_back(a);
    Result<pid_t> eval = native::spawn_child(argv, dir.file("log"), 0);
    ASSERT_TRUE(eval.is_ok());
    const std::string key = "lns/lnslab-random-32-32-15/a100/s1/seed0/lns2/RW/m4/t3";
    const std::string db = dir.file("run/results.sqlite");
    auto cell_running = [&]() {
        if (!fs::exists(db)) return false;
        const auto rows = rows_by_key(db);
        const auto it = rows.find(key);
        return it != rows.end() && it->second.status == CellStatus::kRunning;
    };
    for (int waited = 0; waited < 3000 && !cell_running(); ++waited) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(cell_running()) << read_file(dir.file("log"));
    // A stall of the whole machine: the runner and its run stop, then go on as if nothing happened.
    std::vector<pid_t> stopped = children_of(eval.value());
    ASSERT_FALSE(stopped.empty());
    stopped.push_back(eval.value());
    for (const pid_t p : stopped) kill(p, SIGSTOP);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    for (const pid_t p : stopped) kill(p, SIGCONT);
    const native::ChildExit exit = native::wait_child(eval.value());
    const std::string log = read_file(dir.file("log"));
    EXPECT_FALSE(exit.signaled);
    EXPECT_EQ(exit.code, 0) << log;
    EXPECT_NE(log.find("the machine stalled for "), std::string::npos) << log;
    EXPECT_NE(log.find("the 1 run in flight may have counted it and runs again"), std::string::npos) << log;
    EXPECT_NE(log.find("interrupted " + key + "  the machine stalled while it ran"), std::string::npos) << log;
    const CellRow row = rows_by_key(db).at(key);
    EXPECT_EQ(row.status, CellStatus::kDone);
    EXPECT_EQ(row.attempts, 1) << "the stalled attempt is not counted";
}

TEST(EvalRun, AProfileNeedsASolverThatHasIt) {
    TempDir dir;
    write_file(dir.file("plan.json"), bundled_plan(R"("scenarios": [1], "profile": "paper",
        "methods": [{"name": "RW", "strategy": "random-walk", "sizes": [4]}], "time_limits": [1])"));
    write_file(dir.file("old-lnslab.sh"), "#!/bin/sh\necho 'Usage: lnslab solve [OPTIONS]'\n");
    fs::permissions(dir.file("old-lnslab.sh"), fs::perms::owner_all);
    EXPECT_EQ(run_lnslab(eval_args(dir, "run", {"--lnslab", dir.file("old-lnslab.sh")}), dir.file("log")), 2);
    EXPECT_EQ(read_file(dir.file("log")), "lnslab: error: " + dir.file("plan.json") + ": the plan sets a profile, but '" +
                                              dir.file("old-lnslab.sh") + " solve' has no --profile option\n");
    EXPECT_FALSE(fs::exists(dir.file("run"))) << "nothing ran";
}

TEST(EvalRun, DryRunTouchesNothing) {
    TempDir dir;
    write_file(dir.file("plan.json"), kResumePlan);
    EXPECT_EQ(run_lnslab(eval_args(dir, "run", {"--dry-run", "--jobs", "2"}), dir.file("log")), 0);
    EXPECT_NE(read_file(dir.file("log")).find("2 initial states (0 done)"), std::string::npos) << read_file(dir.file("log"));
    EXPECT_NE(read_file(dir.file("log")).find("8 LNS cells (0 done)"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir.file("run")));
}

}  // namespace
}  // namespace lnslab::testing
