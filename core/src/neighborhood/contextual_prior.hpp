#pragma once
// A contextual bandit's prior: the evidence each (heuristic, size) pair gathered in earlier runs
// on the same map, as JSON text. `lnslab solve --save-learned` writes it at the end of a run;
// the strategy's "model" option reads it back (README, "The contextual bandit").

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "lnslab/base/status.hpp"
#include "lnslab/learn/map_identity.hpp"

namespace lnslab {

/// Features of the contextual bandit's context vector.
inline constexpr int kContextFeatures = 3;

/// What one pair learned: its ridge regression's data without the ridge.
struct ContextualArmPrior {
    std::string name;                 ///< e.g. "random-walk-prob/8"
    double pulls = 0.0;               ///< weight of its evidence, in (discounted) pulls
    double relative_work = 0.0;       ///< its average work over an average iteration's (0: never tried)
    std::array<double, kContextFeatures * kContextFeatures> evidence{};  ///< sum of w x x^T
    std::array<double, kContextFeatures> gain{};                         ///< sum of w g x
};

/// The evidence of every pair, and the map it was gathered on.
struct ContextualPrior {
    MapIdentity map;
    std::vector<ContextualArmPrior> arms;
};

/// Reads a prior written by write_contextual_prior(); fails naming the first problem.
Result<ContextualPrior> parse_contextual_prior(std::string_view text);

/// `prior` as JSON text, numbers exact.
std::string write_contextual_prior(const ContextualPrior& prior);

}  // namespace lnslab
