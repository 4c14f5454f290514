#pragma once
// A contextual bandit's prior: the evidence each (heuristic, size) pair gathered in earlier runs
// on the same map, as JSON text. `lnslab solve --save-learned` writes it at the end of a run;
// the strategy's "model" option reads it back (README, "The contextual bandit").

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lnslab/base/status.hpp"
#include "lnslab/learn/map_identity.hpp"

namespace lnslab {

/// Features of the contextual bandit's context vector, the first always 1: the size of a prior's
/// arrays.
inline constexpr int kContextFeatures = 3;

/// What one pair learned: its ridge regression's data without the ridge.
struct ContextualArmPrior {
    std::string name;                 ///< e.g. "random-walk-prob/8"
    double pulls = 0.0;               ///< weight of its evidence, in (discounted) pulls: evidence[0]
    /// Its running average of work over that of all iterations, at the end of the run that saved
    /// it (0: never tried). Both averages are of recent iterations, so a pair pulled seldom late
    /// in that run carries a stale figure.
    double relative_work = 0.0;
    std::array<double, kContextFeatures * kContextFeatures> evidence{};  ///< sum of w x x^T
    std::array<double, kContextFeatures> gain{};                         ///< sum of w g x
    /// Sum of w g^2, for the noise estimate; absent from priors saved before it was kept.
    std::optional<double> gain_squares;
};

/// The evidence of every pair, and the map it was gathered on.
struct ContextualPrior {
    MapIdentity map;
    std::vector<ContextualArmPrior> arms;
};

/// Reads a prior written by write_contextual_prior(); fails naming the first problem, including
/// evidence no run can have gathered (see ContextualArmPrior) and a pair listed twice.
Result<ContextualPrior> parse_contextual_prior(std::string_view text);

/// `prior` as JSON text, numbers exact.
std::string write_contextual_prior(const ContextualPrior& prior);

}  // namespace lnslab
