#pragma once
/// @file initial_solver.hpp
/// The initial solvers that give LNS its first solution, behind one entry point.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lnslab/clock.hpp"
#include "lnslab/instance.hpp"
#include "lnslab/path.hpp"
#include "lnslab/rng.hpp"
#include "lnslab/sipp.hpp"
#include "lnslab/status.hpp"

namespace lnslab {

/// The number of colliding pairs of agents at a moment of a repairing initial solver.
struct CollisionCurvePoint {
    double seconds;       ///< since the solver started, by the injected clock
    int colliding_pairs;  ///< pairs of agents whose paths collide
};

/// What an initial solver did.
struct InitialSolveStats {
    bool solved = false;
    int attempts = 0;      ///< priority orders tried (PP); repair iterations (LNS2, 0 when its first PP succeeds); PIBT runs (LaCAM2)
    double seconds = 0.0;  ///< time spent, by the injected clock
    PlannerStats planner;  ///< single-agent planner counters
    /// LNS2: colliding pairs once every agent has a path, then at every change; empty for PP.
    std::vector<CollisionCurvePoint> collision_curve;
};

/// The initial solvers lnslab offers.
enum class InitialSolverKind { kPrioritized, kLns2, kLacam2 };

/// Command-line name of an initial solver: pp, lns2 or lacam2.
std::string_view initial_solver_name(InitialSolverKind kind);

/// The initial solver with command-line name `name`, if any.
std::optional<InitialSolverKind> parse_initial_solver(std::string_view name);

/// Finds a solution for `instance` with solver `kind` before `deadline`, drawing randomness from
/// `rng`. On success `solution` holds one trimmed path per agent; on failure it is empty and the
/// status says why.
Status solve_initial(InitialSolverKind kind, const Instance& instance, Rng& rng, const Deadline& deadline,
                     Solution& solution, InitialSolveStats& stats);

/// What `attempts` of solver `kind` were, for people: "3 priority orders", "28 repair iterations",
/// "first priority order worked" (LNS2 with nothing to repair), "52 PIBT runs".
std::string describe_attempts(InitialSolverKind kind, int attempts);

/// Command-line names of every initial solver, in the order front ends should list them.
std::vector<std::string_view> initial_solver_names();

}  // namespace lnslab
