#include "slurm_task.hpp"

#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <unistd.h>

#include "cell_pool.hpp"
#include "file_io.hpp"

namespace lnslab::native {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// Appends `line` and a newline, flushed to disk: the task may be killed right after.
Status append_line(const std::string& path, const std::string& line) {
    FILE* f = std::fopen(path.c_str(), "a");
    if (f == nullptr) return Status::error("cannot write '" + path + "'");
    const std::string text = line + "\n";
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 && fsync(fileno(f)) == 0;
    std::fclose(f);
    return ok ? Status::ok() : Status::error("cannot write '" + path + "'");
}

std::set<std::string> keys_in(const std::string& path) {
    std::set<std::string> keys;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (auto parsed = parse_outcome_line(line); parsed.is_ok()) keys.insert(parsed.value().first);
    }
    return keys;
}

}  // namespace

std::string outcome_line(const std::string& key, const AttemptOutcome& o) {
    json j;
    j["key"] = key;
    j["status"] = std::string(status_name(o.status));
    j["exit_code"] = o.exit_code ? json(*o.exit_code) : json(nullptr);
    j["signal"] = o.signal ? json(*o.signal) : json(nullptr);
    j["message"] = o.message;
    j["command"] = o.command;
    j["started_at"] = o.started_at;
    j["finished_at"] = o.finished_at;
    j["wall_s"] = o.wall_s;
    const json result = json::parse(o.result, nullptr, false);
    j["result"] = o.result.empty() || result.is_discarded() ? json(nullptr) : result;
    return j.dump();
}

Result<std::pair<std::string, AttemptOutcome>> parse_outcome_line(const std::string& line) {
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("key") || !j["key"].is_string() || !j.contains("status") ||
        !j["status"].is_string()) {
        return Status::error("not a result line");
    }
    const std::optional<CellStatus> status = parse_status(j["status"].get<std::string>());
    if (!status) return Status::error("unknown status '" + j["status"].get<std::string>() + "'");
    AttemptOutcome o;
    o.status = *status;
    auto text = [&j](const char* name) { return j.contains(name) && j[name].is_string() ? j[name].get<std::string>() : ""; };
    if (j.contains("exit_code") && j["exit_code"].is_number_integer()) o.exit_code = j["exit_code"].get<int>();
    if (j.contains("signal") && j["signal"].is_number_integer()) o.signal = j["signal"].get<int>();
    o.message = text("message");
    o.command = text("command");
    o.started_at = text("started_at");
    o.finished_at = text("finished_at");
    if (j.contains("wall_s") && j["wall_s"].is_number()) o.wall_s = j["wall_s"].get<double>();
    if (j.contains("result") && j["result"].is_object()) o.result = j["result"].dump(2) + "\n";
    return std::make_pair(j["key"].get<std::string>(), o);
}

std::string task_list_text(const TaskList& list) {
    json chunks = json::array();
    for (const auto& chunk : list.chunks) {
        json cells = json::array();
        for (const auto& [key, settings] : chunk) cells.push_back({{"key", key}, {"settings", settings}});
        chunks.push_back(cells);
    }
    return json{{"chunks", chunks}}.dump(1) + "\n";
}

Result<TaskList> parse_task_list(const std::string& text) {
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("chunks") || !j["chunks"].is_array()) {
        return Status::error("not a task list");
    }
    TaskList list;
    for (const json& chunk : j["chunks"]) {
        if (!chunk.is_array()) return Status::error("not a task list");
        auto& cells = list.chunks.emplace_back();
        for (const json& c : chunk) {
            if (!c.is_object() || !c.contains("key") || !c["key"].is_string() || !c.contains("settings") || !c["settings"].is_string()) {
                return Status::error("not a task list");
            }
            cells.emplace_back(c["key"].get<std::string>(), c["settings"].get<std::string>());
        }
    }
    return list;
}

std::string task_result_path(const std::string& task_list_path, int task) {
    const fs::path list(task_list_path);
    return (list.parent_path() / (list.stem().string() + "-" + std::to_string(task) + ".jsonl")).string();
}

int run_slurm_task(const Plan& plan, const std::string& task_list_path, int task, const std::string& lnslab) {
    Result<std::string> text = read_text_file(task_list_path);
    if (!text.is_ok()) {
        std::fprintf(stderr, "lnslab: error: %s\n", text.message().c_str());
        return 2;
    }
    Result<TaskList> list = parse_task_list(text.value());
    if (!list.is_ok() || task < 0 || task >= static_cast<int>(list.value().chunks.size())) {
        std::fprintf(stderr, "lnslab: error: %s: %s\n", task_list_path.c_str(),
                     list.is_ok() ? ("no task " + std::to_string(task)).c_str() : list.message().c_str());
        return 2;
    }
    const std::string out = task_result_path(task_list_path, task);
    const std::set<std::string> finished = keys_in(out);
    const std::vector<Cell> cells = expand_cells(plan);
    std::deque<Cell> queue;
    for (const auto& [key, settings] : list.value().chunks[static_cast<std::size_t>(task)]) {
        if (finished.count(key)) continue;
        const Cell* cell = nullptr;
        for (const Cell& c : cells) {
            if (c.key == key) cell = &c;
        }
        AttemptOutcome skipped;
        if (cell == nullptr || cell->settings != settings) {
            skipped.status = CellStatus::kFailed;
            skipped.message = "the plan changed after the submission";
        } else if (cell->kind == CellKind::kLns) {
            Cell state = *cell;
            state.kind = CellKind::kInitial;
            state.key = cell->initial_key;
            if (fs::exists(cell_files(plan, state).paths)) {
                queue.push_back(*cell);
                continue;
            }
            skipped = no_initial_outcome(*cell);
        } else {
            queue.push_back(*cell);
            continue;
        }
        if (Status s = append_line(out, outcome_line(key, skipped)); !s.is_ok()) {
            std::fprintf(stderr, "lnslab: error: %s\n", s.message().c_str());
            return 2;
        }
    }
    StopSignals signals;
    ProgressBar progress(static_cast<int>(queue.size()), 0, 0, false);
    PoolHooks hooks;
    hooks.started = [](const StartedCell&) { return Status::ok(); };
    hooks.finished = [&out](const Cell& cell, const AttemptOutcome& outcome, bool&) {
        if (outcome.status == CellStatus::kInterrupted) return Status::ok();
        return append_line(out, outcome_line(cell.key, outcome));
    };
    if (Status s = run_pool(plan, queue, 1, lnslab, signals, hooks, progress); !s.is_ok()) {
        std::fprintf(stderr, "lnslab: error: %s\n", s.message().c_str());
        return 2;
    }
    return signals.requested() != 0 ? 128 + signals.requested() : 0;
}

}  // namespace lnslab::native
