#pragma once
/// @file session.hpp
/// The sliced front door to lnslab, in the style of recastnavigation's init/update/finalize
/// queries: load an instance, configure, start (initial solution), then step the anytime search
/// in budgets as small as a UI frame, reading the solution and the curve between steps. The
/// command line, the tests and the WebAssembly bindings all drive the core through it.

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "lnslab/base/clock.hpp"
#include "lnslab/init/initial_solve_stats.hpp"
#include "lnslab/lns/session_config.hpp"
#include "lnslab/search/instance.hpp"
#include "lnslab/lns/lns.hpp"
#include "lnslab/base/status.hpp"

namespace lnslab {

/// What a call of step() did and where the search stands.
struct StepReport {
    int iterations_done = 0;         ///< in this call
    std::int64_t iterations = 0;     ///< in total
    std::int64_t sum_of_costs = 0;
    std::int64_t delay = 0;
    double core_time = 0.0;          ///< LNS core seconds so far
    double wall_time = 0.0;          ///< LNS wall seconds so far
    bool improved = false;           ///< the delay fell during this call
    bool paths_changed = false;      ///< an iteration was accepted during this call (non-worsening
                                     ///< acceptance changes paths without lowering the delay)
    bool finished = false;           ///< the search has stopped (limit reached or optimal)
};

/// One instance, one configuration, one anytime search.
class Session {
public:
    /// A session timing its work on `clocks.core` and stepping on `clocks.wall` (both kept by
    /// reference; one clock can be both).
    explicit Session(RunClocks clocks) : clocks_(clocks) {}

    /// Parses a MovingAI map and scenario and takes the first `agents` agents. Drops any search.
    Status load(std::string_view map_text, std::string_view scenario_text, int agents);
    /// Uses an instance built elsewhere (e.g. generated). Drops any search.
    void load(Instance instance);

    /// Sets solver options; takes effect at the next start(). Checks them, the strategy's options
    /// against the loaded instance if there is one (e.g. that a model fits the map).
    Status configure(const SessionConfig& config);

    /// Runs the initial solver (blocking, bounded by its time limit) and prepares the LNS.
    Status start();
    /// Prepares the LNS from a given initial solution instead (e.g. to compare configurations
    /// from one initial solution).
    Status start_from(Solution initial);
    /// start_from() a solution in the `--paths` text format, refused with the parser's or the
    /// validator's message ("not a valid solution: ...") unless it solves the instance.
    Status start_from_paths_text(std::string_view paths_text);

    /// Runs LNS iterations until `budget_seconds` of wall time pass, `max_iterations` are done
    /// (negative: no cap), or the search stops. Fails before start().
    Result<StepReport> step(double budget_seconds, std::int64_t max_iterations = -1);

    /// The instance, or null before load().
    const Instance* instance() const { return instance_ ? &*instance_ : nullptr; }
    /// The initial solution, or null before start().
    const Solution* initial_solution() const { return initial_ ? &*initial_ : nullptr; }
    /// What the initial solver did (meaningful after start()).
    const InitialSolveStats& initial_stats() const { return initial_stats_; }
    /// The running search, or null before start().
    const Lns* search() const { return lns_.get(); }
    /// The current solution: the search's, else the initial one, else null.
    const Solution* solution() const;
    /// The configuration in force.
    const SessionConfig& config() const { return config_; }

private:
    RunClocks clocks_;
    SessionConfig config_;
    std::optional<Instance> instance_;
    std::optional<Solution> initial_;
    InitialSolveStats initial_stats_;
    std::unique_ptr<Lns> lns_;
    std::unique_ptr<NeighborhoodStrategy> checked_strategy_;  ///< built by configure(), unused yet
};

}  // namespace lnslab
