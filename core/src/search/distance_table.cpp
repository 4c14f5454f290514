#include "lnslab/search/distance_table.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>

namespace lnslab {

void breadth_first_distances(const Grid& grid, int source, std::vector<int>& distances, std::vector<int>& queue) {
    distances.assign(static_cast<std::size_t>(grid.cell_count()), kUnreachable);
    queue.clear();
    if (source < 0 || source >= grid.cell_count() || !grid.passable(source)) return;
    queue.reserve(static_cast<std::size_t>(grid.free_cell_count()));
    distances[static_cast<std::size_t>(source)] = 0;
    queue.push_back(source);
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const int u = queue[head];
        const int next = distances[static_cast<std::size_t>(u)] + 1;
        for (const int v : grid.neighbors(u)) {
            int& d = distances[static_cast<std::size_t>(v)];
            if (d == kUnreachable) {
                d = next;
                queue.push_back(v);
            }
        }
    }
}

namespace {

using Cell = std::uint16_t;
constexpr Cell kUnknown = DistanceRow::kStoredUnknown;
constexpr Cell kLong = DistanceRow::kStoredLong;
constexpr Cell kClosedLimit = DistanceRow::kStoredLimit;  // stored values below: distances
constexpr Cell kOpenNow = 0xFFFC;                          // waiting in `now`
constexpr Cell kOpenLater = 0xFFFD;                        // waiting in `later`

bool closed(Cell stored) { return stored < kClosedLimit || stored == kLong; }

}  // namespace

// A cell reached by a search, with the distance it was reached at.
struct OpenCell {
    std::int32_t vertex;
    std::int32_t free_index;
    std::int32_t distance;
};

// One goal's search and what it has found (a row of the table). Cells are addressed by
// Grid::free_index().
struct GoalSearch {
    int goal = kNoVertex;
    int source = kNoVertex;              // a cell whose distance is kept for good once found
    int source_distance = -1;
    std::unique_ptr<Cell[]> dense;       // dense mode: one cell per free index (plus the blocked slot)
    std::vector<Cell*> chunks;           // chunked mode: directory of chunks, null where not reached
    std::vector<std::uint32_t> wide;     // distances >= kClosedLimit, by free index (rare huge mazes)
    // The search's open list, two buckets: cells to close at priority `priority` (a stack, so
    // the search runs deep among equals and reaches the source early) and at the next priority.
    // Cells are marked in the row while they wait, so each waits at most once per bucket;
    // `later` is filtered when it fills with cells closed since (at the lower priority).
    std::vector<OpenCell> now;
    std::vector<OpenCell> later;
    std::size_t later_filtered = 0;  // size of `later` after its last filtering
    int priority = 0;
    bool started = false;
    bool finished = false;               // every reachable cell has its distance
    std::size_t chunk_count = 0;         // chunks held
    std::uint64_t last_use = 0;
};

struct DistanceRow::State {
    std::shared_ptr<const Grid> grid;
    std::vector<GoalSearch> rows;
    std::size_t row_cells = 0;   // free cells + the slot shared by blocked cells
    bool dense = true;
    int chunk_bits = 0;
    std::size_t chunk_cells = 0;
    std::size_t budget_chunks = 0;
    std::size_t chunks_held = 0;  // in rows and in `spare`
    std::vector<Cell*> spare;     // chunks freed by evictions, reused before allocating
    std::vector<std::unique_ptr<Cell[]>> pool;  // slabs of chunks, owning every chunk
    static constexpr std::size_t kChunksPerSlab = 8;
    std::size_t slab_used = kChunksPerSlab;     // chunks handed out from the last slab
    std::uint64_t clock = 0;
    std::int64_t evictions = 0;

    Cell* cell(GoalSearch& r, std::size_t i) {
        if (dense) return &r.dense[i];
        Cell* chunk = r.chunks[i >> chunk_bits];
        return chunk == nullptr ? nullptr : chunk + (i & (chunk_cells - 1));
    }

    Cell read(GoalSearch& r, std::size_t i) {
        const Cell* c = cell(r, i);
        return c == nullptr ? kUnknown : *c;
    }

    // The cell for free index `i` of row `r`, allocating its chunk (evicting other rows past
    // the budget) in chunked mode.
    Cell* writable(GoalSearch& r, std::size_t i) {
        if (dense) return &r.dense[i];
        Cell*& chunk = r.chunks[i >> chunk_bits];
        if (chunk == nullptr) {
            chunk = new_chunk(r);
            ++r.chunk_count;
        }
        return chunk + (i & (chunk_cells - 1));
    }

