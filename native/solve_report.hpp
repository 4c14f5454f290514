#pragma once
// What `lnslab solve` reports: the summary on stdout and the result JSON (schema in README.md).

#include <nlohmann/json.hpp>
#include <string>

#include "lnslab/search/instance.hpp"
#include "lnslab/lns/lns.hpp"
#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/check/validator.hpp"
#include "solve_command.hpp"

namespace lnslab::native {

/// Everything one solve run produced.
struct SolveReport {
    const SolveOptions& options;
    const SessionConfig& config;  ///< the configuration in force
    const Instance& instance;
    const InitialSolveStats& initial;
    const Status& initial_status;
    const std::vector<OptionFile>& option_files;  ///< text settings read from files
    std::int64_t initial_sum_of_costs = -1;
    const Lns* lns = nullptr;          ///< null when no LNS ran
    const Solution* solution = nullptr;  ///< final solution, null when none
    const Violation* violation = nullptr;  ///< null when not validated
};

/// Prints the one-screen summary.
void print_summary(const SolveReport& report);

/// The result document.
nlohmann::ordered_json result_json(const SolveReport& report);

}  // namespace lnslab::native
