#include "lnslab/neighborhood/strategy_registry.hpp"

#include <type_traits>

#include "base/name_table.hpp"
#include "learn/nns_strategy.hpp"
#include "learn/svm_strategy.hpp"
#include "neighborhood/adaptive.hpp"
#include "neighborhood/address.hpp"
#include "neighborhood/bandit.hpp"
#include "neighborhood/bandit_size.hpp"
#include "neighborhood/contextual.hpp"
#include "neighborhood/intersection.hpp"
#include "neighborhood/random_agents.hpp"
#include "neighborhood/random_walk.hpp"
#include "neighborhood/random_walk_prob.hpp"
#include "neighborhood/tackle.hpp"
#include "neighborhood/uni_bandit.hpp"
#include "io/text_lines.hpp"

namespace lnslab {
namespace {

// Makes a strategy whose constructor takes the context, or just the instance.
template <class S>
Result<std::unique_ptr<NeighborhoodStrategy>> construct(const StrategyContext& context) {
    if constexpr (std::is_constructible_v<S, const StrategyContext&>) {
        return std::unique_ptr<NeighborhoodStrategy>(std::make_unique<S>(context));
    } else {
        return std::unique_ptr<NeighborhoodStrategy>(std::make_unique<S>(context.instance));
    }
}

const StrategyEntry kStrategies[] = {
    {"random-walk",
     "Li et al. 2021: the most delayed untried agent walks towards shorter paths, collecting the agents in its way",
     RandomWalkStrategy::kOptions, construct<RandomWalkStrategy>},
    {"random-walk-prob", "the paper's RandomWalkProb: walks from agents drawn in proportion to their delays",
     RandomWalkProbStrategy::kOptions, construct<RandomWalkProbStrategy>},
    {"intersection", "agents passing a random intersection around a random time, widened over nearby intersections",
     {}, construct<IntersectionStrategy>},
    {"random", "agents drawn uniformly at random", {}, construct<RandomAgentsStrategy>},
    {"adaptive", "ALNS: roulette over random-walk, intersection and random, weighted by recent gains",
     AdaptiveStrategy::kOptions, construct<AdaptiveStrategy>},
    {"bandit", "Bandit-LNS (Phan et al. 2024): a bandit over the three heuristics, then one over sizes per heuristic",
     BanditStrategy::kOptions, construct<BanditStrategy>, true},
    {"bandit-size", "the paper's released Bandit-LNS: random-walk, with only the size chosen by a bandit",
     BanditSizeStrategy::kOptions, construct<BanditSizeStrategy>, true},
    {"uni-bandit", "the paper's Uni-Bandit: the heuristic bandit of Bandit-LNS, sizes drawn uniformly",
     UniBanditStrategy::kOptions, construct<UniBanditStrategy>, true},
    {"address", "ADDRESS (Phan et al. 2025): random-walk from a top-K delayed agent chosen by Thompson sampling",
     AddressStrategy::kOptions, construct<AddressStrategy>},
    {"tackle", "TACKLE (Phan et al. 2026): a delay-drawn intent, redirected within the top K by counterfactual bandits",
     TackleStrategy::kOptions, construct<TackleStrategy>},
    {.name = "contextual",
     .description = "lnslab's contextual bandit: Thompson sampling of (heuristic, size) pairs by a linear model of the search",
     .options = ContextualStrategy::kOptions,
     .make = ContextualStrategy::make,
     .chooses_size = true,
     .keeps_learned_state = true},
    {"svm", "SVM-LNS (Huang et al. 2022): a trained linear model ranks 20 candidates of its base strategy and size",
     kSvmOptions, SvmStrategy::make_unified, true, true},
    {"ori-svm", "SVM-LNS in Huang et al.'s setting: ranks candidates of random-walk or intersection, sizes 5-16",
     kSvmOptions, SvmStrategy::make_ori, true, true},
    {"nns", "Neural-LNS (Yan & Wu 2024): a trained network ranks 100 candidates of its base strategy and size",
     kNnsOptions, NnsStrategy::make_unified, true, true, true},
    {"ori-nns", "Neural-LNS in Yan & Wu's setting: random or random-walk candidates of a fixed size, PBS replans",
     kNnsOptions, NnsStrategy::make_ori, true, true, true, "pbs"},
};

}  // namespace

std::span<const StrategyEntry> strategy_registry() { return kStrategies; }

const StrategyEntry* find_strategy(std::string_view name) { return find_named<StrategyEntry>(kStrategies, name); }

Result<std::unique_ptr<NeighborhoodStrategy>> make_strategy(std::string_view name, const Instance& instance,
                                                            const OptionValues& values, const Clock* clock,
                                                            const NeuralRuntime* neural) {
    const StrategyEntry* entry = find_strategy(name);
    if (entry == nullptr) return Status::error("unknown strategy '" + text::printable_excerpt(name) + "'");
    const OptionReader reader(entry->options, values);
    return entry->make(StrategyContext{instance, reader, clock, neural});
}

}  // namespace lnslab
