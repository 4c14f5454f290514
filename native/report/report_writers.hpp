#pragma once
// The report's files: report.md (the paper's tables in Markdown), CSV tables for spreadsheets
// and scripts, and summary.json (the tables' numbers and the curves) that the figure script and
// the page's Results view draw from.

#include <map>
#include <string>

#include "lnslab/base/status.hpp"
#include "report_model.hpp"

namespace lnslab::native {

/// report.md; `source` names the database.
std::string report_markdown(const Report& report, const std::string& source);

/// The CSV files by name: best.csv, sizes.csv, initial.csv, replan.csv, overheads.csv.
std::map<std::string, std::string> report_csv(const Report& report);

/// summary.json (format "lnslab-report-1", documented in the README).
std::string report_summary_json(const Report& report, const std::string& source);

/// Writes report.md, the CSV files and summary.json into `dir` (created when missing).
Status write_report(const Report& report, const std::string& source, const std::string& dir);

}  // namespace lnslab::native
