#pragma once
// Starting one run as an `lnslab solve` child and telling how it ended, shared by the local
// runner and the Slurm tasks.

#include <string>
#include <sys/types.h>

#include "cells.hpp"
#include "child_process.hpp"
#include "result_db.hpp"

namespace lnslab::native {

/// A run in flight.
struct StartedCell {
    Cell cell;
    CellFiles files;
    pid_t pid = 0;
    std::string command;     ///< shell-quoted
    std::string started_at;  ///< ISO 8601 UTC
    double started = 0.0;    ///< monotonic seconds
};

/// Starts `cell` with `lnslab` as the solver binary under the plan's memory cap: removes the
/// files of an earlier attempt and appends a header line to the log.
Result<StartedCell> start_cell(const Plan& plan, const Cell& cell, const std::string& lnslab);

/// Why a run ended, as lnslab eval saw it.
enum class EndCause {
    kExited,       ///< on its own
    kGuard,        ///< killed by the wall-clock guard
    kInterrupted,  ///< killed because lnslab eval was asked to stop
    kStalled,      ///< killed, or ended, while the machine stalled: its clocks may have counted it
};

/// The outcome of `run`, which ended with `exit` (`now` in monotonic seconds). A finished initial
/// state's solution is moved to its final file, so that file exists only for states found.
AttemptOutcome finish_cell(const StartedCell& run, const ChildExit& exit, EndCause cause, double now);

/// The outcome recorded for an LNS cell whose initial state is missing.
AttemptOutcome no_initial_outcome(const Cell& cell);

}  // namespace lnslab::native
