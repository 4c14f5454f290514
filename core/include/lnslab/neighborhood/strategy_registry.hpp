#pragma once
/// @file strategy_registry.hpp
/// The one list of neighborhood strategies. The command line's choices and help, the WebAssembly
/// bindings, the page's menus, the tests and the benchmarks all read it; adding a strategy is one
/// source pair in core/src/neighborhood/ plus one row in strategy_registry.cpp.

#include <memory>
#include <span>
#include <string_view>

#include "lnslab/base/clock.hpp"
#include "lnslab/base/options.hpp"
#include "lnslab/base/status.hpp"
#include "lnslab/neighborhood/strategy.hpp"
#include "lnslab/search/instance.hpp"

namespace lnslab {

class NeuralRuntime;

/// What a strategy is made from.
struct StrategyContext {
    const Instance& instance;     ///< kept by reference by the strategy
    const OptionReader& options;  ///< its options, or their defaults
    /// The search's clock, for strategies that report how their selection time splits (kept by
    /// reference; null: not measured). Never let it steer a choice: equal seeds give equal runs.
    const Clock* clock = nullptr;
    /// The neural network library that neural strategies (Neural-LNS) score with (kept by
    /// reference; null: none, as in the WebAssembly build).
    const NeuralRuntime* neural = nullptr;
};

/// One registered strategy.
struct StrategyEntry {
    std::string_view name;         ///< command-line name, e.g. "random-walk"
    std::string_view description;  ///< one line for help texts and menus
    std::span<const OptionSpec> options;  ///< the options it reads, with their defaults
    /// Makes the strategy; fails when its options do not fit together.
    Result<std::unique_ptr<NeighborhoodStrategy>> (*make)(const StrategyContext& context);
    /// True when the strategy chooses neighborhood sizes itself, ignoring --neighborhood-size.
    bool chooses_size = false;
    /// True when it ranks candidates with a trained model, given as the text of its "model"
    /// option (kModelOption); front ends read the model file.
    bool learned = false;
    /// True when it needs a NeuralRuntime (StrategyContext::neural), which only the native
    /// command line gives.
    bool neural = false;
    /// The replan solver its setting uses when the user names none (empty: the usual default),
    /// e.g. "pbs" for ori-nns (Yan & Wu replan with PBS). Front ends apply it.
    std::string_view default_replanner = {};
    /// True when it can write what it learned (NeighborhoodStrategy::learned_state()) for a
    /// later run's model option, as the contextual bandit writes its prior.
    bool keeps_learned_state = false;
};

/// The option holding a model as JSON text: a learned strategy's trained model, or another
/// strategy's optional prior.
inline constexpr std::string_view kModelOption = "model";

/// The declaration of kModelOption, shared by every strategy that reads one.
inline constexpr OptionSpec kModelOptionSpec{
    kModelOption, OptionType::kText, "",
    "learned strategies: the trained model, from lnslab train svm or train nns (the command line's default: "
    "maps/models/<map>-<strategy>.json); contextual: an optional prior, from lnslab solve --save-learned"};

/// Every strategy, in the order front ends list them.
std::span<const StrategyEntry> strategy_registry();

/// True when `entry` can be made with `runtime` (null: none). Neural rows cannot be made without
/// one, so every loop over the registry where no runtime exists (the WebAssembly build, the
/// core's tests, checks and benchmarks) skips the rows this rejects.
inline bool strategy_available(const StrategyEntry& entry, const NeuralRuntime* runtime) {
    return !entry.neural || runtime != nullptr;
}

/// The strategy named `name`, or null.
const StrategyEntry* find_strategy(std::string_view name);

/// A new strategy named `name` for `instance` with option values `values` (the rest default),
/// timing its phases on `clock` if given and scoring neural ones with `neural` (kept by
/// reference); fails for an unknown name or options that do not fit (e.g. a learned strategy's
/// model that is missing, malformed or made for another map, or a neural one without a runtime).
Result<std::unique_ptr<NeighborhoodStrategy>> make_strategy(std::string_view name, const Instance& instance,
                                                            const OptionValues& values = {},
                                                            const Clock* clock = nullptr,
                                                            const NeuralRuntime* neural = nullptr);

}  // namespace lnslab
