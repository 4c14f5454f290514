// lnslab-bench: registers every benchmark for every available scene, then runs Google Benchmark.

#include <benchmark/benchmark.h>

#include <cstdio>

#include "bench_scenes.hpp"
#include "registrations.hpp"

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    const auto& scenes = lnslab::bench::loaded_scenes();
    for (const auto& scene : scenes) {
        if (!scene.error.empty()) std::fprintf(stderr, "lnslab-bench: %s: %s\n", scene.label.c_str(), scene.error.c_str());
    }
    lnslab::bench::register_iteration_benchmarks(scenes);
    lnslab::bench::register_initial_benchmarks(scenes);
    lnslab::bench::register_sipp_benchmarks(scenes);
    lnslab::bench::register_selection_benchmarks(scenes);
    lnslab::bench::register_distance_benchmarks(scenes);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
