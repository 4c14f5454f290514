#include "report_input.hpp"

#include <nlohmann/json.hpp>

namespace lnslab::native {
namespace {

using json = nlohmann::json;

std::optional<double> number_at(const json& j, const char* a, const char* b = nullptr) {
    if (!j.contains(a)) return std::nullopt;
    const json& v = b == nullptr ? j[a] : (j[a].is_object() && j[a].contains(b) ? j[a][b] : json());
    return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
}

// Overheads as nested {"overhead": {"proposition_s": ...}} or flat "overhead.proposition_s" keys.
std::map<std::string, double> overheads(const json& j) {
    std::map<std::string, double> out;
    auto add = [&out](const std::string& key, const json& v) {
        if (v.is_number() && key.size() > 2 && key.compare(key.size() - 2, 2, "_s") == 0) {
            out[key.substr(0, key.size() - 2)] = v.get<double>();
        }
    };
    if (j.contains("overhead") && j["overhead"].is_object()) {
        for (const auto& [key, v] : j["overhead"].items()) add(key, v);
    }
    for (const auto& [key, v] : j.items()) {
        if (key.rfind("overhead.", 0) == 0) add(key.substr(9), v);
    }
    return out;
}

}  // namespace

ReportInput report_input(const std::vector<CellRow>& rows) {
    ReportInput input;
    for (const CellRow& row : rows) {
        if (row.cell.kind == CellKind::kLns) ++input.lns_cells;
        const json j = json::parse(row.last.result, nullptr, false);
        const bool readable = !j.is_discarded() && j.is_object();
        if (row.cell.kind == CellKind::kInitial) {
            if (row.status != CellStatus::kDone && row.status != CellStatus::kUnsolved) continue;
            InitialResult r;
            r.cell = row.cell;
            r.solved = row.status == CellStatus::kDone;
            if (readable) {
                if (const auto delay = number_at(j, "initial", "delay")) r.delay = *delay;
                if (const auto t = number_at(j, "initial", "time_s")) r.time_s = *t;
            }
            r.solved = r.solved && readable && number_at(j, "initial", "delay").has_value();
            input.initial.push_back(r);
            continue;
        }
        if (row.status != CellStatus::kDone || !readable) continue;
        const auto delay = number_at(j, "final", "delay");
        if (!delay) continue;
        RunResult r;
        r.cell = row.cell;
        r.final_delay = *delay;
        r.initial_delay = number_at(j, "initial", "delay");
        r.auc_1e4 = number_at(j, "auc_1e4").value_or(0.0);
        r.iterations = number_at(j, "iterations").value_or(0.0);
        r.core_time_s = number_at(j, "core_time_s").value_or(0.0);
        if (j.contains("curve") && j["curve"].is_array()) {
            for (const json& p : j["curve"]) {
                const auto t = number_at(p, "core_time_s");
                const auto it = number_at(p, "iteration");
                const auto d = number_at(p, "delay");
                if (t && it && d) r.curve.push_back({*t, *it, *d});
            }
        }
        if (r.curve.empty()) r.curve.push_back({0.0, 0.0, r.initial_delay.value_or(r.final_delay)});
        r.overhead_s = overheads(j);
        input.runs.push_back(std::move(r));
    }
    return input;
}

}  // namespace lnslab::native
