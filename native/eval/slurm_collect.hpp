#pragma once
// `lnslab eval PLAN --collect` merges the Slurm tasks' result files into the database, each
// line once (the database remembers how many lines of each file it has merged), so collecting
// while tasks still run, or twice, is safe. `--status` tells how far the submissions are.

#include <string>

#include "cells.hpp"
#include "result_db.hpp"

namespace lnslab::native {

/// What a collection merged.
struct CollectSummary {
    int lines = 0;        ///< new result lines read
    int unknown = 0;      ///< of them, for cells the database does not hold
    int files = 0;        ///< result files seen
};

/// Merges every <run folder>/slurm/<n>/*.jsonl into `db`, one transaction per file.
Result<CollectSummary> collect_slurm(const Plan& plan, ResultDb& db);

/// A summary of the submissions (squeue; sacct where Slurm keeps accounting, else said so),
/// their result files and the database's `rows`, as printable text.
std::string slurm_status_text(const Plan& plan, const std::vector<Cell>& cells, const std::vector<CellRow>& rows);

}  // namespace lnslab::native
