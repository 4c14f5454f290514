#pragma once
// `lnslab report DB --out DIR`: the paper's tables (Markdown, CSV) and figures (SVG, drawn by
// scripts/report_figures.py with Debian's matplotlib) from an eval database, and summary.json
// for the page's Results view.

#include <string>

namespace CLI {
class App;
}

namespace lnslab::native {

/// Options of `lnslab report`.
struct ReportOptions {
    std::string database;
    std::string out_dir;
    bool figures = true;
    std::string figures_script;   ///< default: $LNSLAB_FIGURES_SCRIPT, else the source tree's
    std::string python = "/usr/bin/python3";
};

/// Registers the `report` subcommand on `app`, filling `options` when parsed.
CLI::App& add_report_command(CLI::App& app, ReportOptions& options);

/// Runs `lnslab report`; returns the process exit code.
int run_report(const ReportOptions& options);

}  // namespace lnslab::native