    Cell* new_chunk(const GoalSearch& keep) {
        if (spare.empty() && chunks_held >= budget_chunks) evict_other_than(keep);
        Cell* chunk = nullptr;
        if (!spare.empty()) {
            chunk = spare.back();
            spare.pop_back();
        } else {
            // Chunks come in slabs: fewer allocations, and no per-chunk allocator overhead.
            if (slab_used == kChunksPerSlab) {
                // Uninitialised like make_unique_for_overwrite (missing from Emscripten 3.1.6's libc++).
                pool.push_back(std::unique_ptr<Cell[]>(new Cell[kChunksPerSlab * chunk_cells]));
                slab_used = 0;
            }
            chunk = pool.back().get() + slab_used++ * chunk_cells;
            ++chunks_held;
        }
        std::fill(chunk, chunk + chunk_cells, kUnknown);
        return chunk;
    }

    // Drops the least recently used row holding chunks, other than `keep`, if there is one.
    void evict_other_than(const GoalSearch& keep) {
        GoalSearch* victim = nullptr;
        for (GoalSearch& r : rows) {
            if (&r == &keep || r.chunk_count == 0) continue;
            if (victim == nullptr || r.last_use < victim->last_use) victim = &r;
        }
        if (victim == nullptr) return;
        ++evictions;
        for (Cell*& chunk : victim->chunks) {
            if (chunk != nullptr) spare.push_back(chunk);
        }
        std::vector<Cell*>().swap(victim->chunks);
        std::vector<std::uint32_t>().swap(victim->wide);
        std::vector<OpenCell>().swap(victim->now);
        std::vector<OpenCell>().swap(victim->later);
        victim->later_filtered = 0;
        victim->chunk_count = 0;
        victim->started = false;
        victim->finished = false;
    }

    void set(GoalSearch& r, std::size_t i, int d) {
        Cell* c = writable(r, i);
        if (d < kClosedLimit) {
            *c = static_cast<Cell>(d);
            return;
        }
        *c = kLong;
        if (r.wide.empty()) r.wide.assign(row_cells, 0);
        r.wide[i] = static_cast<std::uint32_t>(d);
    }

    int value(const GoalSearch& r, std::size_t i, Cell stored) const { return stored == kLong ? static_cast<int>(r.wide[i]) : stored; }

    void start(GoalSearch& r) {
        r.started = true;
        if (dense && r.dense == nullptr) {
            r.dense = std::make_unique<Cell[]>(row_cells);
            std::fill(r.dense.get(), r.dense.get() + row_cells, kUnknown);
        }
        if (!dense) r.chunks.assign((row_cells + chunk_cells - 1) >> chunk_bits, nullptr);
        r.now.push_back({r.goal, grid->free_index(r.goal), 0});
        r.priority = heuristic(r, r.goal);
    }

    // Lower bound on the distance between `v` and the row's source (0 without one): the row's
    // search is A* from the goal towards the source, so lookups along the agent's way (which are
    // most of them) are answered after searching roughly the rectangle between source and goal,
    // where a BFS would search a diamond around the goal reaching the source.
    int heuristic(const GoalSearch& r, int v) const {
        if (r.source == kNoVertex) return 0;
        const int width = grid->width();
        const int row = v / width;
        return std::abs(row - r.source / width) + std::abs(v - row * width - r.source % width);
    }

    // Drops the entries of `later` whose cells were closed since they were queued.
    void filter_later(GoalSearch& r) {
        std::erase_if(r.later, [&](const OpenCell& c) { return closed(read(r, static_cast<std::size_t>(c.free_index))); });
        r.later_filtered = r.later.size();
    }

    // Runs row `r`'s search until free index `target` has its distance or the search is over.
    // Reverse resumable A* (Silver 2005): a cell's distance is final when it is closed, the
    // heuristic is consistent, so stopping anywhere keeps every stored distance exact. Each
    // priority step is 2 with a source (moving changes the Manhattan term by one) and 1 without.
    // Neighbours come from the grid's one-byte masks, so little memory is read per cell.
    void extend(GoalSearch& r, std::size_t target) {
        if (!r.started) start(r);
        const Grid& g = *grid;
        const int width = g.width();
        const std::int32_t* free_index = g.free_index_map();
        const bool with_source = r.source != kNoVertex;
        const int source_row = with_source ? r.source / width : 0;
        const int source_column = with_source ? r.source % width : 0;
        const int step = with_source ? 2 : 1;
        for (;;) {
            if (r.now.empty()) {
                if (r.later.empty()) break;
                r.now.swap(r.later);
                r.later_filtered = 0;
                r.priority += step;
            }
            const OpenCell c = r.now.back();
            r.now.pop_back();
            const auto i = static_cast<std::size_t>(c.free_index);
            if (closed(read(r, i))) continue;  // closed already, at a distance no larger
            set(r, i, c.distance);
            if (c.vertex == r.source) r.source_distance = c.distance;
            const std::uint8_t mask = g.neighbor_mask(c.vertex);
            const int next = c.distance + 1;
            const int u = c.vertex;
            const int row = u / width;
            const int column = u - row * width;
            // A neighbour at (row + dr, column + dc) waits at its distance plus the heuristic.
            auto open = [&](int v, std::size_t vi, int dr, int dc) {
                Cell* stored = writable(r, vi);
                if (closed(*stored) || *stored == kOpenNow) return;
                const int h = with_source ? std::abs(row + dr - source_row) + std::abs(column + dc - source_column) : 0;
                const OpenCell cell{v, static_cast<std::int32_t>(vi), next};
                if (next + h == r.priority) {
                    *stored = kOpenNow;
                    r.now.push_back(cell);
                } else if (*stored == kUnknown) {
                    *stored = kOpenLater;
                    r.later.push_back(cell);
                    if (r.later.size() >= 1024 && r.later.size() >= 2 * r.later_filtered) filter_later(r);
                }
            };
            auto index = [free_index](int v) { return static_cast<std::size_t>(free_index[v]); };
            if ((mask & Grid::kUp) != 0) open(u - width, index(u - width), -1, 0);
            if ((mask & Grid::kLeft) != 0) open(u - 1, index(u - 1), 0, -1);
            if ((mask & Grid::kRight) != 0) open(u + 1, index(u + 1), 0, 1);
            if ((mask & Grid::kDown) != 0) open(u + width, index(u + width), 1, 0);
            if (i == target) return;
        }
        r.finished = true;
        std::vector<OpenCell>().swap(r.now);
        std::vector<OpenCell>().swap(r.later);
    }

