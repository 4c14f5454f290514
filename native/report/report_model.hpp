#pragma once
// The numbers of the paper's tables and figures from an eval database: per setting (initial
// solver, time limit, map, agent count) and method, the mean over scenarios (and seeds) at each
// neighborhood size; each method at its best size (lowest mean final delay, then AUC), ranked;
// the delay curves resampled on a common grid (mean, min, max); PP against PBS; the initial
// solvers' delays; learned strategies' overheads.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "report_input.hpp"

namespace lnslab::native {

/// One method at one size in one setting: means over its runs.
struct SizeStats {
    std::string method;
    std::string strategy;
    std::string replan;
    std::string variant;
    std::optional<int> size;
    int runs = 0;
    double delay_mean = 0.0;
    double delay_min = 0.0;
    double delay_max = 0.0;
    double auc_mean = 0.0;
    double iterations_mean = 0.0;
    std::map<std::string, double> overhead_percent;  ///< mean of overhead / core time, in % (best sizes only)
};

/// A curve on a grid: per x the mean, min and max over runs.
struct BandCurve {
    std::vector<double> x;
    std::vector<double> mean;
    std::vector<double> min;
    std::vector<double> max;
};

/// A method at its best size in a setting.
struct MethodResult {
    SizeStats best;
    SizeStats worst;          ///< its worst size (== best with one size)
    int delay_rank = 0;       ///< 1 = lowest mean final delay among the setting's methods
    int auc_rank = 0;
    bool fewer_runs = false;  ///< fewer runs than the setting's fullest method
    BandCurve time_curve;     ///< delay over core seconds, 0 .. time limit
    BandCurve iteration_curve;///< delay over iterations, 0 .. its shortest run's iterations
};

/// One setting: a column of the tables, a panel of the figures.
struct SettingResult {
    std::string initial;
    double time_limit_s = 0.0;
    std::string map;
    int agents = 0;
    std::string level;        ///< "highest", "medium", "lowest", "level k of n", or "" (one count)
    std::vector<SizeStats> sizes;      ///< every method and size, in plan order
    std::vector<MethodResult> methods; ///< best size per method, in plan order
};

/// A table: the settings of one initial solver, time limit and agent level, maps in plan order.
struct TableSpec {
    std::string initial;
    double time_limit_s = 0.0;
    std::string level;
    std::vector<int> settings;          ///< indices into Report::settings
    std::vector<std::string> methods;   ///< rows, in plan order
};

/// PP against PBS: the same strategy, size and options with either replan solver.
struct ReplanPair {
    int setting = 0;
    SizeStats pp;
    SizeStats pbs;
};

/// Initial-state delays of one solver at one map and agent count.
struct InitialStats {
    std::string solver;
    std::string map;
    int agents = 0;
    int states = 0;
    int solved = 0;
    double delay_mean = 0.0;   ///< over the solved ones
    double time_mean_s = 0.0;
};

/// Everything the report shows.
struct Report {
    std::vector<SettingResult> settings;
    std::vector<TableSpec> tables;
    std::vector<ReplanPair> replan_pairs;
    std::vector<InitialStats> initial;
    std::vector<std::string> initial_columns;   ///< "map+agents" in plan order
    int runs = 0;
    int lns_cells = 0;
};

/// Gives a run's detail (its curve and overheads); asked once per run shown in the curves.
using DetailSource = std::function<Result<RunDetail>(const RunResult&)>;

/// Builds the report from `input`, reading the detail of the best sizes' runs from `detail`;
/// curves get `points` grid points.
Result<Report> build_report(const ReportInput& input, const DetailSource& detail, int points = 101);

/// Builds the report of database `db`.
Result<Report> build_report(const ResultDb& db, int points = 101);

/// The label of agent count `index` (ascending) of `count` counts on a map.
std::string agent_level(int index, int count);

}  // namespace lnslab::native
