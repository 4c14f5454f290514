#pragma once
// One task of a Slurm array: runs its chunk of cells one after another and appends one JSON
// line per finished run to its own result file, never touching the database (SQLite and shared
// file systems do not mix); `lnslab eval PLAN --collect` merges the lines.

#include <string>
#include <utility>
#include <vector>

#include "cells.hpp"
#include "result_db.hpp"

namespace lnslab::native {

/// One run's outcome as a line of a task's result file (no trailing newline).
std::string outcome_line(const std::string& key, const AttemptOutcome& outcome);

/// Reads a line written by outcome_line.
Result<std::pair<std::string, AttemptOutcome>> parse_outcome_line(const std::string& line);

/// The task list of a submission: per task, the keys of its cells and their settings.
struct TaskList {
    std::vector<std::vector<std::pair<std::string, std::string>>> chunks;
};

/// The task list as JSON text.
std::string task_list_text(const TaskList& list);

/// Reads a task list.
Result<TaskList> parse_task_list(const std::string& text);

/// The result file of task `task` of the task list at `task_list_path` (beside it).
std::string task_result_path(const std::string& task_list_path, int task);

/// Runs task `task` of the task list at `task_list_path` with `lnslab` as the solver binary: every
/// cell of its chunk not already in its result file (a requeued task resumes). A cell whose
/// settings differ from the plan's is recorded failed; an LNS cell whose initial state has no
/// stored solution, no-initial. Returns the process exit code (0, or 128 + a stop signal).
int run_slurm_task(const Plan& plan, const std::string& task_list_path, int task, const std::string& lnslab);

}  // namespace lnslab::native
