#include "lnslab/initial_solver.hpp"

#include "lnslab/lacam2.hpp"
#include "lnslab/lns2.hpp"
#include "lnslab/prioritized_planning.hpp"

namespace lnslab {
namespace {

constexpr std::pair<InitialSolverKind, std::string_view> kNames[] = {
    {InitialSolverKind::kPrioritized, "pp"},
    {InitialSolverKind::kLns2, "lns2"},
    {InitialSolverKind::kLacam2, "lacam2"},
};

}  // namespace

std::string_view initial_solver_name(InitialSolverKind kind) {
    for (const auto& [k, name] : kNames) {
        if (k == kind) return name;
    }
    return "unknown";
}

std::optional<InitialSolverKind> parse_initial_solver(std::string_view name) {
    for (const auto& [k, n] : kNames) {
        if (n == name) return k;
    }
    return std::nullopt;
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

std::vector<std::string_view> initial_solver_names() {
    std::vector<std::string_view> names;
    for (const auto& entry : kNames) names.push_back(entry.second);
    return names;
}

}  // namespace lnslab
