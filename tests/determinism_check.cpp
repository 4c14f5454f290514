// The golden determinism check, built natively and for WebAssembly. From fixed seeds it solves
// generated instances with every initial solver, runs a fixed number of LNS iterations of every
// strategy (PP replanning) and of PBS replanning, validates every solution, and compares each
// solution hash with its pin below. Both builds must print the same hashes; a change to an
// algorithm that alters its results must update its pin deliberately, and a new registry row
// must add one. Learned strategies run with the tiny models of tests/data (compiled in).

#include <cstdio>
#include <string>
#include <string_view>

#include "check_models.hpp"
#include "lnslab/check/validator.hpp"
#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/io/generators.hpp"
#include "lnslab/lns/lns.hpp"
#include "lnslab/lns/parameters.hpp"
#include "lnslab/lns/profiles.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/replan/replanner_registry.hpp"
#include "lnslab/search/instance.hpp"

namespace {

using namespace lnslab;

struct Pin {
    std::string_view run;
    unsigned long long hash;
};

// "init/<solver>": the initial solution on the mild instance ("init-crowded/<solver>" on the
// crowded one, where LNS2 must repair); "strategy/<name>": 300 iterations from the PP solution
// ("strategy/contextual/fixed-noise": with --contextual-noise fixed; ".../improvement":
// with --contextual-forgetting improvement);
// "replan/<name>": 100 random-walk iterations with M = 6 from it; "profile/<profile>/<replan>":
// 100 iterations of the profile's default strategy from it.
constexpr Pin kPins[] = {
    {"init/pp", 0x11441140fedab473ULL},
    {"init-crowded/pp", 0x5b12d09c25bc0e7cULL},
    {"init/lns2", 0x7b1c7597852a533fULL},
    {"init-crowded/lns2", 0x79e0b361bdb1c975ULL},
    {"init/lacam2", 0x18d56011169c615fULL},
    {"init-crowded/lacam2", 0x5b163133e60a6337ULL},
    {"init/eecbs", 0x9580924fed3f2ce6ULL},
    {"init-crowded/eecbs", 0x626263d9601a89dcULL},
    {"strategy/random-walk", 0xfb1380b1042affcdULL},
    {"strategy/random-walk-prob", 0x4138c42c4cda17f3ULL},
    {"strategy/intersection", 0x8df8885544c20d4aULL},
    {"strategy/random", 0x15c8ffc555550eccULL},
    {"strategy/adaptive", 0x75b1d4f477410d95ULL},
    {"strategy/bandit", 0xf7354aa79f0957c7ULL},
    {"strategy/bandit-size", 0xd629ca154f01911fULL},
    {"strategy/uni-bandit", 0xba077f30b7fb8f33ULL},
    {"strategy/address", 0xd8e0c866f0321c38ULL},
    {"strategy/tackle", 0x017c4bb64ef72b8eULL},
    {"strategy/contextual", 0xf7a5361699dfeaf6ULL},
    {"strategy/contextual/fixed-noise", 0x6dbae95bcbe0cfceULL},
    {"strategy/contextual/improvement", 0x7daaee8aba2e8c14ULL},
    {"strategy/svm", 0x371a02b5106d8156ULL},
    {"strategy/ori-svm", 0x13aa3d686e345da9ULL},
    {"replan/pp", 0x8b40efd34f9dc54cULL},
    {"replan/pbs", 0x7c44aeb0f9abdf50ULL},
    {"replan/eecbs", 0x763c48ba227ce74fULL},
    {"profile/paper/pp", 0xb79d44d358834279ULL},
    {"profile/paper/pbs", 0xa578e2fc80536077ULL},
    {"profile/paper/eecbs", 0xa21261dd5b3079dbULL},
};

int failures = 0;

void check(std::string_view run, const Instance& instance, const Solution& solution) {
    const Violation v = validate_solution(instance, solution);
    const auto hash = static_cast<unsigned long long>(solution_hash(solution));
    std::printf("%-32s sum_of_costs=%-7lld hash=%016llx valid=%s\n", std::string(run).c_str(),
                static_cast<long long>(sum_of_costs(solution)), hash, v.ok() ? "yes" : v.message.c_str());
    const Pin* pin = nullptr;
    for (const Pin& p : kPins) {
        if (p.run == run) pin = &p;
    }
    if (!v.ok()) ++failures;
    if (pin == nullptr) {
        std::printf("  no pin for %s: add {\"%s\", 0x%016llxULL}\n", std::string(run).c_str(), std::string(run).c_str(), hash);
        ++failures;
    } else if (pin->hash != hash) {
        std::printf("  differs from the pinned %016llx\n", pin->hash);
        ++failures;
    }
}

Instance generated(int side, double obstacles, int agents, std::uint64_t seed) {
    Rng rng(seed);
    Result<Grid> grid = generate_random_map(side, side, obstacles, rng);
    Result<std::vector<ScenarioEntry>> entries = generate_scenario(grid.value(), "check.map", agents, rng);
    Result<std::vector<Agent>> chosen = select_agents(entries.value(), grid.value(), agents);
    return std::move(Instance::create(grid.value(), chosen.value())).value();
}

Solution improved(const Instance& instance, const Solution& start, LnsOptions options, const Clock& clock) {
    options.seed = 5;
    Result<std::unique_ptr<Lns>> created = Lns::create(instance, start, options, clock);
    if (!created.is_ok()) {
        std::printf("%s: %s\n", options.strategy.c_str(), created.message().c_str());
        ++failures;
        return start;
    }
    Lns& lns = *created.value();
    while (lns.iterate()) {
    }
    return lns.solution();
}

}  // namespace