    int lookup(int row, int free_index) {
        const auto i = static_cast<std::size_t>(free_index);
        if (i + 1 >= row_cells) return kUnreachable;  // the slot of blocked cells
        GoalSearch& r = rows[static_cast<std::size_t>(row)];
        r.last_use = ++clock;
        for (;;) {
            const Cell stored = r.started ? read(r, i) : kUnknown;
            if (closed(stored)) return value(r, i, stored);
            if (r.finished) return kUnreachable;
            extend(r, i);
        }
    }
};

int DistanceRow::lookup(int free_index) const { return state_->lookup(row_, free_index); }

DistanceTable::DistanceTable() : state_(std::make_shared<DistanceRow::State>()) {
    state_->grid = std::make_shared<Grid>();
    state_->row_cells = 1;
}

DistanceTable::DistanceTable(std::shared_ptr<const Grid> grid, std::span<const int> goals, std::size_t memory_budget,
                             std::span<const int> sources)
    : state_(std::make_shared<DistanceRow::State>()) {
    DistanceRow::State& s = *state_;
    s.row_cells = static_cast<std::size_t>(grid->free_cell_count()) + 1;
    s.rows.resize(goals.size());
    for (std::size_t g = 0; g < goals.size(); ++g) {
        s.rows[g].goal = goals[g];
        if (g < sources.size()) s.rows[g].source = sources[g];
    }
    s.dense = s.row_cells * sizeof(Cell) * goals.size() <= memory_budget;
    if (!s.dense) {
        // About 4096 chunks per row: chunk directories stay small next to the chunks.
        s.chunk_bits = std::max(10, static_cast<int>(std::bit_width(s.row_cells)) - 12);
        s.chunk_cells = std::size_t{1} << s.chunk_bits;
        s.budget_chunks = std::max<std::size_t>(1, memory_budget / (s.chunk_cells * sizeof(Cell)));
    }
    s.grid = std::move(grid);
}

DistanceRow DistanceTable::row(int index) const {
    DistanceRow::State& s = *state_;
    GoalSearch& r = s.rows[static_cast<std::size_t>(index)];
    r.last_use = ++s.clock;
    DistanceRow view;
    view.slot_ = s.grid->free_index_map();
    view.state_ = state_.get();
    view.row_ = index;
    if (s.dense) {
        if (!r.started) s.start(r);
        view.dense_ = r.dense.get();
    }
    return view;
}

std::size_t DistanceTable::memory_bytes() const {
    const DistanceRow::State& s = *state_;
    std::size_t bytes = s.pool.size() * DistanceRow::State::kChunksPerSlab * s.chunk_cells * sizeof(Cell) +
                        s.rows.capacity() * sizeof(GoalSearch);
    for (const GoalSearch& r : s.rows) {
        if (r.dense != nullptr) bytes += s.row_cells * sizeof(Cell);
        bytes += r.chunks.capacity() * sizeof(Cell*) + r.wide.capacity() * sizeof(std::uint32_t) +
                 (r.now.capacity() + r.later.capacity()) * sizeof(OpenCell);
    }
    return bytes;
}

int DistanceTable::source_distance(int index) const {
    DistanceRow::State& s = *state_;
    GoalSearch& r = s.rows[static_cast<std::size_t>(index)];
    if (r.source_distance < 0) r.source_distance = s.lookup(index, s.grid->free_index(r.source));
    return r.source_distance;
}

bool DistanceTable::dense() const { return state_->dense; }

std::int64_t DistanceTable::evictions() const { return state_->evictions; }

}  // namespace lnslab
