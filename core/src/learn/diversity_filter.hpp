#pragma once
/// @file diversity_filter.hpp
/// Neural-LNS's diversity mask (the reference's update_state_based_on_nns_prediction): agents
/// count how often a neighborhood holding them was accepted; a candidate's count is the sum of
/// its agents'; candidates whose count exceeds (at-most) or reaches (below) the count of a
/// uniformly drawn candidate are masked, so the search does not keep replanning the same agents.

#include <cstdint>
#include <span>
#include <vector>

#include "lnslab/base/rng.hpp"
#include "lnslab/learn/candidates.hpp"
#include "lnslab/learn/nns_model.hpp"

namespace lnslab {

/// Per-agent acceptance counts and the mask they give.
class DiversityFilter {
public:
    /// Counts of 0 for `agents` agents, masking in `mode`.
    DiversityFilter(int agents, NnsDiversity mode);

    /// Sets the score of every masked candidate of `candidates` to -infinity. The threshold is the
    /// count of candidate rng.below(size); in `below` mode every candidate may be masked (the
    /// loop then takes the first, as the reference's argmax does). One draw from `rng`; in `none`
    /// mode nothing is masked and nothing drawn.
    void apply(const CandidateSet& candidates, Rng& rng, std::span<double> scores);

    /// Adds 1 to the count of each of `agents` (an accepted neighborhood's).
    void accept(std::span<const int> agents);

    /// The count of each agent.
    std::span<const std::int64_t> counts() const { return counts_; }

private:
    NnsDiversity mode_;
    std::vector<std::int64_t> counts_;
    std::vector<std::int64_t> sums_;  // per candidate, reused
};

}  // namespace lnslab
