#pragma once
/// @file candidates.hpp
/// Candidate neighborhoods for the learned strategies (SVM-LNS, Neural-LNS): from one search
/// state, rule-based strategies propose k distinct neighborhoods, which a model then ranks
/// (inference) or which are all replanned to label them (training, candidate_evaluation.hpp).

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lnslab/base/options.hpp"
#include "lnslab/base/rng.hpp"
#include "lnslab/base/status.hpp"
#include "lnslab/neighborhood/strategy.hpp"
#include "lnslab/search/instance.hpp"

namespace lnslab {

/// The seconds a candidate's replan may take, when a ranked strategy tries it and when one is
/// labelled (the published code's cap).
inline constexpr double kCandidateReplanCap = 0.6;

/// Where candidates come from: for each one a base strategy drawn uniformly from `strategies`
/// (no draw when there is one) and a size drawn uniformly from [min_size, max_size] (no draw
/// when they are equal).
struct CandidateSource {
    std::vector<std::string> strategies;  ///< rule-based strategy_registry() names
    int min_size = 8;
    int max_size = 8;
    int count = 20;  ///< candidates wanted per state (k)
};

/// Distinct neighborhoods in the order they were proposed, each sorted by agent id. Storage is
/// flat and reused, so refilling it allocates nothing once it has grown.
class CandidateSet {
public:
    /// Number of candidates.
    int size() const { return static_cast<int>(heuristics_.size()); }
    /// True when there is none.
    bool empty() const { return heuristics_.empty(); }
    /// The agents of candidate `k`, ascending.
    std::span<const int> agents(int k) const {
        const auto i = static_cast<std::size_t>(k);
        return {agents_.data() + offsets_[i], static_cast<std::size_t>(offsets_[i + 1] - offsets_[i])};
    }
    /// What proposed candidate `k` (the base strategy's last_choice(), e.g. "random-walk").
    std::string_view heuristic(int k) const { return heuristics_[static_cast<std::size_t>(k)]; }
    /// Removes every candidate.
    void clear();
    /// Adds `sorted_agents` (ascending, non-empty) unless an equal candidate is present; returns
    /// whether it was added.
    bool add(std::span<const int> sorted_agents, std::string_view heuristic);

private:
    std::vector<int> agents_;
    std::vector<int> offsets_{0};
    std::vector<std::string_view> heuristics_;
};

/// Proposes candidates with a CandidateSource's strategies.
class CandidateProposer {
public:
    /// A proposer for `instance` (kept by reference) whose strategies read their options from
    /// `base_options` (e.g. walk-conflicts; the rest default). Every base strategy sees all of
    /// them, so a caller passes none of its own (such as its model). Fails for an unknown or learned
    /// strategy, no strategy, sizes outside [1, 10^6] or min_size > max_size, or a count < 1.
    static Result<CandidateProposer> create(const Instance& instance, CandidateSource source,
                                            const OptionValues& base_options = {});

    /// Fills `out` (cleared first) with up to source().count distinct neighborhoods of the state
    /// `view`, calling the base strategies at most 3 * count times: failed selections and
    /// duplicates of an earlier candidate are dropped and cost a try. Draws from `rng` only.
    void propose(const SearchView& view, Rng& rng, CandidateSet& out);

    /// The source in force.
    const CandidateSource& source() const { return source_; }

private:
    CandidateProposer(CandidateSource source, std::vector<std::unique_ptr<NeighborhoodStrategy>> strategies);

    CandidateSource source_;
    std::vector<std::unique_ptr<NeighborhoodStrategy>> strategies_;
    std::vector<int> scratch_;
};

}  // namespace lnslab
