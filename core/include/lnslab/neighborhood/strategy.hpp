#pragma once
/// @file strategy.hpp
/// Neighborhood selection: the destroy step of MAPF-LNS. A strategy looks at the current solution
/// and names the agents whose paths the replanner will remove and plan again. Strategies choose
/// agents only; they never plan paths.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "lnslab/instance.hpp"
#include "lnslab/path.hpp"
#include "lnslab/path_table.hpp"
#include "lnslab/rng.hpp"

namespace lnslab {

/// What a strategy may read: the search's current state.
struct SearchView {
    const Instance& instance;
    const Solution& solution;     ///< current trimmed paths
    const PathTable& table;       ///< holds every current path
    std::span<const int> delays;  ///< current delay of each agent
    std::uint64_t version;        ///< changes whenever the solution changes
};

/// A neighborhood selection heuristic.
class NeighborhoodStrategy {
public:
    virtual ~NeighborhoodStrategy() = default;

    /// Puts distinct agents into `agents` (cleared first), aiming at `size` of them. Returns false
    /// when no useful neighborhood was found (the iteration is then wasted, as in the paper).
    virtual bool select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) = 0;

    /// Name of the heuristic that chose the last neighborhood (Adaptive reports its chosen arm).
    virtual std::string_view last_choice() const = 0;

    /// Tells the strategy how the last neighborhood fared: the decrease of the sum of costs
    /// (0 when rejected) and the neighborhood's size. Called only after a successful select().
    virtual void observe(std::int64_t improvement, int neighborhood_size) {
        (void)improvement;
        (void)neighborhood_size;
    }
};

/// The strategies lnslab offers.
enum class StrategyKind { kRandomWalk, kRandomWalkProb, kIntersection, kRandom, kAdaptive };

/// Command-line name of a strategy: random-walk, random-walk-prob, intersection, random, adaptive.
std::string_view strategy_name(StrategyKind kind);

/// The strategy with command-line name `name`, if any.
std::optional<StrategyKind> parse_strategy(std::string_view name);

/// Command-line names of every strategy, in the order front ends should list them.
std::vector<std::string_view> strategy_names();

/// Tunables of the strategies.
struct StrategyOptions {
    double adaptive_reaction = 0.01;  ///< r in w <- r * gain / |neighborhood| + (1 - r) * w
    double adaptive_decay = 0.01;     ///< d in w <- (1 - d) * w after a failure
};

/// A new strategy of kind `kind` for `instance` (kept by reference).
std::unique_ptr<NeighborhoodStrategy> make_strategy(StrategyKind kind, const Instance& instance,
                                                    const StrategyOptions& options = {});

}  // namespace lnslab
