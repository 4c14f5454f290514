#pragma once
// What became of a run, as the database and the Slurm result files name it.

#include <optional>
#include <string_view>

namespace lnslab::native {

enum class CellStatus {
    kPending,      ///< not run yet
    kRunning,      ///< started; left so only by a runner that was killed
    kDone,         ///< exit 0 with a valid solution and its result JSON
    kFailed,       ///< a nonzero exit or an unreadable result: retried
    kCrashed,      ///< killed by a signal it did not get from lnslab eval: retried
    kTimeout,      ///< killed by the wall-clock guard: retried
    kOom,          ///< out of memory under the memory cap: retried
    kUnsolved,     ///< an initial state the solver found no solution for in its time: final
    kNoInitial,    ///< an LNS cell whose initial state could not be found: not run
    kInterrupted,  ///< stopped by Ctrl-C or SIGTERM: run again, the attempt not counted
};

/// The status's name in the database ("done", "oom", "no-initial", ...).
std::string_view status_name(CellStatus status);

/// The status named `name`, if any.
std::optional<CellStatus> parse_status(std::string_view name);

/// True for the outcomes of an attempt that failed and may be retried.
bool is_retryable_failure(CellStatus status);

}  // namespace lnslab::native
