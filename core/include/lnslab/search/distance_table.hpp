#pragma once
/// @file distance_table.hpp
/// Exact 4-connected shortest distances to each agent's goal, computed on demand: a row's BFS
/// from its goal runs only as far as the lookups so far needed (as LaCAM's distance table does)
/// and resumes when a lookup reaches past it. Distances take 2 bytes a cell: per free cell of a
/// dense row, per cell of each tile a chunked row has reached.
///
/// Memory stays within a budget. When every row fits in it whole, rows are dense arrays over the
/// free cells and a lookup of a cell already reached is two loads, as with a precomputed table.
/// Otherwise rows are stored in chunks, each a square tile of the map (blocked cells included),
/// allocated as the search reaches them, and when the budget is spent the least recently used row
/// is dropped, to be searched again if it is needed again.
/// The distances are the same either way; only the work differs.
///
/// Lookups change the table (they extend searches), so one table, and the Instance holding it,
/// must not be used from two threads at once. Copies of a table (and of an Instance) share its rows.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "lnslab/search/grid.hpp"

namespace lnslab {

/// Distance reported for cells that cannot reach the goal (blocked or disconnected).
inline constexpr int kUnreachable = 1 << 30;

/// Default memory budget of an instance's distance rows.
inline constexpr std::size_t kDefaultDistanceMemory = std::size_t{512} << 20;

class DistanceTable;

/// Distances from every cell to one goal. A light view of a DistanceTable row that stays usable
/// as long as the table lives (also when the table is moved).
class DistanceRow {
public:
    /// Distance from `v` to the goal, or kUnreachable.
    int operator[](int v) const { return at(v, slot_[v]); }
    /// Distance from `v`, whose Grid::free_index() is `i`, to the goal, or kUnreachable: saves
    /// operator[]'s lookup of `i` when the caller has it.
    int at(int v, int i) const {
        if (dense_ != nullptr) {
            const std::uint16_t d = dense_[static_cast<std::size_t>(i)];
            if (d < kStoredLimit) return d;
        }
        return lookup(v, i);
    }

    /// Stored values at and above this one are not distances: kStoredLong marks a distance kept
    /// in 4 bytes elsewhere, kStoredUnknown a cell the search has not closed yet (the values
    /// between mark blocked cells and cells waiting in the search's open list).
    static constexpr std::uint16_t kStoredLimit = 0xFFFB;
    static constexpr std::uint16_t kStoredLong = 0xFFFE;
    static constexpr std::uint16_t kStoredUnknown = 0xFFFF;

private:
    friend class DistanceTable;
    struct State;
    // The slow path: extends the row's search, reads chunked or 4-byte storage.
    int lookup(int v, int free_index) const;

    const std::int32_t* slot_ = nullptr;   // vertex -> free index
    const std::uint16_t* dense_ = nullptr; // the row itself when rows are dense
    State* state_ = nullptr;
    int row_ = 0;
};

/// Shortest distances from all cells to each of a list of goals, filled in as they are read.
class DistanceTable {
public:
    DistanceTable();
    /// Distances to each of `goals` on `grid` (shared with the caller, who must not change it),
    /// holding at most about `memory_budget` bytes of distances (at least one row is always kept).
    /// Row k remembers the distance of `sources[k]` (if given) for good once its search finds it.
    DistanceTable(std::shared_ptr<const Grid> grid, std::span<const int> goals,
                  std::size_t memory_budget = kDefaultDistanceMemory, std::span<const int> sources = {});

    /// Distances to goal number `index`.
    DistanceRow row(int index) const;
    /// Distance from `v` to goal number `index`, or kUnreachable.
    int distance(int index, int v) const { return row(index)[v]; }
    /// Distance from row `index`'s source to its goal: remembered, so it costs a search at most
    /// once even when the row is dropped and searched again.
    int source_distance(int index) const;
    /// Bytes held now (rows, searches in progress, bookkeeping).
    std::size_t memory_bytes() const;
    /// True when every row fits in the budget whole and rows are dense arrays.
    bool dense() const;
    /// Number of rows dropped to stay within the budget so far.
    std::int64_t evictions() const;

private:
    std::shared_ptr<DistanceRow::State> state_;
};

/// BFS distances from `source` to every cell of `grid` (kUnreachable where there is no path).
/// Reuses `distances` and `queue` as buffers.
void breadth_first_distances(const Grid& grid, int source, std::vector<int>& distances, std::vector<int>& queue);

}  // namespace lnslab
