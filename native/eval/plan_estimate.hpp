#pragma once
// `lnslab eval PLAN --dry-run`: how many runs a plan has, how many are done, and the core hours
// left. Each LNS cell counts its time limit plus a second of start-up; each initial state its
// initial solver's full time limit plus the same second (an upper bound: most take far less).

#include <string>
#include <vector>

#include "cells.hpp"
#include "result_db.hpp"

namespace lnslab::native {

/// Counts and estimated core seconds of a plan.
struct PlanEstimate {
    int initial = 0;
    int initial_done = 0;
    int lns = 0;
    int lns_done = 0;
    double total_s = 0.0;   ///< every run
    double left_s = 0.0;    ///< runs not done
};

/// The estimate of `cells`, with done runs taken from `rows` (may be empty).
PlanEstimate estimate_plan(const std::vector<Cell>& cells, const std::vector<CellRow>& rows);

/// The dry-run report of `plan` for `jobs` parallel processes.
std::string dry_run_text(const Plan& plan, const PlanEstimate& estimate, int jobs);

}  // namespace lnslab::native
