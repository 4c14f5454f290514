#pragma once
/// @file joint_optimal.hpp
/// A brute-force reference for tests: the least sum of costs of a tiny instance by Dijkstra over
/// joint configurations, sharing no code with the solvers.

#include <cstdint>

#include "lnslab/search/instance.hpp"

namespace lnslab::testing {

/// The optimal sum of costs (stay-at-goal semantics, no vertex or swap collisions) of `instance`,
/// or -1 when it has no solution. Only for a handful of agents on a small grid: the search holds
/// every configuration times every set of finished agents.
std::int64_t joint_optimal_sum_of_costs(const Instance& instance);

}  // namespace lnslab::testing
