#include "local_runner.hpp"

#include <deque>
#include <unordered_map>

#include "cell_pool.hpp"
#include "progress_bar.hpp"
#include "stop_signals.hpp"

namespace lnslab::native {
namespace {

std::unordered_map<std::string, const CellRow*> by_key(const std::vector<CellRow>& rows) {
    std::unordered_map<std::string, const CellRow*> map;
    for (const CellRow& r : rows) map[r.cell.key] = &r;
    return map;
}

// True when `row` will not become done without a change to the plan.
bool failed_for_good(const Plan& plan, const CellRow& row) {
    if (row.status == CellStatus::kUnsolved) return true;
    return is_retryable_failure(row.status) && row.attempts >= plan.max_attempts();
}

}  // namespace

std::vector<Cell> runnable_cells(const Plan& plan, const std::vector<Cell>& cells, const std::vector<CellRow>& rows,
                                 CellKind kind, std::vector<Cell>* final_no_initial) {
    const auto rows_by_key = by_key(rows);
    std::vector<Cell> out;
    for (const Cell& c : cells) {
        if (c.kind != kind) continue;
        const auto it = rows_by_key.find(c.key);
        if (it == rows_by_key.end()) continue;
        const CellRow& row = *it->second;
        if (row.status == CellStatus::kDone || failed_for_good(plan, row)) continue;
        if (c.kind == CellKind::kLns) {
            const auto state = rows_by_key.find(c.initial_key);
            if (state == rows_by_key.end()) continue;
            if (state->second->status != CellStatus::kDone) {
                if (final_no_initial != nullptr && failed_for_good(plan, *state->second) &&
                    row.status != CellStatus::kNoInitial) {
                    final_no_initial->push_back(c);
                }
                continue;
            }
        }
        out.push_back(c);
    }
    return out;
}

Result<LocalRunSummary> run_local(const Plan& plan, const std::vector<Cell>& cells, ResultDb& db,
                                  const LocalRunOptions& options) {
    Result<std::vector<CellRow>> rows = db.rows();
    if (!rows.is_ok()) return rows.status();
    int done = 0;
    int failed = 0;
    const auto stored = by_key(rows.value());
    for (const Cell& c : cells) {
        const auto it = stored.find(c.key);
        if (it == stored.end()) continue;
        done += it->second->status == CellStatus::kDone;
        failed += failed_for_good(plan, *it->second);
    }
    StopSignals signals;
    ProgressBar progress(static_cast<int>(cells.size()), done, failed, options.terminal);
    std::unordered_map<std::string, int> attempts;
    for (const CellRow& r : rows.value()) attempts[r.cell.key] = r.attempts;

    PoolHooks hooks;
    hooks.started = [&](const StartedCell& run) {
        ++attempts[run.cell.key];
        return db.mark_running(run.cell.key, run.command, run.started_at);
    };
    hooks.finished = [&](const Cell& cell, const AttemptOutcome& outcome, bool& again) {
        if (outcome.status == CellStatus::kInterrupted) --attempts[cell.key];
        again = is_retryable_failure(outcome.status) && attempts[cell.key] < plan.max_attempts();
        return db.finish_attempt(cell.key, outcome);
    };

    for (const CellKind kind : {CellKind::kInitial, CellKind::kLns}) {
        rows = db.rows();
        if (!rows.is_ok()) return rows.status();
        std::vector<Cell> no_initial;
        const std::vector<Cell> runnable = runnable_cells(plan, cells, rows.value(), kind, &no_initial);
        for (const Cell& c : no_initial) {
            const AttemptOutcome outcome = no_initial_outcome(c);
            if (Status s = db.set_status(c.key, outcome.status, outcome.message); !s.is_ok()) return s;
            progress.finished(c.key, outcome, 0.0);
        }
        std::deque<Cell> queue(runnable.begin(), runnable.end());
        if (Status s = run_pool(plan, queue, options.jobs, options.lnslab, signals, hooks, progress); !s.is_ok()) {
            progress.finish();
            return s;
        }
        if (signals.requested() != 0) break;
    }
    progress.finish();

    rows = db.rows();
    if (!rows.is_ok()) return rows.status();
    LocalRunSummary summary;
    summary.total = static_cast<int>(cells.size());
    summary.stop_signal = signals.requested();
    const auto rows_by_key = by_key(rows.value());
    for (const Cell& c : cells) {
        const auto it = rows_by_key.find(c.key);
        const bool is_done = it != rows_by_key.end() && it->second->status == CellStatus::kDone;
        summary.done += is_done;
        summary.not_done += !is_done;
    }
    return summary;
}

}  // namespace lnslab::native
