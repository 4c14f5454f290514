#include "report_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "eval/command_output.hpp"
#include "eval/result_db.hpp"
#include "exit_codes.hpp"
#include "report/report_model.hpp"
#include "report/report_writers.hpp"

#ifndef LNSLAB_FIGURES_SCRIPT
#define LNSLAB_FIGURES_SCRIPT "scripts/report_figures.py"
#endif

namespace lnslab::native {
namespace {

namespace fs = std::filesystem;

std::string figures_script(const ReportOptions& o) {
    if (!o.figures_script.empty()) return o.figures_script;
    const char* env = std::getenv("LNSLAB_FIGURES_SCRIPT");
    return env != nullptr && *env != '\0' ? env : LNSLAB_FIGURES_SCRIPT;
}

}  // namespace

CLI::App& add_report_command(CLI::App& app, ReportOptions& o) {
    CLI::App& cmd = *app.add_subcommand("report", "Tables (Markdown, CSV), figures (SVG) and summary.json from an eval database");
    cmd.add_option("database", o.database, "The results.sqlite of a run folder")->required()->check(CLI::ExistingFile);
    cmd.add_option("--out", o.out_dir, "Folder for report.md, the CSV files, summary.json and the figures")->required();
    cmd.add_flag("--figures,!--no-figures", o.figures, "Draw the SVG figures (default on; needs python3-matplotlib)");
    cmd.add_option("--figures-script", o.figures_script, "The figure script (default: $LNSLAB_FIGURES_SCRIPT or the source tree's)");
    cmd.add_option("--python", o.python, "The Python interpreter for the figures")->capture_default_str();
    return cmd;
}

int run_report(const ReportOptions& o) {
    Result<ResultDb> db = ResultDb::open(o.database, true);
    if (!db.is_ok()) return fail_input(db.message());
    Result<Report> built = build_report(db.value());
    if (!built.is_ok()) return fail_input(built.message());
    const Report& report = built.value();
    // As given, so a report committed beside its database names it by a path that holds on every clone.
    const std::string source = fs::path(o.database).lexically_normal().string();
    if (Status s = write_report(report, source, o.out_dir); !s.is_ok()) return fail_input(s.message());
    std::printf("%d of %d LNS cells done; report.md, best.csv, sizes.csv, initial.csv, replan.csv, overheads.csv and summary.json in %s\n",
                report.runs, report.lns_cells, o.out_dir.c_str());
    if (!o.figures || report.settings.empty()) return kExitOk;
    const CommandOutput figures =
        capture_command({o.python, figures_script(o), (fs::path(o.out_dir) / "summary.json").string(), o.out_dir});
    if (figures.exit_code != 0) {
        std::fprintf(stderr, "lnslab: warning: figures not drawn (%s %s): %s", o.python.c_str(), figures_script(o).c_str(),
                     figures.output.empty() ? "it could not be run\n" : figures.output.c_str());
        return kExitOk;
    }
    std::fputs(figures.output.c_str(), stdout);
    return kExitOk;
}

}  // namespace lnslab::native
