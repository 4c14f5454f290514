#pragma once
// What `lnslab report` reads from an eval database: the done LNS cells by their headline numbers
// (final delay, AUC, iterations), every initial state, and, one run at a time when the report
// needs it, a run's curve and the overheads learned strategies report.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval/result_db.hpp"

namespace lnslab::native {

/// One done LNS cell.
struct RunResult {
    Cell cell;
    double final_delay = 0.0;
    double auc_1e4 = 0.0;
    double iterations = 0.0;
    std::optional<double> initial_delay;
};

/// What a run's result JSON adds to its headline numbers.
struct RunDetail {
    /// The delay curve: {core seconds, iteration, delay} at the start and after each improvement.
    std::vector<std::array<double, 3>> curve;
    double core_time_s = 0.0;
    /// Seconds of each overhead a learned strategy reports (result keys overhead.<name>_s).
    std::map<std::string, double> overhead_s;
};

/// One initial state, found or not.
struct InitialResult {
    Cell cell;
    bool solved = false;
    double delay = 0.0;      ///< when solved
    double time_s = 0.0;     ///< the initial solver's seconds
};

/// Everything the report's tables are made from.
struct ReportInput {
    std::vector<RunResult> runs;
    std::vector<InitialResult> initial;
    int lns_cells = 0;       ///< LNS rows in the database, done or not
};

/// Reads the report's input from `db` (initial states' result JSON included, LNS cells' not).
Result<ReportInput> report_input(const ResultDb& db);

/// The detail of `run` from its result JSON `result`; a curve without points becomes the single
/// point of its initial (else final) delay at 0.
RunDetail run_detail(const std::string& result, const RunResult& run);

}  // namespace lnslab::native
