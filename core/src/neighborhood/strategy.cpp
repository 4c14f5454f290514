#include "lnslab/neighborhood/strategy.hpp"

#include "lnslab/neighborhood/adaptive.hpp"
#include "lnslab/neighborhood/intersection.hpp"
#include "lnslab/neighborhood/random_agents.hpp"
#include "lnslab/neighborhood/random_walk.hpp"
#include "lnslab/neighborhood/random_walk_prob.hpp"

namespace lnslab {
namespace {

constexpr std::pair<StrategyKind, std::string_view> kNames[] = {
    {StrategyKind::kRandomWalk, "random-walk"},   {StrategyKind::kRandomWalkProb, "random-walk-prob"},
    {StrategyKind::kIntersection, "intersection"}, {StrategyKind::kRandom, "random"},
    {StrategyKind::kAdaptive, "adaptive"},
};

}  // namespace

std::string_view strategy_name(StrategyKind kind) {
    for (const auto& [k, name] : kNames) {
        if (k == kind) return name;
    }
    return "unknown";
}

std::optional<StrategyKind> parse_strategy(std::string_view name) {
    for (const auto& [k, n] : kNames) {
        if (n == name) return k;
    }
    return std::nullopt;
}

std::vector<std::string_view> strategy_names() {
    std::vector<std::string_view> names;
    for (const auto& entry : kNames) names.push_back(entry.second);
    return names;
}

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
