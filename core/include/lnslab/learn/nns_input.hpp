#pragma once
/// @file nns_input.hpp
/// What Neural-LNS (Yan & Wu, ICLR 2024) sees of a search state: every path pooled onto a coarse
/// (cell x time) grid, as in the paper's benchmark code (ChristinaTan0704/mapf-lns-benchmark,
/// utils.get_idx_from_agentPaths), with two of its layout bugs fixed (non-square maps are
/// flattened row * columns + column; obstacles are pooled with the paths' cell mapping) and
/// agents kept on their goals until the last pooled step, as MAPF-LNS and Yan & Wu's own code do.
/// The network itself lives in a native front end (LibTorch); this is the portable half.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "lnslab/search/grid.hpp"
#include "lnslab/search/instance.hpp"
#include "lnslab/search/path.hpp"

namespace lnslab {

/// How paths are pooled: `space` x `space` cells and `time` steps per pooled bin; `cutoff` sets
/// the number of bins (nns_dims), and a path is cut at the last bin, so with time > 1 a few raw
/// steps past `cutoff` still count, as in the reference. Pooled indices round half to even
/// (numpy's rule, as the reference).
struct NnsPooling {
    int space = 1;
    int time = 1;
    int cutoff = 48;
};

/// The reference's pooling of a benchmark map, by name: empty-32-32 and random-32-32-20 (1, 1, 48),
/// warehouse-10-20-10-2-1 (1, 2, 96), ost003d (4, 4, 192), den520d and Paris_1_256 (4, 4, 216).
/// Other maps: space 1 up to 64 x 64 cells and 4 above, time as space, cutoff 1.5 x (width + height)
/// rounded up to a multiple of `time`.
NnsPooling default_nns_pooling(const Grid& grid, std::string_view map_name);

/// The pooled grid: `rows` x `cols` cells (row-major, cell = row * cols + col), `steps` bins.
struct NnsDims {
    int rows = 0;
    int cols = 0;
    int steps = 0;
    /// Number of pooled cells.
    int cells() const { return rows * cols; }
};

/// The pooled grid of `grid` under `pooling`: rows = height when space is 1, else
/// round(height / space) + 1 (columns alike); steps = cutoff when time is 1, else
/// round(cutoff / time) + 1.
NnsDims nns_dims(const Grid& grid, const NnsPooling& pooling);

/// Pooled cell of grid vertex `v`.
int nns_cell(const Grid& grid, const NnsPooling& pooling, const NnsDims& dims, int v);

/// The network's input for one state. Agent-major tables of `agents` x `dims.steps` pooled cells:
/// entry a * steps + b is where agent a is at pooled step b (of the raw steps t with
/// round(t / time) = b, the last one; its goal once it has arrived). Every entry is a cell.
struct NnsInput {
    NnsDims dims;
    int agents = 0;
    std::vector<std::int32_t> path_cells;      ///< the current paths
    std::vector<std::int32_t> shortest_cells;  ///< one shortest path per agent (fixed per instance)
    std::vector<std::uint8_t> obstacles;       ///< per pooled cell: 1 when any of its cells is blocked
};

/// Builds NnsInput for the states of one instance; buffers are reused, so a new state allocates
/// nothing.
class NnsInputBuilder {
public:
    /// A builder for `instance` (kept by reference) under `pooling`. The shortest paths go from
    /// the start to a neighbour one step nearer the goal, preferring the one to the right, below,
    /// left, above (the reference's BFS order). Ties can resolve unlike the reference's, whose BFS
    /// from the start keeps the first parent found and reads the path back from the goal; both
    /// are shortest paths, and lnslab's models are trained on lnslab's.
    NnsInputBuilder(const Instance& instance, NnsPooling pooling);

    /// Pools `solution` (one non-empty trimmed path per agent) into input().path_cells.
    void set_state(const Solution& solution);

    /// The input as of the last set_state() (the fixed parts from construction).
    const NnsInput& input() const { return input_; }
    /// The pooling in force.
    const NnsPooling& pooling() const { return pooling_; }

private:
    void pool_path(std::span<const std::int32_t> vertices, std::span<std::int32_t> out) const;

    const Instance& instance_;
    NnsPooling pooling_;
    NnsInput input_;
};

}  // namespace lnslab
