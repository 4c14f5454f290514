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

Result<ReportInput> report_input(const ResultDb& db) {
    Result<std::vector<CellRow>> rows = db.rows();
    if (!rows.is_ok()) return rows.status();
    ReportInput input;
    for (const CellRow& row : rows.value()) {
        if (row.cell.kind == CellKind::kInitial) {
            if (row.status != CellStatus::kDone && row.status != CellStatus::kUnsolved) continue;
            InitialResult r;
            r.cell = row.cell;
            r.solved = row.status == CellStatus::kDone && row.headline.initial_delay.has_value();
            if (r.solved) r.delay = static_cast<double>(*row.headline.initial_delay);
            Result<std::string> text = db.result(row.cell.key);
            if (!text.is_ok()) return text.status();
            const json j = json::parse(text.value(), nullptr, false);
            if (!j.is_discarded() && j.is_object()) r.time_s = number_at(j, "initial", "time_s").value_or(0.0);
            input.initial.push_back(r);
            continue;
        }
        ++input.lns_cells;
        if (row.status != CellStatus::kDone || !row.headline.final_delay) continue;
        RunResult r;
        r.cell = row.cell;
        r.final_delay = static_cast<double>(*row.headline.final_delay);
        if (row.headline.initial_delay) r.initial_delay = static_cast<double>(*row.headline.initial_delay);
        r.auc_1e4 = row.headline.auc_1e4.value_or(0.0);
        r.iterations = static_cast<double>(row.headline.iterations.value_or(0));
        input.runs.push_back(std::move(r));
    }
    return input;
}

RunDetail run_detail(const std::string& result, const RunResult& run) {
    RunDetail d;
    const json j = json::parse(result, nullptr, false);
    if (!j.is_discarded() && j.is_object()) {
        d.core_time_s = number_at(j, "core_time_s").value_or(0.0);
        if (j.contains("curve") && j["curve"].is_array()) {
            for (const json& p : j["curve"]) {
                const auto t = number_at(p, "core_time_s");
                const auto it = number_at(p, "iteration");
                const auto delay = number_at(p, "delay");
                if (t && it && delay) d.curve.push_back({*t, *it, *delay});
            }
        }
        d.overhead_s = overheads(j);
    }
    if (d.curve.empty()) d.curve.push_back({0.0, 0.0, run.initial_delay.value_or(run.final_delay)});
    return d;
}

}  // namespace lnslab::native
