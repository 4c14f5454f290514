#pragma once
// The benchmark families; each registers one benchmark per scene (and per variant).

#include <vector>

#include "bench_scenes.hpp"

namespace lnslab::bench {

/// lns_iteration/<scene>/<replan solver>/<strategy>/<M>: one LNS iteration from the initial solution.
void register_iteration_benchmarks(const std::vector<LoadedScene>& scenes);
/// initial_solve/<scene>/<solver>: one initial solve with every registered initial solver.
void register_initial_benchmarks(const std::vector<LoadedScene>& scenes);
/// sipp/<scene>: replanning one agent's path with SIPP against all others.
void register_sipp_benchmarks(const std::vector<LoadedScene>& scenes);
/// select/<scene>/<strategy>/8: neighborhood selection alone; select/<scene>/contextual-bandit-only:
/// the contextual bandit's choice and update without the heuristic's selection.
void register_selection_benchmarks(const std::vector<LoadedScene>& scenes);
/// distance_table/<scene>: the BFS distance table of one agent; distance_rows_chunked/...: one
/// agent's A* row on a map too large for dense rows.
void register_distance_benchmarks(const std::vector<LoadedScene>& scenes);

}  // namespace lnslab::bench
