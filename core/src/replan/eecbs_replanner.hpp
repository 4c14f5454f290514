#pragma once
/// @file eecbs_replanner.hpp
/// EECBS as the LNS replan solver, the published codes' third choice (`--replanAlgo EECBS`): the
/// neighborhood's agents at once against everyone else's fixed paths, suboptimality 1.1, under a
/// time cap per replan.

#include "lnslab/base/options.hpp"
#include "lnslab/base/rng.hpp"
#include "lnslab/replan/replanner.hpp"
#include "lnslab/search/instance.hpp"
#include "search/eecbs.hpp"

namespace lnslab {

/// EECBS over a neighborhood.
class EecbsReplanner final : public Replanner {
public:
    /// Its options: eecbs-replan-w, eecbs-replan-time-cap, eecbs-replan-node-limit.
    static constexpr OptionSpec kOptions[] = {
        {"eecbs-replan-w", OptionType::kReal, "1.1", "EECBS replan solver: suboptimality w", 1.0, 1e6},
        {"eecbs-replan-time-cap", OptionType::kReal, "0.6",
         "EECBS replan solver: seconds per replan before giving up (the published code: time limit / 100)", 0.0,
         1e9, true, true},
        {"eecbs-replan-node-limit", OptionType::kInteger, "10000",
         "EECBS replan solver: high-level nodes generated per replan before giving up", 1.0, 1e9},
    };

    /// A replanner for `instance` drawing root orders from `rng` (both kept by reference), with the
    /// settings `options` reads.
    EecbsReplanner(const Instance& instance, Rng& rng, const OptionReader& options);

    bool replan(std::span<const int> agents, std::int64_t cost_limit, PathTable& table, std::span<Path> new_paths,
                const Deadline* deadline) override;
    const PlannerStats& planner_stats() const override { return search_.planner_stats(); }

private:
    Rng& rng_;
    EecbsOptions settings_;
    double time_cap_;
    Eecbs search_;
};

}  // namespace lnslab
