#pragma once
/// @file address.hpp
/// ADDRESS (Phan et al., AAAI 2025, "Anytime Multi-Agent Path Finding with an Adaptive
/// Delay-Based Heuristic"; thomyphan/counterfactual-mapf-lns, `bernoulie`): RandomWalk whose start
/// agent is chosen by Thompson sampling among the K most delayed agents, with a Beta(1, 1)
/// posterior per agent that counts whether neighborhoods started from it improved the solution.

#include <cstdint>
#include <string>
#include <vector>

#include "lnslab/neighborhood/agent_set.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "neighborhood/shortcut_walk.hpp"
#include "neighborhood/top_delayed.hpp"

namespace lnslab {

/// The ADDRESS strategy (`--strategy address`).
class AddressStrategy final : public NeighborhoodStrategy {
public:
    /// Its options: top-k and the walk's.
    static constexpr OptionSpec kOptions[] = {kTopKOption, kWalkConflictsOption};

    explicit AddressStrategy(const StrategyContext& context);

    bool select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) override;
    std::string_view last_choice() const override { return "random-walk"; }
    /// Success (the sum of costs fell) adds 1 to the start agent's alpha, failure to its beta.
    void observe(const NeighborhoodOutcome& outcome) override;
    /// One arm per delay rank ("rank 1" is the most delayed agent): how often each was chosen.
    ArmReport arms() const override { return {names_, choices_, last_rank_}; }

    /// The start agent of the last selection, or -1 (for tests).
    int last_start() const { return start_; }
    /// alpha and beta of `agent` (for tests).
    double alpha(int agent) const { return alpha_[static_cast<std::size_t>(agent)]; }
    double beta(int agent) const { return beta_[static_cast<std::size_t>(agent)]; }

private:
    int k_;
    WalkConflicts conflicts_;
    std::vector<double> alpha_;  // per agent, never reset (as published)
    std::vector<double> beta_;
    std::vector<int> top_;
    std::uint64_t ranked_version_ = ~std::uint64_t{0};  // the solution version top_ ranks
    AgentSet collected_;
    std::vector<std::string> names_;
    std::vector<std::int64_t> choices_;
    int start_ = -1;
    int last_rank_ = -1;
};

}  // namespace lnslab
