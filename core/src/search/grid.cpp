#include "lnslab/search/grid.hpp"

#include <algorithm>
#include <utility>

namespace lnslab {

Grid::Grid(int width, int height, std::vector<std::uint8_t> cells)
    : width_(width), height_(height), passable_(std::move(cells)) {
    const auto count = static_cast<std::size_t>(cell_count());
    adjacency_.assign(count, Adjacency{});
    degree_.assign(count, 0);
    mask_.assign(count, 0);
    free_index_.assign(count, 0);
    // Free cells are numbered tile by tile (kTile x kTile squares, row-major within a tile), so
    // a table over free cells stores a compact region of the map in a compact range of indices.
    constexpr int kTile = 32;
    for (int top = 0; top < height_; top += kTile) {
        for (int left = 0; left < width_; left += kTile) {
            for (int r = top; r < std::min(top + kTile, height_); ++r) {
                for (int c = left; c < std::min(left + kTile, width_); ++c) {
                    const int v = vertex(r, c);
                    if (passable_[static_cast<std::size_t>(v)]) free_index_[static_cast<std::size_t>(v)] = free_cells_++;
                }
            }
        }
    }
    for (int v = 0; v < cell_count(); ++v) {
        if (!passable_[static_cast<std::size_t>(v)]) free_index_[static_cast<std::size_t>(v)] = free_cells_;
    }
    constexpr int kRowStep[4] = {-1, 0, 0, 1};
    constexpr int kColumnStep[4] = {0, -1, 1, 0};
    for (int v = 0; v < cell_count(); ++v) {
        if (!passable_[static_cast<std::size_t>(v)]) continue;
        const int r = row(v);
        const int c = column(v);
        std::uint8_t found = 0;
        for (int k = 0; k < 4; ++k) {
            const int nr = r + kRowStep[k];
            const int nc = c + kColumnStep[k];
            if (contains(nr, nc) && passable(vertex(nr, nc))) {
                mask_[static_cast<std::size_t>(v)] |= static_cast<std::uint8_t>(1 << k);
                Adjacency& adjacency = adjacency_[static_cast<std::size_t>(v)];
                adjacency.free_index[found] = free_index(vertex(nr, nc));
                adjacency.vertex[found++] = vertex(nr, nc);
            }
        }
        degree_[static_cast<std::size_t>(v)] = found;
    }
}

bool Grid::adjacent(int u, int v) const {
    for (const int w : neighbors(u)) {
        if (w == v) return true;
    }
    return false;
}

}  // namespace lnslab
