// The golden determinism check, built natively and for WebAssembly: generates an instance from a
// fixed seed, solves it with prioritized planning, improves it with 300 iterations of every LNS
// strategy, validates it, and compares the solution hash with the pinned value; then solves the
// same instance with LaCAM2 and compares that hash with its own pin.
// Both builds must print the same hash; a change to any algorithm that alters results must
// update the pin deliberately.

#include <cstdio>
#include <string>

#include "lnslab/generators.hpp"
#include "lnslab/instance.hpp"
#include "lnslab/lacam2.hpp"
#include "lnslab/lns.hpp"
#include "lnslab/prioritized_planning.hpp"
#include "lnslab/validator.hpp"

namespace {
constexpr unsigned long long kGoldenHash = 0x0901872af9a0dd31ULL;
constexpr unsigned long long kGoldenLacam2Hash = 0x18d56011169c615fULL;
}

int main() {
    using namespace lnslab;
    Rng rng(7);
    Result<Grid> grid = generate_random_map(24, 24, 15.0, rng);
    Result<std::vector<ScenarioEntry>> entries = generate_scenario(grid.value(), "check.map", 110, rng);
    Result<std::vector<Agent>> agents = select_agents(entries.value(), grid.value(), 110);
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
    for (const StrategyKind kind : {StrategyKind::kRandomWalk, StrategyKind::kRandomWalkProb,
                                    StrategyKind::kIntersection, StrategyKind::kRandom, StrategyKind::kAdaptive}) {
        LnsOptions options;
        options.strategy = kind;
        options.max_iterations = 300;
        options.seed = 5;
        auto lns = std::move(Lns::create(instance.value(), solution, options, clock)).value();
        while (lns->iterate()) {
        }
        solution = lns->solution();
        std::printf("%-17s sum_of_costs=%lld\n", std::string(strategy_name(kind)).c_str(),
                    static_cast<long long>(lns->sum_of_costs()));
    }
    const Violation v = validate_solution(instance.value(), solution);
    const auto hash = static_cast<unsigned long long>(solution_hash(solution));
    std::printf("sum_of_costs=%lld hash=%016llx valid=%s\n", static_cast<long long>(sum_of_costs(solution)), hash,
                v.ok() ? "yes" : v.message.c_str());
    if (hash != kGoldenHash) std::printf("hash differs from the golden %016llx\n", kGoldenHash);

    Rng lacam_rng(11);
    Solution lacam;
    InitialSolveStats lacam_stats;
    const Status lacam_status = solve_lacam2(instance.value(), lacam_rng, Deadline::never(clock), lacam, lacam_stats);
    const bool lacam_valid = lacam_status.is_ok() && validate_solution(instance.value(), lacam).ok();
    const auto lacam_hash = static_cast<unsigned long long>(lacam_status.is_ok() ? solution_hash(lacam) : 0);
    std::printf("lacam2 sum_of_costs=%lld hash=%016llx valid=%s\n", static_cast<long long>(sum_of_costs(lacam)),
                lacam_hash, lacam_valid ? "yes" : "no");
    if (lacam_hash != kGoldenLacam2Hash) std::printf("lacam2 hash differs from the golden %016llx\n", kGoldenLacam2Hash);
    return v.ok() && hash == kGoldenHash && lacam_valid && lacam_hash == kGoldenLacam2Hash ? 0 : 1;
}
