#include "lnslab/learn/svm_features.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace lnslab {

namespace {

constexpr std::string_view kAgentFeatureNames[kAgentFeatureCount] = {
    "distance",    "start row",   "start column", "goal row",    "goal column", "goal degree",
    "delay",       "delay ratio", "heat min",     "heat max",    "heat sum",    "heat mean",
    "degree-1 steps", "degree-2 steps", "degree-3 steps", "degree-4 steps",
};

enum Stat { kMin = 0, kMax = 1, kSum = 2, kMean = 3 };

std::size_t index(int block, int stat, int feature) {
    return static_cast<std::size_t>(block * 4 * kAgentFeatureCount + stat * kAgentFeatureCount + feature);
}

}  // namespace

std::span<const std::string_view> agent_feature_names() { return kAgentFeatureNames; }

AgentFeatures::AgentFeatures(const Instance& instance)
    : instance_(instance),
      values_(static_cast<std::size_t>(instance.agent_count()) * kAgentFeatureCount, 0.0),
      ascending_(static_cast<std::size_t>(instance.agent_count()) * kAgentFeatureCount, 0),
      heat_(static_cast<std::size_t>(instance.grid().cell_count()), 0),
      member_stamp_(static_cast<std::size_t>(instance.agent_count()), 0) {}

void AgentFeatures::compute(const Solution& solution) {
    const Grid& grid = instance_.grid();
    std::fill(heat_.begin(), heat_.end(), 0);
    for (const Path& path : solution) {
        for (const std::int32_t v : path) ++heat_[static_cast<std::size_t>(v)];
    }
    const int n = instance_.agent_count();
    for (int i = 0; i < n; ++i) {
        const Path& path = solution[static_cast<std::size_t>(i)];
        const Agent& agent = instance_.agent(i);
        double* f = values_.data() + static_cast<std::size_t>(i) * kAgentFeatureCount;
        const int distance = instance_.shortest_cost(i);
        const int cost = path_cost(path);
        f[0] = distance;
        f[1] = grid.row(agent.start);
        f[2] = grid.column(agent.start);
        f[3] = grid.row(agent.goal);
        f[4] = grid.column(agent.goal);
        f[5] = grid.degree(agent.goal);
        f[6] = cost - distance;
        f[7] = distance > 0 ? static_cast<double>(cost) / distance : 1.0;
        int heat_min = std::numeric_limits<int>::max();
        int heat_max = 0;
        std::int64_t heat_sum = 0;
        std::array<int, 5> steps_by_degree{};
        for (const std::int32_t v : path) {
            const int h = heat_[static_cast<std::size_t>(v)];
            heat_min = std::min(heat_min, h);
            heat_max = std::max(heat_max, h);
            heat_sum += h;
            ++steps_by_degree[static_cast<std::size_t>(grid.degree(v))];
        }
        f[8] = heat_min;
        f[9] = heat_max;
        f[10] = static_cast<double>(heat_sum);
        f[11] = static_cast<double>(heat_sum) / static_cast<double>(path.size());
        for (int d = 1; d <= 4; ++d) f[11 + d] = steps_by_degree[static_cast<std::size_t>(d)];
    }
    for (int feature = 0; feature < kAgentFeatureCount; ++feature) {
        double total = 0.0;
        for (int i = 0; i < n; ++i) total += values_[static_cast<std::size_t>(i) * kAgentFeatureCount + feature];
        totals_[static_cast<std::size_t>(feature)] = total;
        const auto first = ascending_.begin() + static_cast<std::ptrdiff_t>(feature) * n;
        std::iota(first, first + n, 0);
        const auto value = [this, feature](int a) {
            return values_[static_cast<std::size_t>(a) * kAgentFeatureCount + feature];
        };
        std::sort(first, first + n, [&value](int a, int b) { return value(a) < value(b) || (value(a) == value(b) && a < b); });
    }
}

void AgentFeatures::aggregate(std::span<const int> neighborhood, std::span<double> out) {
    if (++stamp_ == 0) {  // wrapped: forget every old stamp
        std::fill(member_stamp_.begin(), member_stamp_.end(), 0);
        stamp_ = 1;
    }
    for (const int a : neighborhood) member_stamp_[static_cast<std::size_t>(a)] = stamp_;
    const int n = instance_.agent_count();
    const int members = static_cast<int>(neighborhood.size());
    const int others = n - members;
    for (int feature = 0; feature < kAgentFeatureCount; ++feature) {
        double low = std::numeric_limits<double>::infinity();
        double high = -std::numeric_limits<double>::infinity();
        double sum = 0.0;
        for (const int a : neighborhood) {
            const double x = of(a)[static_cast<std::size_t>(feature)];
            low = std::min(low, x);
            high = std::max(high, x);
            sum += x;
        }
        out[index(0, kMin, feature)] = low;
        out[index(0, kMax, feature)] = high;
        out[index(0, kSum, feature)] = sum;
        out[index(0, kMean, feature)] = sum / members;
        if (others == 0) {
            for (int stat = 0; stat < 4; ++stat) out[index(1, stat, feature)] = 0.0;
            continue;
        }
        // The others' extremes: the first and last non-members in the feature's ascending order.
        const int* order = ascending_.data() + static_cast<std::size_t>(feature) * n;
        int first = 0;
        while (member_stamp_[static_cast<std::size_t>(order[first])] == stamp_) ++first;
        int last = n - 1;
        while (member_stamp_[static_cast<std::size_t>(order[last])] == stamp_) --last;
        const double others_sum = totals_[static_cast<std::size_t>(feature)] - sum;
        out[index(1, kMin, feature)] = of(order[first])[static_cast<std::size_t>(feature)];
        out[index(1, kMax, feature)] = of(order[last])[static_cast<std::size_t>(feature)];
        out[index(1, kSum, feature)] = others_sum;
        out[index(1, kMean, feature)] = others_sum / others;
    }
}

void normalise_columns(std::span<double> values, int columns) {
    const std::size_t width = static_cast<std::size_t>(columns);
    const std::size_t rows = width == 0 ? 0 : values.size() / width;
    for (std::size_t c = 0; c < width; ++c) {
        double low = std::numeric_limits<double>::infinity();
        double high = -std::numeric_limits<double>::infinity();
        for (std::size_t r = 0; r < rows; ++r) {
            low = std::min(low, values[r * width + c]);
            high = std::max(high, values[r * width + c]);
        }
        const double range = high - low;
        for (std::size_t r = 0; r < rows; ++r) {
            double& x = values[r * width + c];
            x = range > 0.0 ? (x - low) / range : 0.0;
        }
    }
}

}  // namespace lnslab
