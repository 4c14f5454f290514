#pragma once
/// @file ranked_strategy.hpp
/// What the learned strategies share (SVM-LNS, and Neural-LNS later): each iteration, propose
/// candidate neighborhoods with rule-based strategies, score them with a model, and offer them to
/// the loop best first, each replan capped at the paper's 0.6 s, until one is accepted.

#include <span>
#include <string_view>
#include <vector>

#include "lnslab/base/clock.hpp"
#include "lnslab/learn/candidates.hpp"
#include "lnslab/neighborhood/strategy.hpp"

namespace lnslab {

/// The seconds a ranked candidate's replan may take (the published code's cap).
inline constexpr double kCandidateReplanCap = 0.6;

/// A strategy that offers model-ranked candidates. select() proposes them all and scores them;
/// next_candidate() offers the next best. Base strategies are proposers only: they do not observe
/// outcomes (a learning base such as adaptive keeps its initial weights).
class RankedStrategy : public NeighborhoodStrategy {
public:
    /// Candidates from `proposer`; prediction timed on `clock` when given (kept by reference).
    RankedStrategy(CandidateProposer proposer, const Clock* clock);

    bool select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) final;
    bool next_candidate(std::vector<int>& agents) final;
    /// The heuristic that proposed the neighborhood offered last.
    std::string_view last_choice() const final;
    double replan_time_cap() const final { return kCandidateReplanCap; }
    double last_prediction_seconds() const final { return prediction_seconds_; }

    /// The candidates of the last select(), in proposal order (for tests).
    const CandidateSet& candidates() const { return candidates_; }

protected:
    /// Writes a score per candidate of `candidates` (higher: tried earlier) into `scores`.
    virtual void score(const SearchView& view, const CandidateSet& candidates, std::span<double> scores) = 0;

private:
    void offer(std::vector<int>& agents);

    CandidateProposer proposer_;
    const Clock* clock_;
    CandidateSet candidates_;
    std::vector<double> scores_;
    std::vector<int> order_;
    int next_ = 0;  // position in order_ of the next candidate to offer
    double prediction_seconds_ = 0.0;
};

}  // namespace lnslab
