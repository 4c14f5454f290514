#pragma once
// `lnslab eval PLAN`: runs what the database says is left of a plan on this machine, the
// initial states first, then the LNS cells from them; resumable at any point.

#include <string>
#include <vector>

#include "cells.hpp"
#include "result_db.hpp"

namespace lnslab::native {

/// How to run.
struct LocalRunOptions {
    int jobs = 1;              ///< parallel child processes
    std::string lnslab;        ///< the solver binary
    bool terminal = false;     ///< draw a progress bar instead of one line per run
};

/// What a local run left behind.
struct LocalRunSummary {
    int total = 0;             ///< runs in the plan
    int done = 0;              ///< done now, earlier ones included
    int not_done = 0;          ///< failed for good, not run, or interrupted
    int stop_signal = 0;       ///< the signal that stopped the run (0: ran to the end)
};

/// Runs every cell of `cells` the database `db` does not hold as done, retrying failures until
/// each has used `plan.max_attempts()` attempts; LNS cells of an initial state that failed for
/// good are marked no-initial. Returns an error only when the database or the run folder fails.
Result<LocalRunSummary> run_local(const Plan& plan, const std::vector<Cell>& cells, ResultDb& db,
                                  const LocalRunOptions& options);

/// Which cells may run now, by the stored rows: not done, attempts left, and for LNS cells an
/// initial state that is done. `final_no_initial` receives the LNS cells whose initial state
/// failed for good.
std::vector<Cell> runnable_cells(const Plan& plan, const std::vector<Cell>& cells, const std::vector<CellRow>& rows,
                                 CellKind kind, std::vector<Cell>* final_no_initial);

}  // namespace lnslab::native
