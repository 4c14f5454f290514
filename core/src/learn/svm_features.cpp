#include "lnslab/learn/svm_features.hpp"

#include <algorithm>
#include <limits>

namespace lnslab {

namespace {

constexpr std::string_view kAgentFeatureNames[kAgentFeatureCount] = {
    "distance",    "start row",   "start column", "goal row",    "goal column", "goal degree",
    "delay",       "delay ratio", "heat min",     "heat max",    "heat sum",    "heat mean",
    "degree-1 steps", "degree-2 steps", "degree-3 steps", "degree-4 steps",
};

enum Stat { kMin = 0, kMax = 1, kSum = 2, kMean = 3 };

// Distance, start and goal cells and the goal's degree depend on the instance only.
constexpr int kFixedFeatures = 6;
// Agents kept per feature at each end of its order. A neighborhood rarely holds all of them; when
// it does, the others' extreme is found by a scan of every agent.
constexpr int kExtremes = 24;

std::size_t index(int block, int stat, int feature) {
    return static_cast<std::size_t>(block * 4 * kAgentFeatureCount + stat * kAgentFeatureCount + feature);
}

}  // namespace

std::span<const std::string_view> agent_feature_names() { return kAgentFeatureNames; }

AgentFeatures::AgentFeatures(const Instance& instance)
    : instance_(instance),
      values_(static_cast<std::size_t>(instance.agent_count()) * kAgentFeatureCount, 0.0),
      extremes_(std::min(instance.agent_count(), kExtremes)),
      lowest_(static_cast<std::size_t>(extremes_) * kAgentFeatureCount, 0),
      highest_(static_cast<std::size_t>(extremes_) * kAgentFeatureCount, 0),
      heat_(static_cast<std::size_t>(instance.grid().cell_count()), 0),
      member_stamp_(static_cast<std::size_t>(instance.agent_count()), 0) {}

void AgentFeatures::rank_extremes(int feature) {
    // One pass per end, keeping the `extremes_` best so far in order: most agents are turned away
    // by one comparison with the last kept. The order (value, then id) is total, so the result is
    // unique.
    const auto keep = [this, feature](std::vector<int>& out, auto before) {
        int* kept = out.data() + static_cast<std::size_t>(extremes_) * feature;
        int count = 0;
        for (int a = 0; a < instance_.agent_count(); ++a) {
            if (count == extremes_ && !before(a, kept[count - 1])) continue;
            int k = count < extremes_ ? count++ : count - 1;
            for (; k > 0 && before(a, kept[k - 1]); --k) kept[k] = kept[k - 1];
            kept[k] = a;
        }
    };
    keep(lowest_, [this, feature](int a, int b) {
        const double x = value(a, feature);
        const double y = value(b, feature);
        return x < y || (x == y && a < b);
    });
    keep(highest_, [this, feature](int a, int b) {
        const double x = value(a, feature);
        const double y = value(b, feature);
        return x > y || (x == y && a < b);
    });
}

double AgentFeatures::others_extreme(int feature, bool highest) const {
    const int* ranked = (highest ? highest_ : lowest_).data() + static_cast<std::size_t>(extremes_) * feature;
    for (int k = 0; k < extremes_; ++k) {
        if (member_stamp_[static_cast<std::size_t>(ranked[k])] != stamp_) return value(ranked[k], feature);
    }
    double extreme = highest ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    for (int a = 0; a < instance_.agent_count(); ++a) {
        if (member_stamp_[static_cast<std::size_t>(a)] == stamp_) continue;
        extreme = highest ? std::max(extreme, value(a, feature)) : std::min(extreme, value(a, feature));
    }
    return extreme;
}

void AgentFeatures::compute(const Solution& solution) {
    const Grid& grid = instance_.grid();
    std::fill(heat_.begin(), heat_.end(), 0);
    for (const Path& path : solution) {
        for (const std::int32_t v : path) ++heat_[static_cast<std::size_t>(v)];
    }
    const int n = instance_.agent_count();
    // The fixed features are computed and ranked once; the totals add agents in id order.
    const int first_changing = fixed_ranked_ ? kFixedFeatures : 0;
    for (int feature = first_changing; feature < kAgentFeatureCount; ++feature) totals_[static_cast<std::size_t>(feature)] = 0.0;
    for (int i = 0; i < n; ++i) {
        const Path& path = solution[static_cast<std::size_t>(i)];
        double* f = values_.data() + static_cast<std::size_t>(i) * kAgentFeatureCount;
        if (!fixed_ranked_) {
            const Agent& agent = instance_.agent(i);
            f[0] = instance_.shortest_cost(i);
            f[1] = grid.row(agent.start);
            f[2] = grid.column(agent.start);
            f[3] = grid.row(agent.goal);
            f[4] = grid.column(agent.goal);
            f[5] = grid.degree(agent.goal);
        }
        const double distance = f[0];
        const int cost = path_cost(path);
        f[6] = cost - distance;
        f[7] = distance > 0 ? cost / distance : 1.0;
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
        for (int feature = first_changing; feature < kAgentFeatureCount; ++feature) {
            totals_[static_cast<std::size_t>(feature)] += f[feature];
        }
    }
    for (int feature = first_changing; feature < kAgentFeatureCount; ++feature) rank_extremes(feature);
    fixed_ranked_ = true;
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
        const double others_sum = totals_[static_cast<std::size_t>(feature)] - sum;
        out[index(1, kMin, feature)] = others_extreme(feature, false);
        out[index(1, kMax, feature)] = others_extreme(feature, true);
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
