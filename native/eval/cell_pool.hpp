#pragma once
// Runs queued cells as up to N child processes at once, each under its wall-clock guard, until
// the queue is empty or a stop signal arrives (then the children are killed and reported
// interrupted). Used by the local runner (N = --jobs) and by Slurm tasks (N = 1).

#include <deque>
#include <functional>
#include <string>

#include "cell_run.hpp"
#include "progress_bar.hpp"
#include "stop_signals.hpp"

namespace lnslab::native {

/// What the pool tells its owner.
struct PoolHooks {
    /// A run started; an error stops the pool.
    std::function<Status(const StartedCell&)> started;
    /// A run ended; set `again` to queue it once more (a retry). An error stops the pool.
    std::function<Status(const Cell&, const AttemptOutcome&, bool& again)> finished;
};

/// Runs `queue` with `jobs` processes of `lnslab`; returns the first hook error, else ok (also
/// when stopped: `signals.requested()` tells).
Status run_pool(const Plan& plan, std::deque<Cell>& queue, int jobs, const std::string& lnslab, const StopSignals& signals,
                const PoolHooks& hooks, ProgressBar& progress);

}  // namespace lnslab::native
