#pragma once
// The SQLite database of a run folder: one row per initial state and per LNS cell with its
// status, attempts, timestamps, command line and result JSON (curve included). WAL mode, and
// every change in a transaction, so killing the writer at any moment leaves it consistent.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cell_status.hpp"
#include "cells.hpp"
#include "lnslab/base/status.hpp"

struct sqlite3;

namespace lnslab::native {

/// How one attempt at a run ended.
struct AttemptOutcome {
    CellStatus status = CellStatus::kFailed;
    std::optional<int> exit_code;   ///< when it exited
    std::optional<int> signal;      ///< when a signal ended it
    std::string message;            ///< why it failed, for people
    std::string command;
    std::string started_at;         ///< ISO 8601 UTC
    std::string finished_at;
    double wall_s = 0.0;
    std::string result;             ///< the result JSON text, when one was written
};

/// A result's headline numbers, kept in columns of their own for queries and the report.
struct Headline {
    std::optional<long long> final_delay;
    std::optional<long long> initial_delay;
    std::optional<double> auc_1e4;
    std::optional<long long> iterations;
    std::string solution_hash;
};

/// The headline numbers of result JSON `result` (none of them when it is not JSON).
Headline headline_of(const std::string& result);

/// A stored row: the run's fields and its latest outcome.
struct CellRow {
    Cell cell;                      ///< guard_s and estimate_s are not stored
    CellStatus status = CellStatus::kPending;
    int attempts = 0;
    AttemptOutcome last;            ///< last.status == status; last.result only when asked for
    Headline headline;
};

/// An open database.
class ResultDb {
public:
    /// Opens (creating when missing) the database at `path`; `read_only` never creates or writes.
    static Result<ResultDb> open(const std::string& path, bool read_only = false);
    ResultDb(ResultDb&& other) noexcept;
    ResultDb& operator=(ResultDb&& other) noexcept;
    ResultDb(const ResultDb&) = delete;
    ResultDb& operator=(const ResultDb&) = delete;
    ~ResultDb();

    /// Adds rows for the cells not stored yet; a row whose settings differ from its cell's is
    /// reset to pending (the plan changed); rows left running by a killed runner become
    /// interrupted, their attempt uncounted. One transaction.
    Status sync_cells(const std::vector<Cell>& cells);

    /// Every row, in plan order; their result JSON only `with_results` (results hold whole
    /// curves: a large plan's do not fit in memory at once).
    Result<std::vector<CellRow>> rows(bool with_results = false) const;

    /// The stored result JSON of `key` ("" when there is none).
    Result<std::string> result(const std::string& key) const;

    /// Marks `key` running with one more attempt.
    Status mark_running(const std::string& key, const std::string& command, const std::string& started_at);

    /// Stores how the running attempt at `key` ended (an interruption takes the attempt back).
    Status finish_attempt(const std::string& key, const AttemptOutcome& outcome);

    /// Stores an attempt made elsewhere (a Slurm task): like mark_running then finish_attempt.
    /// A done row is kept as it is.
    Status add_attempt(const std::string& key, const AttemptOutcome& outcome);

    /// Gives every row whose attempts ended in a retryable failure (failed, crashed, timeout,
    /// oom) its attempts back, so the next run tries it again; returns how many rows.
    Result<long long> grant_fresh_attempts();

    /// Sets the status of a row that was not run (no initial state), keeping its attempts.
    Status set_status(const std::string& key, CellStatus status, const std::string& message);

    /// Lines of Slurm result file `file` already merged.
    Result<long long> collected_lines(const std::string& file) const;
    /// Records that `lines` lines of `file` are merged.
    Status set_collected_lines(const std::string& file, long long lines);

    /// Runs `body` in one transaction: committed when it returns ok, rolled back otherwise.
    Status transaction(const std::function<Status()>& body);

private:
    explicit ResultDb(sqlite3* db) : db_(db) {}
    Status exec(const std::string& sql);

    sqlite3* db_ = nullptr;
};

}  // namespace lnslab::native
