#pragma once
// `lnslab eval PLAN --slurm`: writes sbatch array scripts for what is left of a plan (one task
// per chunk of cells; one CPU, the memory cap plus a margin, the chunk's time budget with slack)
// and submits them: an array for the initial states, then one for the LNS cells that starts when
// the first has ended. Each submission lives in <run folder>/slurm/<n>/.

#include <string>
#include <vector>

#include "cells.hpp"
#include "result_db.hpp"

namespace lnslab::native {

/// How to submit.
struct SlurmSubmitOptions {
    int chunk = 0;                          ///< cells per task; 0: chosen (about 10 minutes a task)
    std::string lnslab;                     ///< the binary the tasks run, absolute
    std::vector<std::string> eval_args;     ///< more `lnslab eval` arguments for the tasks
    std::vector<std::string> sbatch_args;   ///< more sbatch arguments (e.g. --partition=x)
    bool submit = true;                     ///< false: write the scripts only
};

/// One array job of a submission.
struct SlurmArray {
    std::string kind;          ///< "initial" or "lns"
    std::string script;        ///< the sbatch script
    std::string task_list;
    int tasks = 0;
    int cells = 0;
    int minutes = 0;           ///< --time of each task
    std::string job_id;        ///< empty when not submitted
};

/// The sbatch script of an array (pure: the tests check it).
std::string sbatch_script(const Plan& plan, const SlurmArray& array, const SlurmSubmitOptions& options);

/// Splits `cells` into chunks of `chunk` (0: about ten minutes of estimated work, at most 1000
/// tasks); each entry is a key and its settings.
std::vector<std::vector<std::pair<std::string, std::string>>> chunk_cells(const std::vector<Cell>& cells, int chunk);

/// Writes and (unless told not to) submits the arrays for the runnable cells of `cells` by the
/// rows of `db` (collect first). Refuses while an earlier submission is still queued or running.
Result<std::vector<SlurmArray>> submit_slurm(const Plan& plan, const std::vector<Cell>& cells, ResultDb& db,
                                             const SlurmSubmitOptions& options);

/// Job ids of every submission so far, from <run folder>/slurm/jobs.tsv: {kind, job id, folder}.
std::vector<std::vector<std::string>> slurm_jobs(const Plan& plan);

}  // namespace lnslab::native
