#pragma once
/// @file lns.hpp
/// The anytime MAPF-LNS loop (Li et al. 2021; the paper's unified setting): repeatedly select a
/// neighborhood, remove its paths, replan them against everyone else, keep the result if it is
/// better, and record the delay-versus-time curve. One call of iterate() is one iteration, so a
/// front end can drive the search step by step and log or draw between steps.

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lnslab/base/clock.hpp"
#include "lnslab/base/options.hpp"
#include "lnslab/search/instance.hpp"
#include "lnslab/lns/metrics.hpp"
#include "lnslab/neighborhood/strategy.hpp"
#include "lnslab/search/path.hpp"
#include "lnslab/search/path_table.hpp"
#include "lnslab/replan/replanner.hpp"
#include "lnslab/base/rng.hpp"
#include "lnslab/base/status.hpp"

namespace lnslab {

class NeuralRuntime;

/// When a replanned neighborhood replaces the old paths.
enum class Acceptance {
    kStrict,        ///< new sum of costs < old (every published anytime LNS loop)
    kNonWorsening,  ///< new sum of costs <= old (lnslab's default: moves along plateaus)
};

/// Which clock the time limit counts.
enum class BudgetClock {
    kCore,  ///< selection plus replanning of every iteration (the paper's scheme)
    kWall,  ///< elapsed time since the LNS started
};

/// Settings of one LNS run. These defaults are lnslab's defaults everywhere: the command line and
/// the page start from them.
struct LnsOptions {
    std::string strategy = "random-walk-prob";  ///< a strategy_registry() name; best on the large maps
    std::string replanner = "pp";               ///< a replanner_registry() name
    int neighborhood_size = 8;
    Acceptance acceptance = Acceptance::kNonWorsening;  ///< better on every benchmark map (see README)
    double time_limit = 60.0;  ///< seconds on `budget_clock`; infinity: none
    BudgetClock budget_clock = BudgetClock::kCore;
    std::int64_t max_iterations = -1;  ///< negative: no limit
    std::uint64_t seed = 0;            ///< seeds the LNS's own random stream
    /// Options of the strategy, the replan solver and (in a SessionConfig) the initial solver,
    /// by name; unset ones take the defaults their registry rows declare.
    OptionValues options;
    /// The network library neural strategies (nns, ori-nns) score with; not owned, and must
    /// outlive the search. Null: none (the WebAssembly build), so those strategies fail.
    const NeuralRuntime* neural_runtime = nullptr;
};

/// What one iteration did.
struct IterationRecord {
    std::int64_t index = 0;            ///< 1-based
    double core_time = 0.0;            ///< total core seconds after this iteration
    double wall_time = 0.0;            ///< total wall seconds after this iteration
    std::string_view strategy;         ///< heuristic that chose the (last tried) neighborhood
    int neighborhood_size = 0;         ///< agents of the last neighborhood replanned; 0 when selection found none
    std::int64_t old_sum_of_costs = 0; ///< of the whole solution before the iteration
    std::int64_t new_sum_of_costs = 0; ///< of the whole solution after it
    bool accepted = false;
    double selection_us = 0.0;         ///< microseconds choosing the neighborhood (ranked strategies: proposing
                                       ///< every candidate and predicting)
    double prediction_us = 0.0;        ///< the part of selection_us spent predicting (features and model)
    double replan_us = 0.0;            ///< microseconds removing, replanning and reinserting (every try)
    std::int64_t planner_expansions = 0;  ///< single-agent search expansions of the replans
    /// Neighborhoods replanned: 1 (0 when selection found none); a ranked strategy's candidates
    /// are tried best first until one is accepted, so up to its number of candidates.
    int tries = 0;
};

/// Why the search ended.
enum class StopReason { kRunning, kTimeLimit, kIterationLimit, kOptimal, kStrategyFailed };

/// An anytime LNS search over one instance.
class Lns {
public:
    /// Starts a search from `initial` (one valid trimmed path per agent). `instance` and the
    /// clocks are kept by reference; the core clock times selection and replanning, the wall clock
    /// the time that passes. Fails on bad options (neighborhood size < 1, negative time limit) or
    /// a solution of the wrong size. `strategy`, when given, is the strategy options.strategy
    /// names, built for `instance` with options.options, the core clock and
    /// options.neural_runtime and not used yet (Session builds it once to check its options);
    /// null: built here.
    static Result<std::unique_ptr<Lns>> create(const Instance& instance, Solution initial, const LnsOptions& options,
                                               RunClocks clocks,
                                               std::unique_ptr<NeighborhoodStrategy> strategy = nullptr);

    Lns(const Lns&) = delete;
    Lns& operator=(const Lns&) = delete;

    /// Runs one iteration and returns true, or returns false without doing anything once the
    /// search has stopped.
    bool iterate();

    /// Replaces the paths of `agents` by theirs in `source`, e.g. to put back an earlier state
    /// (benchmarks measure every iteration from the same solution). The result must be a valid
    /// solution. Not an iteration; the curve is left alone.
    void restore_paths(std::span<const int> agents, const Solution& source);

    /// Why the search stopped, or kRunning.
    StopReason stop_reason() const;
    /// True once the search has stopped.
    bool finished() const { return stop_reason() != StopReason::kRunning; }
    /// Why the strategy failed (its model could not score), when the stop reason is
    /// kStrategyFailed; OK otherwise. The solution is the last one found, valid.
    const Status& strategy_failure() const { return strategy_failure_; }

