#pragma once
// Loading a solution into the state a search keeps beside it, shared by the LNS loop and the
// learned strategies' candidate evaluation.

#include <cstdint>
#include <vector>

#include "lnslab/search/instance.hpp"
#include "lnslab/search/path.hpp"
#include "lnslab/search/path_table.hpp"

namespace lnslab {

/// Trims each path's trailing waits, inserts it into `table` (empty, sized for the grid) and
/// writes its delay to `delays` (one per agent); returns the sum of costs.
std::int64_t load_solution(const Instance& instance, Solution& solution, PathTable& table, std::vector<int>& delays);

}  // namespace lnslab
