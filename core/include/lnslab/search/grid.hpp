#pragma once
/// @file grid.hpp
/// A 4-connected grid graph. Vertex id = row * width + column; blocked cells are vertices with no
/// edges. Neighbour lists are precomputed into a flat array so the planners never allocate.

#include <cstdint>
#include <span>
#include <vector>

namespace lnslab {

/// Sentinel for "no vertex".
inline constexpr int kNoVertex = -1;

/// Passable cells of a rectangular map and their 4-neighbourhoods.
class Grid {
public:
    /// An empty 0x0 grid.
    Grid() = default;
    /// Builds a grid from row-major passability flags, 1 = passable (`cells.size() == width * height`).
    Grid(int width, int height, std::vector<std::uint8_t> cells);

    /// Number of columns.
    int width() const { return width_; }
    /// Number of rows.
    int height() const { return height_; }
    /// Number of cells (passable or not); vertex ids lie in [0, cell_count()).
    int cell_count() const { return width_ * height_; }
    /// Number of passable cells.
    int free_cell_count() const { return free_cells_; }

    /// Vertex id of (row, column); no bounds check.
    int vertex(int row, int column) const { return row * width_ + column; }
    /// Row of vertex `v`.
    int row(int v) const { return v / width_; }
    /// Column of vertex `v`.
    int column(int v) const { return v % width_; }
    /// True when (row, column) lies inside the map.
    bool contains(int row, int column) const {
        return row >= 0 && row < height_ && column >= 0 && column < width_;
    }

    /// True when vertex `v` is a passable cell.
    bool passable(int v) const { return passable_[static_cast<std::size_t>(v)] != 0; }
    /// Passable 4-neighbours of `v` in the fixed order up, left, right, down.
    std::span<const std::int32_t> neighbors(int v) const {
        return {adjacency_[static_cast<std::size_t>(v)].vertex, degree_[static_cast<std::size_t>(v)]};
    }
    /// Number of passable 4-neighbours of `v`.
    int degree(int v) const { return degree_[static_cast<std::size_t>(v)]; }
    /// Which 4-neighbours of `v` are passable, one bit each: kUp, kLeft, kRight, kDown. Scans
    /// over many cells (breadth-first searches) read this byte instead of the neighbour lists.
    std::uint8_t neighbor_mask(int v) const { return mask_[static_cast<std::size_t>(v)]; }
    static constexpr std::uint8_t kUp = 1;
    static constexpr std::uint8_t kLeft = 2;
    static constexpr std::uint8_t kRight = 4;
    static constexpr std::uint8_t kDown = 8;
    /// True when `u` and `v` are passable 4-neighbours.
    bool adjacent(int u, int v) const;

    /// Dense index of passable vertex `v` in [0, free_cell_count()); blocked cells all map to
    /// free_cell_count(). Tables over free cells (distances) are indexed by it. Cells are numbered
    /// by 32 x 32 tiles, so nearby cells have nearby indices.
    int free_index(int v) const { return free_index_[static_cast<std::size_t>(v)]; }
    /// free_index() of each of neighbors(v), in the same order (saves a lookup in hot loops).
    std::span<const std::int32_t> neighbor_free_indices(int v) const {
        return {adjacency_[static_cast<std::size_t>(v)].free_index, degree_[static_cast<std::size_t>(v)]};
    }
    /// The whole free_index() map, one entry per cell.
    const std::int32_t* free_index_map() const { return free_index_.data(); }

    /// Row-major passability flags.
    const std::vector<std::uint8_t>& passability() const { return passable_; }

private:
    int width_ = 0;
    int height_ = 0;
    int free_cells_ = 0;
    std::vector<std::uint8_t> passable_;
    // A vertex's neighbours and their free indices (the first degree_[v] of each used), aligned
    // so a planner reads both from one cache line.
    struct alignas(32) Adjacency {
        std::int32_t vertex[4] = {kNoVertex, kNoVertex, kNoVertex, kNoVertex};
        std::int32_t free_index[4] = {};
    };
    std::vector<Adjacency> adjacency_;
    std::vector<std::uint8_t> degree_;
    std::vector<std::uint8_t> mask_;
    std::vector<std::int32_t> free_index_;
};

}  // namespace lnslab
