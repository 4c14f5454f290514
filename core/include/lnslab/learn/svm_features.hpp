#pragma once
/// @file svm_features.hpp
/// The features SVM-LNS (Huang, Li, Koenig, Dilkina, AAAI 2022) ranks neighborhoods by: 16 per
/// agent, aggregated over a neighborhood's agents and over the other agents into 128 values,
/// which are min-max normalised over the candidates of one state.

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "lnslab/search/instance.hpp"
#include "lnslab/search/path.hpp"

namespace lnslab {

/// Features per agent.
inline constexpr int kAgentFeatureCount = 16;
/// Features per neighborhood: {min, max, sum, mean} of each agent feature over the
/// neighborhood's agents, then the same over the other agents.
inline constexpr int kNeighborhoodFeatureCount = 8 * kAgentFeatureCount;

/// Names of the per-agent features, in order: shortest distance d(s, g); start row, start column;
/// goal row, goal column; degree of the goal vertex; delay (cost - d); delay ratio cost / d (1
/// when d = 0); minimum, maximum, sum and mean "heat" over the path's time steps, where the heat
/// of a vertex is how many time steps of all paths (this one included, waits included, each
/// path's goal once) are spent on it; time steps spent on vertices of degree 1, 2, 3 and 4.
/// A path's time steps are 0 .. cost (cost + 1 of them).
std::span<const std::string_view> agent_feature_names();

/// The per-agent features of every agent of one solution, and their aggregation over
/// neighborhoods. Buffers are kept, so recomputing allocates nothing once they have grown.
class AgentFeatures {
public:
    /// Features for `instance`'s agents (kept by reference).
    explicit AgentFeatures(const Instance& instance);

    /// Recomputes every agent's features for `solution` (trimmed paths, one per agent).
    void compute(const Solution& solution);

    /// Agent `agent`'s 16 features, as of the last compute().
    std::span<const double> of(int agent) const {
        return {values_.data() + static_cast<std::size_t>(agent) * kAgentFeatureCount, kAgentFeatureCount};
    }

    /// Writes the 128 features of `neighborhood` (distinct agents, non-empty) into `out`: index
    /// block * 64 + stat * 16 + feature, with block 0 = the neighborhood's agents and 1 = the
    /// others, stat 0..3 = min, max, sum, mean. The other agents' block is 0 when there are none.
    void aggregate(std::span<const int> neighborhood, std::span<double> out);

private:
    double value(int agent, int feature) const {
        return values_[static_cast<std::size_t>(agent) * kAgentFeatureCount + static_cast<std::size_t>(feature)];
    }
    void rank_extremes(int feature);
    double others_extreme(int feature, bool highest) const;

    const Instance& instance_;
    std::vector<double> values_;              // agent-major, kAgentFeatureCount per agent
    std::array<double, kAgentFeatureCount> totals_{};
    // Per feature, the `extremes_` agents of lowest value and of highest value (ties: lower id
    // first), in that order: the others' minimum and maximum are the first non-members there (a
    // scan of every agent only when a neighborhood holds all of them).
    int extremes_ = 0;
    std::vector<int> lowest_;
    std::vector<int> highest_;
    bool fixed_ranked_ = false;               // the instance's fixed features are ranked
    std::vector<int> heat_;                   // per vertex
    std::vector<std::uint32_t> member_stamp_;  // per agent: == stamp_ when in the neighborhood
    std::uint32_t stamp_ = 0;
};

/// Min-max normalises each column of the row-major matrix `values` (`columns` wide) over its rows,
/// in place: x' = (x - min) / (max - min), and 0 when a column is constant.
void normalise_columns(std::span<double> values, int columns);

}  // namespace lnslab
