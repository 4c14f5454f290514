#pragma once
/// @file nns_strategy.hpp
/// Neural-LNS (Yan & Wu, ICLR 2024) at inference: each iteration, rule-based strategies propose
/// candidates, a network scores them from the pooled paths (nns_input.hpp), the diversity filter
/// masks candidates of often-replanned agents, and the best one alone is replanned. Two registry
/// rows: `nns` (the paper's unified setting: the model's base strategy and size, PP replans) and
/// `ori-nns` (Yan & Wu's: random or random-walk of a fixed size per map, PBS replans). The network
/// runs in a NeuralRuntime that the native front end gives; without one neither can be made.

#include <cstdint>
#include <memory>

#include "learn/diversity_filter.hpp"
#include "learn/ranked_strategy.hpp"
#include "lnslab/learn/neural_runtime.hpp"
#include "lnslab/learn/nns_input.hpp"
#include "lnslab/learn/nns_model.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"

namespace lnslab {

/// The options of nns and ori-nns.
inline constexpr OptionSpec kNnsOptions[] = {
    kModelOptionSpec,
    // "100": kNnsCandidates (a default is text here; a test checks they agree).
    {"nns-candidates", OptionType::kInteger, "100", "NNS: candidate neighborhoods proposed and scored per iteration", 1.0,
     1000.0},
    kCandidateWalkOptions[0],  // handed on to the base strategies
    kCandidateWalkOptions[1],
};

/// Seconds an ori-nns replan may take: the PBS cut-off of Yan & Wu's code (PBS's own
/// pbs-time-cap bounds it too).
inline constexpr double kOriNnsReplanCap = 20.0;

/// Offers the candidate the network scores best among those the diversity filter keeps.
class NnsStrategy final : public RankedStrategy {
public:
    /// The `nns` row: a unified-setting model, its base strategy and size.
    static Result<std::unique_ptr<NeighborhoodStrategy>> make_unified(const StrategyContext& context);
    /// The `ori-nns` row: a model trained in Yan & Wu's setting, candidates of that setting.
    static Result<std::unique_ptr<NeighborhoodStrategy>> make_ori(const StrategyContext& context);

    NnsStrategy(const Instance& instance, const NnsModel& model, std::unique_ptr<NeuralScorer> scorer,
                CandidateProposer proposer, const Clock* clock, RankedLimits limits);

    /// Counts the agents of an improving neighborhood (the reference accepts improvements only).
    void observe(const NeighborhoodOutcome& outcome) override;

    /// The diversity filter's counts (for tests).
    const DiversityFilter& diversity() const { return diversity_; }

private:
    static Result<std::unique_ptr<NeighborhoodStrategy>> make(const StrategyContext& context, NnsSetting setting);
    Status score(const SearchView& view, const CandidateSet& candidates, Rng& rng, std::span<double> scores) override;

    std::unique_ptr<NeuralScorer> scorer_;
    NnsInputBuilder input_;
    std::uint64_t input_version_ = ~std::uint64_t{0};
    DiversityFilter diversity_;
};

}  // namespace lnslab
