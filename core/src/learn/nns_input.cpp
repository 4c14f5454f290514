#include "lnslab/learn/nns_input.hpp"

#include <algorithm>

namespace lnslab {

namespace {

// n / d rounded half to even (numpy's np.round, which the reference pools with), for n >= 0 and
// d >= 1, in integers so that no floating-point rounding mode can change a bin.
int round_half_even(int n, int d) {
    const int q = n / d;
    const int twice_rest = 2 * (n % d);
    if (twice_rest > d) return q + 1;
    if (twice_rest == d) return q + (q & 1);
    return q;
}

// Pooled size of `length` raw units in bins of `bin`: unchanged without pooling, else one more
// than the rounded quotient (the reference's formula, which leaves room for the last bin).
int pooled_size(int length, int bin) { return bin == 1 ? length : round_half_even(length, bin) + 1; }

struct NamedPooling {
    std::string_view map;
    NnsPooling pooling;
};

// The reference's map_setting table (nns/run/data_collection.py, nns_infer.py).
constexpr NamedPooling kReferencePoolings[] = {
    {"empty-32-32", {1, 1, 48}},           {"random-32-32-20", {1, 1, 48}}, {"warehouse-10-20-10-2-1", {1, 2, 96}},
    {"ost003d", {4, 4, 192}},               {"den520d", {4, 4, 216}},       {"Paris_1_256", {4, 4, 216}},
};

}  // namespace

NnsPooling default_nns_pooling(const Grid& grid, std::string_view map_name) {
    for (const NamedPooling& named : kReferencePoolings) {
        if (named.map == map_name) return named.pooling;
    }
    const int s = grid.width() <= 64 && grid.height() <= 64 ? 1 : 4;
    const int cells = grid.width() + grid.height();
    const int cutoff = (3 * cells + 1) / 2;  // 1.5 x (width + height), rounded up
    return {s, s, (cutoff + s - 1) / s * s};
}

NnsDims nns_dims(const Grid& grid, const NnsPooling& pooling) {
    return {pooled_size(grid.height(), pooling.space), pooled_size(grid.width(), pooling.space),
            pooled_size(pooling.cutoff, pooling.time)};
}

int nns_cell(const Grid& grid, const NnsPooling& pooling, const NnsDims& dims, int v) {
    const int row = round_half_even(grid.row(v), pooling.space);
    const int column = round_half_even(grid.column(v), pooling.space);
    return row * dims.cols + column;
}

NnsInputBuilder::NnsInputBuilder(const Instance& instance, NnsPooling pooling)
    : instance_(instance), pooling_(pooling) {
    const Grid& grid = instance.grid();
    input_.dims = nns_dims(grid, pooling);
    input_.agents = instance.agent_count();
    const auto table = static_cast<std::size_t>(input_.agents) * static_cast<std::size_t>(input_.dims.steps);
    input_.path_cells.assign(table, 0);
    input_.shortest_cells.assign(table, 0);
    input_.obstacles.assign(static_cast<std::size_t>(input_.dims.cells()), 0);
    for (int v = 0; v < grid.cell_count(); ++v) {
        if (!grid.passable(v)) input_.obstacles[static_cast<std::size_t>(nns_cell(grid, pooling, input_.dims, v))] = 1;
    }

    // One shortest path per agent: from the start, always to a neighbour one step nearer the
    // goal, the first of right, down, left, up (in (row, column) steps, the reference's BFS order).
    const int width = grid.width();
    Path path;
    for (int a = 0; a < input_.agents; ++a) {
        path.assign(1, instance.agent(a).start);
        for (int v = path.back(), d = instance.distance(a, v); d > 0; --d) {
            const int row = grid.row(v);
            const int column = grid.column(v);
            const int next[4][3] = {{row, column + 1, v + 1}, {row + 1, column, v + width},
                                    {row, column - 1, v - 1}, {row - 1, column, v - width}};
            for (const auto& [r, c, u] : next) {
                if (grid.contains(r, c) && grid.passable(u) && instance.distance(a, u) == d - 1) {
                    v = u;
                    break;
                }
            }
            path.push_back(v);
        }
        pool_path(path, std::span<std::int32_t>(input_.shortest_cells)
                            .subspan(static_cast<std::size_t>(a) * static_cast<std::size_t>(input_.dims.steps),
                                     static_cast<std::size_t>(input_.dims.steps)));
    }
}

void NnsInputBuilder::set_state(const Solution& solution) {
    const auto steps = static_cast<std::size_t>(input_.dims.steps);
    for (int a = 0; a < input_.agents; ++a) {
        pool_path(solution[static_cast<std::size_t>(a)],
                  std::span<std::int32_t>(input_.path_cells).subspan(static_cast<std::size_t>(a) * steps, steps));
    }
}

void NnsInputBuilder::pool_path(std::span<const std::int32_t> vertices, std::span<std::int32_t> out) const {
    const Grid& grid = instance_.grid();
    const int steps = static_cast<int>(out.size());
    const int length = static_cast<int>(vertices.size());
    int filled = 0;  // bins [0, filled) are written: rounding t / time skips no bin
    for (int t = 0; t < length; ++t) {
        const int bin = round_half_even(t, pooling_.time);
        if (bin >= steps) break;
        out[static_cast<std::size_t>(bin)] = nns_cell(grid, pooling_, input_.dims, vertices[static_cast<std::size_t>(t)]);
        filled = bin + 1;
    }
    // Waiting at the goal: the agent stays on its last vertex until the last bin.
    const std::int32_t goal = nns_cell(grid, pooling_, input_.dims, vertices.back());
    std::fill(out.begin() + filled, out.end(), goal);
}

}  // namespace lnslab
