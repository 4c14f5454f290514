// The golden determinism check, built natively and for WebAssembly: generates an instance from a
// fixed seed, solves it, validates it, and compares the solution hash with the pinned value.
// Both builds must print the same hash; a change to any algorithm that alters results must
// update the pin deliberately.

#include <cstdio>

#include "lnslab/generators.hpp"
#include "lnslab/instance.hpp"
#include "lnslab/prioritized_planning.hpp"
#include "lnslab/validator.hpp"

namespace {
constexpr unsigned long long kGoldenHash = 0x0bc82d8a3d8e2dd5ULL;
}

int main() {
    using namespace lnslab;
    Rng rng(7);
    Result<Grid> grid = generate_random_map(24, 24, 15.0, rng);
    Result<std::vector<ScenarioEntry>> entries = generate_scenario(grid.value(), "check.map", 40, rng);
    Result<std::vector<Agent>> agents = select_agents(entries.value(), grid.value(), 40);
    Result<Instance> instance = Instance::create(grid.value(), agents.value());
    if (!instance.is_ok()) {
        std::printf("instance failed: %s\n", instance.message().c_str());
        return 1;
    }
    ManualClock clock;  // never advances: the iteration is bounded by success instead
    Solution solution;
    InitialSolveStats stats;
    const Status status = solve_prioritized(instance.value(), rng, Deadline::never(clock), solution, stats);
    if (!status.is_ok()) {
        std::printf("solve failed: %s\n", status.message().c_str());
        return 1;
    }
    const Violation v = validate_solution(instance.value(), solution);
    const auto hash = static_cast<unsigned long long>(solution_hash(solution));
    std::printf("sum_of_costs=%lld hash=%016llx valid=%s\n", static_cast<long long>(sum_of_costs(solution)), hash,
                v.ok() ? "yes" : v.message.c_str());
    if (hash != kGoldenHash) std::printf("hash differs from the golden %016llx\n", kGoldenHash);
    return v.ok() && hash == kGoldenHash ? 0 : 1;
}
