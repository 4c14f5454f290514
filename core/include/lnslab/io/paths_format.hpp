#pragma once
/// @file paths_format.hpp
/// The plain-text solution format common MAPF visualisers read: one line per agent,
/// `Agent i: (x,y)->(x,y)->...` with x = column and y = row, one pair per time step.

#include <string>
#include <string_view>

#include "lnslab/search/grid.hpp"
#include "lnslab/search/path.hpp"
#include "lnslab/base/status.hpp"

namespace lnslab {

/// Formats `solution` on `grid`, agents in index order.
std::string write_paths(const Grid& grid, const Solution& solution);

/// Reads the format back. Lines must be `Agent i:` for i = 0, 1, ... in order, then one or more
/// `(x,y)` pairs joined by `->` (a trailing `->`, as the published codes write, and spaces or
/// tabs between the parts are accepted; nothing else is); coordinates must lie inside `grid`.
/// Errors name the line and the column.
Result<Solution> parse_paths(std::string_view text, const Grid& grid);

}  // namespace lnslab
