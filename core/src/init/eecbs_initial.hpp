#pragma once
/// @file eecbs_initial.hpp
/// EECBS as an initial solver, as the published MAPF-LNS2 runs it (`--initAlgo EECBS`): every
/// agent at once, suboptimality 5, nothing fixed.

#include <span>
#include <string_view>

#include "lnslab/base/clock.hpp"
#include "lnslab/base/options.hpp"
#include "lnslab/base/rng.hpp"
#include "lnslab/base/status.hpp"
#include "lnslab/init/initial_solve_stats.hpp"
#include "lnslab/search/instance.hpp"
#include "lnslab/search/path.hpp"

namespace lnslab {

/// The names eecbs-bypass and eecbs-target-reasoning accept.
inline constexpr std::string_view kEecbsSwitchChoices[] = {"yes", "no"};

/// Its options: eecbs-w, eecbs-node-limit, eecbs-bypass, eecbs-target-reasoning.
inline constexpr OptionSpec kEecbsInitialOptions[] = {
    {"eecbs-w", OptionType::kReal, "5", "EECBS initial solver: suboptimality w (cost at most w times the optimum)",
     1.0, 1e6},
    {"eecbs-node-limit", OptionType::kInteger, "100000",
     "EECBS initial solver: high-level nodes generated before giving up", 1.0, 1e9},
    {"eecbs-bypass", OptionType::kChoice, "yes",
     "EECBS initial solver: adopt a child's paths when they have fewer conflicts within the bound (bypassing)", 0.0,
     0.0, false, false, kEecbsSwitchChoices},
    {"eecbs-target-reasoning", OptionType::kChoice, "yes",
     "EECBS initial solver: split a conflict at a parked agent's goal on its path length (no: as a vertex conflict)",
     0.0, 0.0, false, false, kEecbsSwitchChoices},
};

/// Solves `instance` with EECBS before `deadline`, with the options `options` reads; the root
/// plans the agents in an order drawn from `rng`. On success `solution` holds one trimmed path
/// per agent; on failure it is empty and the status says why (time, node or memory limit).
/// `stats.attempts` counts high-level expansions.
Status solve_eecbs_initial(const Instance& instance, Rng& rng, const Deadline& deadline, const OptionReader& options,
                           Solution& solution, InitialSolveStats& stats);

}  // namespace lnslab
