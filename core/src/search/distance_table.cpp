#include "lnslab/search/distance_table.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <tuple>
#include <utility>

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
constexpr Cell kBlocked = kClosedLimit;                    // a blocked cell, or one outside the map (tiles)
constexpr Cell kOpenNow = kBlocked + 1;                    // waiting in `now`
constexpr Cell kOpenLater = kOpenNow + 1;                  // waiting in `later`
static_assert(kOpenLater + 1 == kLong && kLong + 1 == kUnknown, "settled() and closed() rely on this order");

bool closed(Cell stored) { return stored < kClosedLimit || stored == kLong; }
// A cell a search step must not queue: closed, blocked, or already waiting at this priority.
bool settled(Cell stored) { return stored <= kOpenNow || stored == kLong; }

}  // namespace

// A cell reached by a search, with the distance it was reached at. Its key is its vertex in
// dense rows and its cell index in chunked rows (whose row and column the index gives by shifts;
// cell indices fit in 32 bits on every map the loaders accept, sides up to kMaxMapSide). Open
// lists are most of a large table's memory beside its cells, hence 8 bytes.
struct OpenCell {
    std::uint32_t key;
    std::int32_t distance;
};

// One goal's search and what it has found (a row of the table). Dense rows address cells by
// Grid::free_index(); chunked rows by a tile index (see DistanceRow::State::tile_index).
struct GoalSearch {
    int goal = kNoVertex;
    int source = kNoVertex;              // a cell whose distance is kept for good once found
    int source_distance = -1;
    std::unique_ptr<Cell[]> dense;       // dense mode: one cell per free index (plus the blocked slot)
    std::vector<Cell*> chunks;           // chunked mode: one square tile of the map per chunk, null where not reached
    std::vector<std::uint32_t> wide;     // distances >= kClosedLimit, by cell index (rare huge mazes)
    // The search's open list, two buckets: cells to close at priority `priority` and at the next
    // priority. `now` is a queue (from now_head), so that within a priority cells close about in
    // order of distance and a cell seen first from a farther neighbour, queued in `later`, is
    // rarely closed at this priority after all (a stack reached the source sooner, but planners
    // look beside the source next, which needs the whole priority closed anyway, and its `later`
    // filled with such cells). Cells are marked in the row while they wait, so each waits at most
    // once per bucket; `later` is filtered when it fills with cells closed since.
    std::vector<OpenCell> now;
    std::size_t now_head = 0;
    std::vector<OpenCell> later;
    std::size_t later_filtered = 0;  // size of `later` after its last filtering
    int priority = 0;
    bool started = false;
    bool finished = false;               // every reachable cell has its distance
    std::size_t chunk_count = 0;         // chunks held
    std::uint64_t last_use = 0;
};

// Chunked rows store the map tile by tile, blocked cells included and marked kBlocked in each
// chunk when it is made. A search step then finds its neighbours' cells by arithmetic and their
// passability in the cells themselves, touching no per-map array: on large maps, where rows are
// chunked, the cells of the rows are all the memory a search reads.
struct DistanceRow::State {
    std::shared_ptr<const Grid> grid;
    std::vector<GoalSearch> rows;
    std::size_t row_cells = 0;   // free cells + the slot shared by blocked cells
    std::size_t index_cells = 0; // cell indices of a row: row_cells when dense, chunks x chunk_cells when not
    bool dense = true;
    int tile_bits = 0;           // chunked mode: tiles are 2^tile_bits cells square
    int across_bits = 0;         // chunked mode: a map row of tiles spans 2^across_bits tile numbers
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

    // Index of the cell at (row, column) in a chunked row: its tile's number, then its place in
    // the tile, row-major.
    std::size_t tile_index(int row, int column) const {
        const int mask = (1 << tile_bits) - 1;
        const auto tile = static_cast<std::size_t>((row >> tile_bits) << across_bits | (column >> tile_bits));
        return tile << chunk_bits | static_cast<std::size_t>((row & mask) << tile_bits | (column & mask));
    }

