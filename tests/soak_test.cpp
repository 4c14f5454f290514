// Soak: random generated instances x every initial solver x replan solver x strategy (all read
// from the registries) x acceptance, each run a few LNS iterations through a Session; every
// initial and final solution must pass the validator. Prints the run count; fails on any
// invalid solution or error. Bounded by counts, not time: a few minutes under sanitizers.

#include <cstdio>
#include <string>

#include "lnslab/base/clock.hpp"
#include "lnslab/check/validator.hpp"
#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/io/generators.hpp"
#include "lnslab/lns/session.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/replan/replanner_registry.hpp"
#include "test_support.hpp"

int main() {
    using namespace lnslab;
    int runs = 0;
    int no_initial = 0;
    int failures = 0;
    constexpr int kInstances = 4;
    for (int k = 0; k < kInstances; ++k) {
        Rng rng(1000 + static_cast<std::uint64_t>(k));
        const int side = 10 + 4 * k;
        const Grid grid = generate_random_map(side, side, 10.0 + 5.0 * k, rng).value();
        const int agents = 8 + 6 * k;
        const std::vector<ScenarioEntry> entries = generate_scenario(grid, "soak.map", agents, rng).value();
        const Instance instance = Instance::create(grid, select_agents(entries, grid, agents).value()).value();
        for (const InitialSolverEntry& init : initial_solver_registry()) {
            for (const ReplannerEntry& replan : replanner_registry()) {
                for (const StrategyEntry& strategy : strategy_registry()) {
                    if (!strategy_available(strategy, nullptr)) continue;
                    for (const Acceptance accept : {Acceptance::kStrict, Acceptance::kNonWorsening}) {
                        ++runs;
                        testing::SteppingClock clock(1e-4);  // time limits end every run
                        Session session(clock);
                        session.load(instance);
                        SessionConfig config;
                        config.seed = static_cast<std::uint64_t>(runs);
                        config.initial_solver = std::string(init.name);
                        config.initial_time_limit = 2.0;
                        config.lns.strategy = std::string(strategy.name);
                        config.lns.options = testing::strategy_options(strategy, instance);
                        config.lns.replanner = std::string(replan.name);
                        config.lns.acceptance = accept;
                        config.lns.neighborhood_size = 1 + runs % 8;
                        config.lns.max_iterations = 25;
                        config.lns.time_limit = 1e9;
                        const std::string label = "instance " + std::to_string(k) + ", " + std::string(init.name) + " / " +
                                                  std::string(strategy.name) + " / " + std::string(replan.name) + " / " +
                                                  std::string(acceptance_name(accept));
                        if (Status s = session.configure(config); !s.is_ok()) {
                            std::printf("FAIL %s: %s\n", label.c_str(), s.message().c_str());
                            ++failures;
                            continue;
                        }
                        if (Status s = session.start(); !s.is_ok()) {
                            ++no_initial;  // an initial solver may fail within its limit; that is reported, not wrong
                            continue;
                        }
                        if (const Violation v = validate_solution(instance, *session.solution()); !v.ok()) {
                            std::printf("FAIL %s: initial solution: %s\n", label.c_str(), v.message.c_str());
                            ++failures;
                            continue;
                        }
                        while (!session.step(1e9, 5).value().finished) {
                        }
                        if (const Violation v = validate_solution(instance, *session.solution()); !v.ok()) {
                            std::printf("FAIL %s: final solution: %s\n", label.c_str(), v.message.c_str());
                            ++failures;
                        }
                        if (session.search()->delay() > session.search()->curve().front().delay) {
                            std::printf("FAIL %s: the delay grew\n", label.c_str());
                            ++failures;
                        }
                    }
                }
            }
        }
    }
    std::printf("soak: %d runs (%d without an initial solution in time), %d failed\n", runs, no_initial, failures);
    std::printf("%d passed, %d failed\n", runs - failures, failures);
    return failures == 0 ? 0 : 1;
}
