#pragma once
/// @file prioritized_replanner.hpp
/// PP as the LNS replan solver: the neighborhood in a fresh random order, each agent planned by
/// SIPP against all other paths.

#include <limits>
#include <vector>

#include "lnslab/base/options.hpp"

#include "lnslab/search/instance.hpp"
#include "lnslab/replan/replanner.hpp"
#include "lnslab/base/rng.hpp"

namespace lnslab {

/// Prioritized planning over a neighborhood. It aborts as soon as the neighborhood can no longer
/// meet the cost limit: each agent's SIPP search is bounded by the limit minus the costs planned
/// so far and the shortest distances of the agents still to plan, which rejects exactly the
/// neighborhoods the published early abort rejects, only sooner. Sooner still, it stops a search
/// (or skips it) once the agents still to plan could not finish in time, none finishing before its
/// goal's last visit + 1: this rejects no neighborhood the bound would keep and changes no path.
class PrioritizedReplanner final : public Replanner {
public:
    /// Its option: pp-time-cap.
    static constexpr OptionSpec kOptions[] = {
        {"pp-time-cap", OptionType::kReal, "none",
         "PP: seconds per replan; a replan still running then is rejected (the paper's code: 0.6)", 0.0, 1e9, true,
         true},
    };

    /// A replanner for `instance` drawing orders from `rng` (both kept by reference), giving up
    /// a replan after `time_cap` seconds on its deadline's clock (infinity: never).
    PrioritizedReplanner(const Instance& instance, Rng& rng,
                         double time_cap = std::numeric_limits<double>::infinity());

    bool replan(std::span<const int> agents, std::int64_t cost_limit, PathTable& table, std::span<Path> new_paths,
                const Deadline* deadline) override;
    const PlannerStats& planner_stats() const override { return sipp_.stats(); }

private:
    // A lower bound on the costs of the agents at positions `from`... of order_ against `table`:
    // each agent's shortest distance, or its goal's last visit + 1 if later. Planning more agents
    // only adds paths to `table`, so the bound holds until the replan ends.
    std::int64_t earliest_finishes(std::span<const int> agents, std::size_t from, const PathTable& table) const;

    const Instance& instance_;
    Rng& rng_;
    double time_cap_;
    Sipp sipp_;
    std::vector<int> order_;  // positions into `agents`
};

}  // namespace lnslab