    /// The current solution.
    const Solution& solution() const { return solution_; }
    /// Current sum of costs.
    std::int64_t sum_of_costs() const { return sum_of_costs_; }
    /// Current sum of delays.
    std::int64_t delay() const { return sum_of_costs_ - instance_.sum_of_distances(); }
    /// Delay of the initial solution.
    std::int64_t initial_delay() const { return curve_.front().delay; }
    /// Current delay of each agent.
    std::span<const int> agent_delays() const { return delays_; }
    /// Agents of the last neighborhood (empty when its selection failed).
    std::span<const int> last_neighborhood() const { return neighborhood_; }
    /// The paths the last neighborhood had before its accepted replan, index k for agent
    /// last_neighborhood()[k] (the teaching view shows old and new side by side). Empty unless the
    /// last iteration was accepted.
    std::span<const Path> last_replaced_paths() const {
        if (!last_.accepted) return {};
        return {new_paths_.data(), neighborhood_.size()};
    }
    /// The record of the last iteration (index 0 before the first).
    const IterationRecord& last_iteration() const { return last_; }

    /// Iterations done.
    std::int64_t iterations() const { return last_.index; }
    /// Iterations whose neighborhood was accepted.
    std::int64_t accepted_iterations() const { return accepted_; }
    /// Iterations whose selection found no neighborhood.
    std::int64_t failed_selections() const { return failed_selections_; }
    /// Core seconds so far.
    double core_time() const { return core_time_; }
    /// Core seconds spent choosing neighborhoods (proposing and predicting, for ranked strategies).
    double selection_time() const { return selection_time_; }
    /// The part of selection_time() spent predicting (features and model of ranked strategies).
    double prediction_time() const { return prediction_time_; }
    /// Core seconds spent replanning (every neighborhood tried).
    double replan_time() const { return core_time_ - selection_time_; }
    /// Neighborhoods replanned over all iterations (more than the iterations for ranked strategies).
    std::int64_t neighborhoods_tried() const { return neighborhoods_tried_; }
    /// Iterations per second of core time (0 before any core time).
    double iterations_per_second() const {
        return core_time_ > 0.0 ? static_cast<double>(iterations()) / core_time_ : 0.0;
    }
    /// Wall seconds since the search started.
    double wall_time() const { return wall_clock_.now_seconds() - wall_start_; }
    /// Delay-versus-time points: the initial solution at time 0, then every improvement.
    const std::vector<CurvePoint>& curve() const { return curve_; }
    /// Area under the delay curve over the budget clock's time (core or wall), up to the time
    /// limit when the time limit ended the run, and up to the time spent by the last iteration
    /// otherwise.
    double area_under_curve() const;

    /// The options in force.
    const LnsOptions& options() const { return options_; }
    /// The strategy's arms and their choice counts (empty unless it learns which arm to use).
    ArmReport arms() const { return strategy_->arms(); }
    /// What the strategy has learned, for a later run (empty unless it keeps something).
    std::string learned_state() const { return strategy_->learned_state(); }
    /// Single-agent planner counters.
    const PlannerStats& planner_stats() const { return replanner_->planner_stats(); }

private:
    Lns(const Instance& instance, Solution initial, const LnsOptions& options, RunClocks clocks);

    double budget_used() const { return options_.budget_clock == BudgetClock::kCore ? core_time_ : wall_time(); }
    /// The clock the time limit counts on.
    const Clock& budget_clock() const { return options_.budget_clock == BudgetClock::kCore ? core_clock_ : wall_clock_; }
    bool replan_neighborhood(const Deadline& deadline, bool observed, IterationRecord& record);
    void commit(std::int64_t old_cost);

    const Instance& instance_;
    const Clock& core_clock_;
    const Clock& wall_clock_;
    LnsOptions options_;
    Rng rng_;
    std::unique_ptr<NeighborhoodStrategy> strategy_;
    std::unique_ptr<Replanner> replanner_;
    PathTable table_;
    Solution solution_;
    std::vector<int> delays_;
    std::int64_t sum_of_costs_ = 0;
    std::uint64_t version_ = 0;
    std::vector<int> neighborhood_;
    std::vector<Path> new_paths_;  // scratch, swapped with the solution's paths on acceptance
    IterationRecord last_;
    std::int64_t accepted_ = 0;
    std::int64_t failed_selections_ = 0;
    Status strategy_failure_ = Status::ok();
    double core_time_ = 0.0;
    double selection_time_ = 0.0;
    double prediction_time_ = 0.0;
    std::int64_t neighborhoods_tried_ = 0;
    double wall_start_ = 0.0;
    std::vector<CurvePoint> curve_;
};

/// OK when `options` are usable (known strategy and replan solver, neighborhood size ≥ 1, time
/// limit ≥ 0), else a message naming the first bad one.
Status check_lns_options(const LnsOptions& options);

/// Report name of why a run stopped: running, time limit, iteration limit, optimal.
std::string_view stop_reason_name(StopReason reason);

/// Command-line name of an acceptance rule: strict, non-worsening.
std::string_view acceptance_name(Acceptance acceptance);

/// The acceptance rule with command-line name `name`, if any.
std::optional<Acceptance> parse_acceptance(std::string_view name);

/// Command-line names of every acceptance rule: strict, non-worsening.
std::vector<std::string_view> acceptance_names();

/// Command-line name of a budget clock: core, wall.
std::string_view budget_clock_name(BudgetClock clock);

/// The budget clock with command-line name `name`, if any.
std::optional<BudgetClock> parse_budget_clock(std::string_view name);

/// Command-line names of every budget clock (the default first).
std::vector<std::string_view> budget_clock_names();

}  // namespace lnslab
