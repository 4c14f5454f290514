#pragma once
// What `lnslab report` reads from an eval database: the done LNS cells with the numbers of
// their result JSON (final delay, AUC, iterations, the delay curve, learned strategies'
// overheads when the JSON has them) and every initial state.

#include <array>
#include <cstdint>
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
    double core_time_s = 0.0;
    std::optional<double> initial_delay;
    /// The delay curve: {core seconds, iteration, delay} at the start and after each improvement.
    std::vector<std::array<double, 3>> curve;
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

/// Everything the report is made from.
struct ReportInput {
    std::vector<RunResult> runs;
    std::vector<InitialResult> initial;
    int lns_cells = 0;       ///< LNS rows in the database, done or not
};

/// Reads the report's input from the database rows; rows with unreadable JSON are left out.
ReportInput report_input(const std::vector<CellRow>& rows);

}  // namespace lnslab::native
