#include "cell_run.hpp"

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "file_io.hpp"
#include "number_text.hpp"
#include "timestamps.hpp"

namespace lnslab::native {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// The last few kilobytes of the log: enough for the error line and out-of-memory evidence.
std::string log_tail(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    const std::streamoff start = size > 4096 ? size - 4096 : 0;
    in.seekg(start);
    std::string tail(static_cast<std::size_t>(size - start), '\0');
    in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
    return tail;
}

std::string last_line(const std::string& text) {
    std::size_t end = text.find_last_not_of("\r\n \t");
    if (end == std::string::npos) return {};
    const std::size_t begin = text.rfind('\n', end);
    return text.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

bool ran_out_of_memory(const std::string& log) {
    for (const char* evidence : {"bad_alloc", "Cannot allocate memory", "out of memory", "out-of-memory", "failed to map segment"}) {
        if (log.find(evidence) != std::string::npos) return true;
    }
    return false;
}

std::string signal_text(int signal) {
    const char* name = sigabbrev_np(signal);
    return "signal " + std::to_string(signal) + (name != nullptr ? std::string(" (SIG") + name + ")" : "");
}

// Classifies an exit-0 run by its result JSON.
void read_result(const StartedCell& run, AttemptOutcome& o) {
    Result<std::string> text = read_text_file(run.files.result);
    if (!text.is_ok()) {
        o.status = CellStatus::kFailed;
        o.message = "exited 0 without a result: " + text.message();
        return;
    }
    const json j = json::parse(text.value(), nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
        o.status = CellStatus::kFailed;
        o.message = "exited 0 with an unreadable result JSON";
        return;
    }
    o.result = text.value();
    if (j.contains("valid") && j["valid"].is_boolean() && !j["valid"].get<bool>()) {
        o.status = CellStatus::kFailed;
        o.message = "the validator rejected the solution";
        return;
    }
    o.status = CellStatus::kDone;
}

}  // namespace

Result<StartedCell> start_cell(const Plan& plan, const Cell& cell, const std::string& lnslab) {
    StartedCell run;
    run.cell = cell;
    run.files = cell_files(plan, cell);
    std::error_code ec;
    fs::create_directories(fs::path(run.files.result).parent_path(), ec);
    if (ec) return Status::error("cannot create '" + fs::path(run.files.result).parent_path().string() + "': " + ec.message());
    fs::remove(run.files.result, ec);
    if (!run.files.paths_partial.empty()) fs::remove(run.files.paths_partial, ec);
    const std::vector<std::string> argv = solve_command(plan, cell, lnslab);
    run.command = command_line_text(argv);
    run.started_at = utc_timestamp();
    {
        std::ofstream log(run.files.log, std::ios::app);
        log << "=== " << run.started_at << " " << run.command << "\n";
    }
    Result<pid_t> pid = spawn_child(argv, run.files.log, plan.memory_cap_mib);
    if (!pid.is_ok()) return pid.status();
    run.pid = pid.value();
    run.started = monotonic_seconds();
    return run;
}

AttemptOutcome finish_cell(const StartedCell& run, const ChildExit& exit, EndCause cause, double now) {
    AttemptOutcome o;
    o.command = run.command;
    o.started_at = run.started_at;
    o.finished_at = utc_timestamp();
    o.wall_s = now - run.started;
    if (exit.signaled) {
        o.signal = exit.code;
    } else {
        o.exit_code = exit.code;
    }
    const std::string log = log_tail(run.files.log);
    const bool initial = run.cell.kind == CellKind::kInitial;
    if (cause == EndCause::kInterrupted) {
        o.status = CellStatus::kInterrupted;
        o.message = "lnslab eval was stopped";
    } else if (cause == EndCause::kStalled) {
        o.status = CellStatus::kInterrupted;
        o.message = "the machine stalled while it ran, and its clocks may have counted the stall";
    } else if (cause == EndCause::kGuard) {
        o.status = CellStatus::kTimeout;
        o.message = "killed by the wall-clock guard after " + format_number(run.cell.guard_s) + " s";
    } else if (ran_out_of_memory(log)) {
        o.status = CellStatus::kOom;
        o.message = "out of memory: " + last_line(log);
    } else if (exit.signaled) {
        o.status = CellStatus::kCrashed;
        o.message = "killed by " + signal_text(exit.code) + (exit.code == SIGKILL ? ", not by lnslab eval" : "");
    } else if (exit.code == 0) {
        read_result(run, o);
    } else if (exit.code == 1 && initial) {
        o.status = CellStatus::kUnsolved;
        if (Result<std::string> text = read_text_file(run.files.result); text.is_ok()) o.result = text.value();
        o.message = "no initial solution: " + last_line(log);
    } else {
        o.status = CellStatus::kFailed;
        o.message = "exit code " + std::to_string(exit.code) + ": " + last_line(log);
    }
    if (initial && o.status == CellStatus::kDone) {
        std::error_code ec;
        fs::rename(run.files.paths_partial, run.files.paths, ec);
        if (ec) {
            o.status = CellStatus::kFailed;
            o.message = "cannot store the initial solution '" + run.files.paths + "': " + ec.message();
        }
    }
    return o;
}

AttemptOutcome no_initial_outcome(const Cell& cell) {
    AttemptOutcome o;
    o.status = CellStatus::kNoInitial;
    o.message = "its initial state " + cell.initial_key + " has no solution";
    o.finished_at = utc_timestamp();
    return o;
}

}  // namespace lnslab::native
