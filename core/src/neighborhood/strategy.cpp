#include "lnslab/neighborhood/strategy.hpp"

#include "lnslab/neighborhood/adaptive.hpp"
#include "lnslab/neighborhood/intersection.hpp"
#include "lnslab/neighborhood/random_agents.hpp"
#include "lnslab/neighborhood/random_walk.hpp"
#include "lnslab/neighborhood/random_walk_prob.hpp"
#include "../name_table.hpp"

namespace lnslab {
namespace {

constexpr std::pair<StrategyKind, std::string_view> kNames[] = {
    {StrategyKind::kRandomWalk, "random-walk"},   {StrategyKind::kRandomWalkProb, "random-walk-prob"},
    {StrategyKind::kIntersection, "intersection"}, {StrategyKind::kRandom, "random"},
    {StrategyKind::kAdaptive, "adaptive"},
};

}  // namespace

std::string_view strategy_name(StrategyKind kind) { return name_in<StrategyKind>(kNames, kind); }

std::optional<StrategyKind> parse_strategy(std::string_view name) { return kind_named<StrategyKind>(kNames, name); }

std::vector<std::string_view> strategy_names() { return names_in<StrategyKind>(kNames); }

std::unique_ptr<NeighborhoodStrategy> make_strategy(StrategyKind kind, const Instance& instance,
                                                    const StrategyOptions& options) {
    switch (kind) {
        case StrategyKind::kRandomWalk: return std::make_unique<RandomWalkStrategy>(instance);
        case StrategyKind::kRandomWalkProb: return std::make_unique<RandomWalkProbStrategy>(instance);
        case StrategyKind::kIntersection: return std::make_unique<IntersectionStrategy>(instance);
        case StrategyKind::kRandom: return std::make_unique<RandomAgentsStrategy>(instance);
        case StrategyKind::kAdaptive:
            return std::make_unique<AdaptiveStrategy>(instance, options.adaptive_reaction, options.adaptive_decay);
    }
    return nullptr;
}

}  // namespace lnslab