    // Row and column of cell index `i` of a chunked row (the inverse of tile_index).
    std::pair<int, int> tile_position(std::size_t i) const {
        const auto tile = static_cast<int>(i >> chunk_bits);
        const auto offset = static_cast<int>(i & (chunk_cells - 1));
        const int mask = (1 << tile_bits) - 1;
        return {(tile >> across_bits) << tile_bits | offset >> tile_bits, (tile & ((1 << across_bits) - 1)) << tile_bits | (offset & mask)};
    }

    // Index in the row's storage of open cell `c`.
    std::size_t stored_index(const OpenCell& c) const {
        return dense ? static_cast<std::size_t>(grid->free_index(static_cast<int>(c.key))) : c.key;
    }

    // Index of vertex `v`, whose free index is `free_index`, in a row.
    std::size_t cell_index(int v, int free_index) const {
        if (dense) return static_cast<std::size_t>(free_index);
        const int width = grid->width();
        return tile_index(v / width, v % width);
    }

    // The cell at index `i` of row `r`, allocating its chunk (evicting other rows past the
    // budget) in chunked mode.
    Cell* writable(GoalSearch& r, std::size_t i) {
        if (dense) return &r.dense[i];
        Cell* chunk = r.chunks[i >> chunk_bits];
        if (chunk == nullptr) chunk = add_chunk(r, i);
        return chunk + (i & (chunk_cells - 1));
    }

    // Gives row `r` the chunk holding cell index `i`, marked; out of line, as it is rare.
    [[gnu::noinline]] Cell* add_chunk(GoalSearch& r, std::size_t i) {
        Cell* chunk = new_chunk(r);
        mark_tile(chunk, i >> chunk_bits);
        r.chunks[i >> chunk_bits] = chunk;
        ++r.chunk_count;
        return chunk;
    }

    // Fills a new chunk for tile number `tile`: kUnknown where passable, kBlocked elsewhere.
    void mark_tile(Cell* chunk, std::size_t tile) const {
        const Grid& g = *grid;
        const int side = 1 << tile_bits;
        const auto [top, left] = tile_position(tile << chunk_bits);
        const std::uint8_t* passable = g.passability().data();
        std::fill(chunk, chunk + chunk_cells, kBlocked);
        for (int row = top; row < std::min(top + side, g.height()); ++row) {
            Cell* out = chunk + (row - top) * side;
            const std::uint8_t* in = passable + g.vertex(row, left);
            for (int c = 0; c < std::min(side, g.width() - left); ++c) out[c] = in[c] != 0 ? kUnknown : kBlocked;
        }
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
        free_open_lists(*victim);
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
        if (r.wide.empty()) r.wide.assign(index_cells, 0);
        r.wide[i] = static_cast<std::uint32_t>(d);
    }

    int value(const GoalSearch& r, std::size_t i, Cell stored) const { return stored == kLong ? static_cast<int>(r.wide[i]) : stored; }

