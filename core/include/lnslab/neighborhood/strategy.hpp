#pragma once
/// @file strategy.hpp
/// Neighborhood selection: the destroy step of MAPF-LNS. A strategy looks at the current solution
/// and names the agents whose paths the replanner will remove and plan again. Strategies choose
/// agents only; they never plan paths.

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lnslab/search/instance.hpp"
#include "lnslab/search/path.hpp"
#include "lnslab/search/path_table.hpp"
#include "lnslab/base/rng.hpp"
#include "lnslab/base/status.hpp"

namespace lnslab {

/// What a strategy may read: the search's current state.
struct SearchView {
    const Instance& instance;
    const Solution& solution;     ///< current trimmed paths
    const PathTable& table;       ///< holds every current path
    std::span<const int> delays;  ///< current delay of each agent
    std::uint64_t version;        ///< changes whenever the solution changes
};

/// How a replanned neighborhood fared, for strategies that learn.
struct NeighborhoodOutcome {
    std::int64_t improvement = 0;  ///< decrease of the sum of costs (0 when rejected or equal)
    int size = 0;                  ///< agents replanned
    /// Single-agent search expansions spent replanning it: a deterministic measure of its cost
    /// (a wall-clock measure would make equal seeds give different runs).
    std::int64_t planner_expansions = 0;
};

/// The arms of a learning strategy and how often each was chosen, index-aligned.
struct ArmReport {
    std::span<const std::string> names;    ///< e.g. "random-walk/8"
    std::span<const std::int64_t> choices; ///< times each arm was chosen
    int last = -1;                         ///< the arm chosen by the last select(), or -1
};

/// A neighborhood selection heuristic. Rule-based strategies offer one neighborhood per
/// iteration; ranked ones (the learned strategies) propose several, order them, and offer the
/// next through next_candidate() while the loop rejects them.
class NeighborhoodStrategy {
public:
    virtual ~NeighborhoodStrategy() = default;

    /// Puts distinct agents into `agents` (cleared first), aiming at `size` of them. Returns false
    /// when no useful neighborhood was found (the iteration is then wasted, as in the paper).
    virtual bool select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) = 0;

    /// Name of the heuristic that chose the last neighborhood (Adaptive reports its chosen arm).
    virtual std::string_view last_choice() const = 0;

    /// Tells the strategy how the last neighborhood fared: after each neighborhood replanned
    /// (the one of a successful select(), then each of next_candidate()).
    virtual void observe(const NeighborhoodOutcome& outcome) { (void)outcome; }

    /// After the loop rejected the replan of the last neighborhood offered, puts the next one of
    /// this iteration into `agents` and returns true, or returns false when there is none (always,
    /// for rule-based strategies).
    virtual bool next_candidate(std::vector<int>& agents) {
        (void)agents;
        return false;
    }

    /// Seconds one replan of this strategy's neighborhoods may take, within the time limit
    /// (infinity: only the time limit bounds it).
    virtual double replan_time_cap() const { return std::numeric_limits<double>::infinity(); }

    /// Seconds of the last select() spent predicting (features and model), as opposed to
    /// proposing; 0 for strategies without a model.
    virtual double last_prediction_seconds() const { return 0.0; }

    /// Why the strategy cannot go on (its model failed), once select() returned false for that
    /// reason; the search then stops. OK for every strategy that cannot fail.
    virtual Status failure() const { return Status::ok(); }

    /// The arms of a strategy that learns which heuristic or size to use (empty otherwise): what
    /// the teaching view charts.
    virtual ArmReport arms() const { return {}; }

    /// What the strategy has learned, as the text of its "model" option that starts a later run
    /// on this map from it (the contextual bandit's prior); empty for strategies that keep nothing.
    virtual std::string learned_state() const { return {}; }
};

}  // namespace lnslab
