#pragma once
/// @file svm_strategy.hpp
/// SVM-LNS (Huang et al., AAAI 2022) at inference: candidates ranked by a linear model of their
/// 128 normalised features. Two registry rows: `svm` (the paper's unified setting: the model's
/// base strategy and size) and `ori-svm` (Huang et al.'s: random-walk or intersection, sizes
/// 5..16). Both need a model trained in their setting by `lnslab train svm`.

#include <cstdint>
#include <memory>
#include <vector>

#include "learn/ranked_strategy.hpp"
#include "lnslab/learn/svm_features.hpp"
#include "lnslab/learn/svm_model.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"

namespace lnslab {

/// The options of svm and ori-svm.
inline constexpr OptionSpec kSvmOptions[] = {
    kModelOptionSpec,
    {"svm-candidates", OptionType::kInteger, "20", "SVM: candidate neighborhoods proposed and ranked per iteration", 1.0,
     1000.0},
    kCandidateWalkOptions[0],  // handed on to the base strategies
    kCandidateWalkOptions[1],
};

/// Ranks candidates by the model's score of their features.
class SvmStrategy final : public RankedStrategy {
public:
    /// The `svm` row: a unified-setting model, its base strategy and size.
    static Result<std::unique_ptr<NeighborhoodStrategy>> make_unified(const StrategyContext& context);
    /// The `ori-svm` row: a model trained in Huang et al.'s setting.
    static Result<std::unique_ptr<NeighborhoodStrategy>> make_ori(const StrategyContext& context);

    SvmStrategy(const Instance& instance, SvmModel model, CandidateProposer proposer, const Clock* clock);

private:
    static Result<std::unique_ptr<NeighborhoodStrategy>> make(const StrategyContext& context, SvmSetting setting);
    Status score(const SearchView& view, const CandidateSet& candidates, Rng& rng, std::span<double> scores) override;

    SvmModel model_;
    AgentFeatures features_;
    std::uint64_t features_version_ = ~std::uint64_t{0};
    std::vector<double> rows_;  // candidates x kNeighborhoodFeatureCount
};

}  // namespace lnslab