int main() {
    ManualClock clock;  // never advances: runs are bounded by iterations, not time
    const Instance mild = generated(24, 15.0, 110, 7);
    const Instance crowded = generated(20, 20.0, 90, 1);
    Solution pp;
    for (const InitialSolverEntry& entry : initial_solver_registry()) {
        for (const bool is_crowded : {false, true}) {
            const Instance& instance = is_crowded ? crowded : mild;
            Rng rng(11);
            Solution solution;
            InitialSolveStats stats;
            const Status s = solve_initial(entry.name, instance, rng, Deadline::never(clock), solution, stats);
            const std::string run = std::string(is_crowded ? "init-crowded/" : "init/") + std::string(entry.name);
            if (!s.is_ok()) {
                std::printf("%s failed: %s\n", run.c_str(), s.message().c_str());
                ++failures;
                continue;
            }
            check(run, instance, solution);
            if (!is_crowded && entry.name == "pp") pp = solution;
        }
    }
    if (pp.empty()) return 1;
    for (const StrategyEntry& entry : strategy_registry()) {
        if (!strategy_available(entry, nullptr)) continue;
        LnsOptions options;
        options.strategy = std::string(entry.name);
        options.max_iterations = 300;
        for (const OptionSpec& spec : entry.options) {
            if (entry.learned && spec.name == kModelOption) options.options.set(spec, entry.name == "ori-svm" ? kCheckOriSvmModel : kCheckSvmModel);
        }
        check("strategy/" + std::string(entry.name), mild, improved(mild, pp, options, clock));
        if (entry.name == "contextual") {
            LnsOptions forgetting = options;
            for (const OptionSpec& spec : entry.options) {
                if (spec.name == "contextual-noise") options.options.set(spec, "fixed");
                if (spec.name == "contextual-forgetting") forgetting.options.set(spec, "improvement");
            }
            check("strategy/contextual/fixed-noise", mild, improved(mild, pp, options, clock));
            check("strategy/contextual/improvement", mild, improved(mild, pp, forgetting, clock));
        }
    }
    for (const ReplannerEntry& entry : replanner_registry()) {
        LnsOptions options;
        options.strategy = "random-walk";
        options.replanner = std::string(entry.name);
        options.neighborhood_size = 6;
        options.max_iterations = 100;
        check("replan/" + std::string(entry.name), mild, improved(mild, pp, options, clock));
    }
    for (const Profile& profile : profiles()) {
        if (profile.settings.empty()) continue;  // the default: covered above
        for (const ReplannerEntry& entry : replanner_registry()) {
            SessionConfig config;
            set_parameter(config, "profile", profile.name);
            config.lns.replanner = std::string(entry.name);
            config.lns.max_iterations = 100;
            check("profile/" + std::string(profile.name) + "/" + std::string(entry.name), mild,
                  improved(mild, pp, config.lns, clock));
        }
    }
    std::printf(failures == 0 ? "all hashes match their pins\n" : "%d run(s) failed or differ from their pins\n",
                failures);
    return failures == 0 ? 0 : 1;
}
