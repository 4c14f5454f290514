// One initial solve per registered initial solver and scene, within the default 10 s, as
// `lnslab solve --seed 0 --init <solver> --time-limit 0` runs it (through a Session, so the same
// random stream and the same solution): how long a solver takes to its first solution and how good
// that solution is. Each run builds the instance anew, so lazily filled distance rows are paid for
// every time, as in `solve` (a copy of the instance would share them).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/lns/session.hpp"
#include "registrations.hpp"
#include "steady_clock.hpp"

namespace lnslab::bench {
namespace {

void initial_solve(benchmark::State& state, const LoadedScene* scene, std::string_view solver) {
    if (scene->instance.agent_count() == 0) {
        state.SkipWithError(scene->error.c_str());
        return;
    }
    native::SteadyClock clock;
    const std::vector<Agent> agents(scene->instance.agents().begin(), scene->instance.agents().end());
    SessionConfig config;
    config.initial_solver = std::string(solver);
    config.initial_time_limit = 10.0;
    std::int64_t solved = 0;
    std::int64_t runs = 0;
    double delay = 0.0;
    std::string failure;
    for (auto _ : state) {
        state.PauseTiming();
        Session session(clock);
        session.load(Instance::create(scene->instance.grid(), agents).value());
        Status status = session.configure(config);
        state.ResumeTiming();
        if (status.is_ok()) status = session.start();
        ++runs;
        if (status.is_ok()) {
            ++solved;
            delay += static_cast<double>(total_delay(*session.instance(), *session.initial_solution()));
        } else {
            failure = status.message();
        }
    }
    if (solved == 0) {
        state.SkipWithError(failure.c_str());
        return;
    }
    state.counters["solved_share"] = static_cast<double>(solved) / static_cast<double>(runs);
    state.counters["delay"] = delay / static_cast<double>(solved);
}

}  // namespace

void register_initial_benchmarks(const std::vector<LoadedScene>& scenes) {
    for (const LoadedScene& scene : scenes) {
        for (const InitialSolverEntry& solver : initial_solver_registry()) {
            const std::string name = "initial_solve/" + scene.label + "/" + std::string(solver.name);
            benchmark::RegisterBenchmark(name.c_str(), initial_solve, &scene, solver.name)->Unit(benchmark::kMillisecond);
        }
    }
}

}  // namespace lnslab::bench