    void start(GoalSearch& r) {
        r.started = true;
        if (dense && r.dense == nullptr) {
            r.dense = std::make_unique<Cell[]>(row_cells);
            std::fill(r.dense.get(), r.dense.get() + row_cells, kUnknown);
        }
        if (!dense) r.chunks.assign(index_cells >> chunk_bits, nullptr);
        if (!grid->passable(r.goal)) {
            r.finished = true;  // nothing reaches a blocked goal
            return;
        }
        const auto key = dense ? static_cast<std::size_t>(r.goal) : cell_index(r.goal, grid->free_index(r.goal));
        r.now.push_back({static_cast<std::uint32_t>(key), 0});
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

    // Trims a row's open lists when their capacity is well past what they hold while its search
    // waits for a lookup that needs more: a table keeps the lists of every row, and at their peak
    // they are much longer.
    static void pause(GoalSearch& r) {
        drop_taken_now(r);
        for (std::vector<OpenCell>* list : {&r.now, &r.later}) {
            if (list->capacity() > 2 * list->size() + 1024) list->shrink_to_fit();
        }
    }

    // Releases a row's open lists (its search finished or dropped).
    static void free_open_lists(GoalSearch& r) {
        std::vector<OpenCell>().swap(r.now);
        r.now_head = 0;
        std::vector<OpenCell>().swap(r.later);
        r.later_filtered = 0;
    }

    // Drops the entries of `now` already taken (before now_head).
    static void drop_taken_now(GoalSearch& r) {
        r.now.erase(r.now.begin(), r.now.begin() + static_cast<std::ptrdiff_t>(r.now_head));
        r.now_head = 0;
    }

    // Drops the entries of `later` whose cells were closed since they were queued.
    void filter_later(GoalSearch& r) {
        std::erase_if(r.later, [&](const OpenCell& c) { return closed(read(r, stored_index(c))); });
        r.later_filtered = r.later.size();
    }

    // Runs row `r`'s search until cell index `target` has its distance or the search is over.
    // Reverse resumable A* (Silver 2005): a cell's distance is final when it is closed, the
    // heuristic is consistent, so stopping anywhere keeps every stored distance exact. Each
    // priority step is 2 with a source (moving changes the Manhattan term by one) and 1 without.
    void extend(GoalSearch& r, std::size_t target) {
        if (dense) {
            extend_in<false>(r, target);
        } else {
            extend_in<true>(r, target);
        }
    }

    // extend() for one storage: dense rows find neighbours through the grid's one-byte masks and
    // free index map, tiled rows (kTiled) through the marks and arithmetic of their tiles.
    // The loop keeps the row's storage and the grid's shape in locals and expands neighbours
    // inline: it runs once per cell a search closes, on large maps hundreds of millions of times.
    template <bool kTiled>
    void extend_in(GoalSearch& r, std::size_t target) {
        if (!r.started) start(r);
        const Grid& g = *grid;
        const int width = g.width();
        const int last_row = g.height() - 1;
        const int last_column = width - 1;
        const std::int32_t* free_index = g.free_index_map();
        const bool with_source = r.source != kNoVertex;
        const int source_row = with_source ? r.source / width : 0;
        const int source_column = with_source ? r.source % width : 0;
        const int step = with_source ? 2 : 1;
        Cell* const dense_cells = r.dense.get();
        Cell* const* const directory = r.chunks.data();
        const int chunk_shift = chunk_bits;
        const std::size_t in_chunk = chunk_cells - 1;
        auto at = [&](std::size_t i) __attribute__((always_inline)) {
            if constexpr (kTiled) {
                Cell* chunk = directory[i >> chunk_shift];
                if (chunk == nullptr) [[unlikely]] chunk = add_chunk(r, i);
                return chunk + (i & in_chunk);
            } else {
                return dense_cells + i;
            }
        };
        int priority = r.priority;
        for (;;) {
            if (r.now_head == r.now.size()) {
                r.now.clear();
                r.now_head = 0;
                if (r.later.empty()) break;
                r.now.swap(r.later);
                r.later_filtered = 0;
                priority += step;
                r.priority = priority;
            } else if (r.now_head >= 4096 && 2 * r.now_head >= r.now.size()) {
                drop_taken_now(r);
            }
            const OpenCell c = r.now[r.now_head++];
            const std::size_t i = kTiled ? c.key : static_cast<std::size_t>(free_index[c.key]);
            Cell* const here = at(i);
            if (closed(*here)) continue;  // closed already, at a distance no larger
            if (c.distance < kClosedLimit) {
                *here = static_cast<Cell>(c.distance);
            } else {
                set(r, i, c.distance);
            }
            int row = 0;
            int column = 0;
            if constexpr (kTiled) {
                std::tie(row, column) = tile_position(i);
            } else {
                row = static_cast<int>(c.key) / width;
                column = static_cast<int>(c.key) - row * width;
            }
            if (with_source && row == source_row && column == source_column) r.source_distance = c.distance;
            const int next = c.distance + 1;
            // The neighbour at (row + dr, column + dc), stored at `stored` (key `key`), waits at
            // its distance plus the heuristic.
            auto open = [&](Cell* stored, std::size_t key, int dr, int dc) __attribute__((always_inline)) {
                const Cell mark = *stored;
                if (settled(mark)) return;
                const int h = with_source ? std::abs(row + dr - source_row) + std::abs(column + dc - source_column) : 0;
                const OpenCell cell{static_cast<std::uint32_t>(key), next};
                if (next + h == priority) {
                    *stored = kOpenNow;
                    r.now.push_back(cell);
                } else if (mark == kUnknown) {
                    *stored = kOpenLater;
                    r.later.push_back(cell);
                    if (r.later.size() >= 1024 && r.later.size() >= 2 * r.later_filtered) filter_later(r);
                }
            };
            if constexpr (kTiled) {
                // Within the tile a neighbour is a fixed step away in the same chunk; across its
                // edge, in the chunk of the next tile.
                const int side = 1 << tile_bits;
                const int tile_row = static_cast<int>(i & in_chunk) >> tile_bits;
                const int tile_column = static_cast<int>(i & in_chunk) & (side - 1);
                auto neighbour = [&](bool in_tile, std::ptrdiff_t offset, int dr, int dc) __attribute__((always_inline)) {
                    if (in_tile) {
                        open(here + offset, i + static_cast<std::size_t>(offset), dr, dc);
                    } else {
                        const std::size_t vi = tile_index(row + dr, column + dc);
                        open(at(vi), vi, dr, dc);
                    }
                };
                if (row > 0) neighbour(tile_row > 0, -side, -1, 0);
                if (column > 0) neighbour(tile_column > 0, -1, 0, -1);
                if (column < last_column) neighbour(tile_column < side - 1, 1, 0, 1);
                if (row < last_row) neighbour(tile_row < side - 1, side, 1, 0);
            } else {
                const auto u = static_cast<int>(c.key);
                const std::uint8_t mask = g.neighbor_mask(u);
                auto neighbour = [&](int v, int dr, int dc) __attribute__((always_inline)) {
                    open(dense_cells + free_index[v], static_cast<std::size_t>(v), dr, dc);
                };
                if ((mask & Grid::kUp) != 0) neighbour(u - width, -1, 0);
                if ((mask & Grid::kLeft) != 0) neighbour(u - 1, 0, -1);
                if ((mask & Grid::kRight) != 0) neighbour(u + 1, 0, 1);
                if ((mask & Grid::kDown) != 0) neighbour(u + width, 1, 0);
            }
            if (i == target) {
                pause(r);
                return;
            }
        }
        r.finished = true;
        free_open_lists(r);
    }

    // Distance of vertex `v` (with free index `free_index`) in row `row`, searching as needed.
    int lookup(int row, int v, int free_index) {
        if (static_cast<std::size_t>(free_index) + 1 >= row_cells) return kUnreachable;  // the slot of blocked cells
        const std::size_t i = cell_index(v, free_index);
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

int DistanceRow::lookup(int v, int free_index) const { return state_->lookup(row_, v, free_index); }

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
    s.index_cells = s.row_cells;
    if (!s.dense) {
        // Tiles of 32 x 32 cells, larger on huge maps so a row has at most about 4096 of them:
        // chunk directories stay small next to the chunks.
        const auto cells = static_cast<std::size_t>(grid->cell_count());
        s.tile_bits = std::max(5, (static_cast<int>(std::bit_width(cells)) - 12 + 1) / 2);
        s.chunk_bits = 2 * s.tile_bits;
        s.chunk_cells = std::size_t{1} << s.chunk_bits;
        const int side = 1 << s.tile_bits;
        s.across_bits = static_cast<int>(std::bit_width(static_cast<unsigned>((grid->width() + side - 1) / side - 1)));
        const std::size_t tiles_down = static_cast<std::size_t>((grid->height() + side - 1) / side);
        s.index_cells = (tiles_down << s.across_bits) * s.chunk_cells;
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
    if (r.source_distance < 0) r.source_distance = s.lookup(index, r.source, s.grid->free_index(r.source));
    return r.source_distance;
}

bool DistanceTable::dense() const { return state_->dense; }

std::int64_t DistanceTable::evictions() const { return state_->evictions; }

}  // namespace lnslab
