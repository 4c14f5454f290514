#include "lnslab/io/generators.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "lnslab/io/map_format.hpp"
#include "lnslab/search/distance_table.hpp"

namespace lnslab {
namespace {

Status check_size(int width, int height) {
    if (width < 1 || height < 1 || width > kMaxMapSide || height > kMaxMapSide) {
        return Status::error("map size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(kMaxMapSide));
    }
    return Status::ok();
}

}  // namespace

Result<Grid> generate_empty_map(int width, int height) {
    if (Status s = check_size(width, height); !s.is_ok()) return s;
    return Grid(width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height, 1));
}

Result<Grid> generate_random_map(int width, int height, double obstacle_percent, Rng& rng) {
    if (Status s = check_size(width, height); !s.is_ok()) return s;
    if (!(obstacle_percent >= 0.0 && obstacle_percent < 100.0)) {
        return Status::error("obstacle percentage must be in [0, 100), got " + std::to_string(obstacle_percent));
    }
    const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<int> order(cells);
    std::iota(order.begin(), order.end(), 0);
    rng.shuffle(std::span<int>(order));
    std::vector<std::uint8_t> passable(cells, 1);
    const auto blocked = static_cast<std::size_t>(std::llround(obstacle_percent / 100.0 * static_cast<double>(cells)));
    for (std::size_t i = 0; i < blocked; ++i) passable[static_cast<std::size_t>(order[i])] = 0;
    return Grid(width, height, std::move(passable));
}

Result<Grid> generate_warehouse_map(const WarehouseLayout& w) {
    if (w.shelf_length < 1 || w.shelf_depth < 1 || w.shelf_columns < 1 || w.shelf_rows < 1 || w.aisle < 1 ||
        w.margin < 0) {
        return Status::error("warehouse layout needs positive shelf sizes, counts and aisle, and a margin >= 0");
    }
    const long long width = 2LL * w.margin + static_cast<long long>(w.shelf_columns) * w.shelf_length +
                            static_cast<long long>(w.shelf_columns + 1) * w.aisle;
    const long long height = static_cast<long long>(w.shelf_rows) * w.shelf_depth +
                             static_cast<long long>(w.shelf_rows + 1) * w.aisle;
    if (width > kMaxMapSide || height > kMaxMapSide) {
        return Status::error("warehouse layout gives a " + std::to_string(width) + "x" + std::to_string(height) +
                             " map, over the limit of " + std::to_string(kMaxMapSide));
    }
    const int wd = static_cast<int>(width);
    const int ht = static_cast<int>(height);
    std::vector<std::uint8_t> passable(static_cast<std::size_t>(wd) * static_cast<std::size_t>(ht), 1);
    for (int r = 0; r < w.shelf_rows; ++r) {
        const int top = w.aisle + r * (w.shelf_depth + w.aisle);
        for (int c = 0; c < w.shelf_columns; ++c) {
            const int left = w.margin + w.aisle + c * (w.shelf_length + w.aisle);
            for (int dr = 0; dr < w.shelf_depth; ++dr) {
                for (int dc = 0; dc < w.shelf_length; ++dc) {
                    passable[static_cast<std::size_t>(top + dr) * static_cast<std::size_t>(wd) +
                             static_cast<std::size_t>(left + dc)] = 0;
                }
            }
        }
    }
    return Grid(wd, ht, std::move(passable));
}

Result<std::vector<ScenarioEntry>> generate_scenario(const Grid& grid, const std::string& map_name, int agents,
                                                     Rng& rng) {
    if (agents < 1) return Status::error("the number of agents must be at least 1, got " + std::to_string(agents));
    // Find the largest connected region by repeated BFS over unlabelled free cells.
    std::vector<int> region;
    {
        std::vector<int> label(static_cast<std::size_t>(grid.cell_count()), -1);
        std::vector<int> queue;
        for (int s = 0; s < grid.cell_count(); ++s) {
            if (!grid.passable(s) || label[static_cast<std::size_t>(s)] != -1) continue;
            queue.assign(1, s);
            label[static_cast<std::size_t>(s)] = s;
            for (std::size_t head = 0; head < queue.size(); ++head) {
                for (const int v : grid.neighbors(queue[head])) {
                    if (label[static_cast<std::size_t>(v)] == -1) {
                        label[static_cast<std::size_t>(v)] = s;
                        queue.push_back(v);
                    }
                }
            }
            if (queue.size() > region.size()) region = queue;
        }
    }
    if (region.size() < 2 || static_cast<std::size_t>(agents) > region.size()) {
        return Status::error("the largest connected region has " + std::to_string(region.size()) +
                             " free cells; cannot place " + std::to_string(agents) + " agents with distinct starts and goals");
    }
    std::sort(region.begin(), region.end());  // labels follow scan order; keep the choice deterministic
    std::vector<int> starts = region;
    std::vector<int> goals = region;
    rng.shuffle(std::span<int>(starts));
    rng.shuffle(std::span<int>(goals));
    // Pair starts with goals; where a start equals its goal, trade goals with a slot where the
    // trade creates no new equality (slots past `agents` have no start to clash with).
    const std::size_t n = static_cast<std::size_t>(agents);
    for (std::size_t i = 0; i < n; ++i) {
        if (starts[i] != goals[i]) continue;
        for (std::size_t k = 1; k < goals.size(); ++k) {
            const std::size_t j = (i + k) % goals.size();
            if (goals[j] != starts[i] && (j >= n || goals[i] != starts[j])) {
                std::swap(goals[i], goals[j]);
                break;
            }
        }
    }
    std::vector<ScenarioEntry> entries;
    entries.reserve(static_cast<std::size_t>(agents));
    // Each goal's BFS stops at its start; a small budget keeps few rows at a time.
    const DistanceTable distances(std::make_shared<const Grid>(grid), std::span<const int>(goals.data(), n),
                                  std::size_t{64} << 20, std::span<const int>(starts.data(), n));
    for (int i = 0; i < agents; ++i) {
        const int s = starts[static_cast<std::size_t>(i)];
        const int g = goals[static_cast<std::size_t>(i)];
        const int d = distances.source_distance(i);
        ScenarioEntry e;
        e.bucket = d / 4;
        e.map_name = map_name;
        e.map_width = grid.width();
        e.map_height = grid.height();
        e.start_x = grid.column(s);
        e.start_y = grid.row(s);
        e.goal_x = grid.column(g);
        e.goal_y = grid.row(g);
        e.optimal_length = d;
        entries.push_back(std::move(e));
    }
    return entries;
}

}  // namespace lnslab
