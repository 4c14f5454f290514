#pragma once
/// @file random_walk_prob.hpp
/// RandomWalkProb (the paper's appendix, Algorithm 1): like RandomWalk, but without a tabu list,
/// and every start agent, the first and each later one, is drawn with probability
/// delay(p_i) / sum_j delay(p_j).

#include <cstdint>
#include <vector>

#include "lnslab/neighborhood/agent_set.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "neighborhood/shortcut_walk.hpp"

namespace lnslab {

/// Draws agents with probability proportional to their delays (prefix sums, binary search).
class DelaySampler {
public:
    /// Rebuilds the prefix sums from `delays` (negative delays count as 0).
    void rebuild(std::span<const int> delays);
    /// Sum of all delays.
    std::int64_t total() const { return prefix_.empty() ? 0 : prefix_.back(); }
    /// An agent drawn with probability delay / total; total() must be positive.
    int draw(Rng& rng) const;

private:
    std::vector<std::int64_t> prefix_;  // prefix_[i] = delays[0] + ... + delays[i]
};

/// The names random-walk-prob-start-joins accepts.
inline constexpr std::string_view kYesNo[] = {"yes", "no"};

/// The declaration of random-walk-prob-start-joins: read by RandomWalkProb, declared too by every
/// strategy that hands it on to one.
inline constexpr OptionSpec kStartJoinsOption{
    "random-walk-prob-start-joins", OptionType::kChoice, "yes",
    "RandomWalkProb: the first drawn agent joins the neighborhood (yes) or only when a walk meets it (no, the "
    "paper's code)",
    0.0, 0.0, false, false, kYesNo};

/// The RandomWalkProb heuristic. The first start agent joins the neighborhood (unless
/// random-walk-prob-start-joins is no, as in the paper's code); later start agents join only when
/// a walk runs into them (the paper's Algorithm 1). At most kWalksPerNeighborhood walks.
class RandomWalkProbStrategy final : public NeighborhoodStrategy {
public:
    /// Its options: walk-conflicts and random-walk-prob-start-joins.
    static constexpr OptionSpec kOptions[] = {kWalkConflictsOption, kStartJoinsOption};

    explicit RandomWalkProbStrategy(const Instance& instance, WalkConflicts conflicts = WalkConflicts::kAll,
                                    bool start_joins = true);
    /// Reads its options from the context.
    explicit RandomWalkProbStrategy(const StrategyContext& context);

    bool select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) override;
    std::string_view last_choice() const override { return "random-walk-prob"; }

    /// Start agents drawn by the last select(), in order (for tests).
    const std::vector<int>& last_start_agents() const { return starts_; }

private:
    WalkConflicts conflicts_;
    bool start_joins_;
    DelaySampler sampler_;
    std::uint64_t sampled_version_ = ~std::uint64_t{0};
    AgentSet collected_;
    std::vector<int> starts_;
};

}  // namespace lnslab
