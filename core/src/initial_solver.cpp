#include "lnslab/initial_solver.hpp"

#include "lnslab/lacam2.hpp"
#include "lnslab/lns2.hpp"
#include "lnslab/prioritized_planning.hpp"
#include "name_table.hpp"

namespace lnslab {
namespace {

constexpr std::pair<InitialSolverKind, std::string_view> kNames[] = {
    {InitialSolverKind::kPrioritized, "pp"},
    {InitialSolverKind::kLns2, "lns2"},
    {InitialSolverKind::kLacam2, "lacam2"},
};

}  // namespace

std::string_view initial_solver_name(InitialSolverKind kind) { return name_in<InitialSolverKind>(kNames, kind); }

std::optional<InitialSolverKind> parse_initial_solver(std::string_view name) {
    return kind_named<InitialSolverKind>(kNames, name);
}

Status solve_initial(InitialSolverKind kind, const Instance& instance, Rng& rng, const Deadline& deadline,
                     Solution& solution, InitialSolveStats& stats) {
    switch (kind) {
        case InitialSolverKind::kPrioritized: return solve_prioritized(instance, rng, deadline, solution, stats);
        case InitialSolverKind::kLns2: return solve_lns2(instance, rng, deadline, solution, stats);
        case InitialSolverKind::kLacam2: return solve_lacam2(instance, rng, deadline, solution, stats);
    }
    return Status::error("unknown initial solver");
}

std::string describe_attempts(InitialSolverKind kind, int attempts) {
    const std::string count = std::to_string(attempts);
    const char* plural = attempts == 1 ? "" : "s";
    switch (kind) {
        case InitialSolverKind::kLns2:
            return attempts == 0 ? "first priority order worked" : count + " repair iteration" + plural;
        case InitialSolverKind::kLacam2: return count + " PIBT run" + plural;
        case InitialSolverKind::kPrioritized: break;
    }
    return count + " priority order" + plural;
}

std::vector<std::string_view> initial_solver_names() { return names_in<InitialSolverKind>(kNames); }

}  // namespace lnslab
