#pragma once
/// @file ranked_strategy.hpp
/// What the learned strategies share (SVM-LNS, Neural-LNS): each iteration, propose candidate
/// neighborhoods with rule-based strategies, score them with a model, and offer the best of them
/// to the loop, best first, each replan capped, until one is accepted.

#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "lnslab/base/clock.hpp"
#include "lnslab/base/options.hpp"
#include "lnslab/learn/candidates.hpp"
#include "lnslab/neighborhood/strategy.hpp"
#include "neighborhood/random_walk_prob.hpp"  // kStartJoinsOption
#include "neighborhood/shortcut_walk.hpp"     // kWalkConflictsOption

namespace lnslab {

/// The options a ranked strategy declares and hands on to the base strategies that propose its
/// candidates: those of the walks, which --profile paper sets. Its other options (its model
/// among them) stay its own.
inline constexpr OptionSpec kCandidateWalkOptions[] = {kWalkConflictsOption, kStartJoinsOption};
static_assert(std::size(kCandidateWalkOptions) == 2, "the svm and nns rows declare both by index");

/// The values of kCandidateWalkOptions in `options` (a reader over a row that declares them),
/// for CandidateProposer::create.
OptionValues candidate_walk_values(const OptionReader& options);

/// How many of an iteration's candidates are offered and how long each replan may take.
struct RankedLimits {
    /// Candidates offered per iteration, best first (SVM-LNS: all of them; Neural-LNS: 1).
    int offered = std::numeric_limits<int>::max();
    /// Seconds per replan.
    double replan_cap = kCandidateReplanCap;
};

/// A strategy that offers model-ranked candidates. select() proposes them all and scores them;
/// next_candidate() offers the next best, within limits.offered. Base strategies are proposers
/// only: they do not observe outcomes (a learning base such as adaptive keeps its initial weights).
class RankedStrategy : public NeighborhoodStrategy {
public:
    /// Candidates from `proposer`; prediction timed on `clock` when given (kept by reference).
    RankedStrategy(CandidateProposer proposer, const Clock* clock, RankedLimits limits = {});

    bool select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) final;
    bool next_candidate(std::vector<int>& agents) final;
    /// The heuristic that proposed the neighborhood offered last.
    std::string_view last_choice() const final;
    double replan_time_cap() const final { return limits_.replan_cap; }
    double last_prediction_seconds() const final { return prediction_seconds_; }
    Status failure() const final { return failure_; }

    /// The candidates of the last select(), in proposal order (for tests).
    const CandidateSet& candidates() const { return candidates_; }

protected:
    /// Writes a score per candidate of `candidates` (higher: tried earlier) into `scores`, or says
    /// why it could not (then the strategy fails, see failure()); may draw from `rng`, the
    /// search's stream.
    virtual Status score(const SearchView& view, const CandidateSet& candidates, Rng& rng, std::span<double> scores) = 0;

    /// The agents of the candidate offered last (empty before the first offer of an iteration).
    std::span<const int> last_offered() const;

private:
    void offer(std::vector<int>& agents);

    CandidateProposer proposer_;
    const Clock* clock_;
    RankedLimits limits_;
    Status failure_ = Status::ok();  ///< the first score() that failed; select() then always fails
    CandidateSet candidates_;
    std::vector<double> scores_;
    std::vector<int> order_;
    int next_ = 0;  // position in order_ of the next candidate to offer
    double prediction_seconds_ = 0.0;
};

}  // namespace lnslab
