#pragma once
/// @file candidate_evaluation.hpp
/// Training data for the learned strategies: a search state of its own (solution, path table,
/// delays) on which every candidate neighborhood is replanned several times and put back, so the
/// candidates of one state can be labelled by how much they improve it.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "lnslab/base/clock.hpp"
#include "lnslab/base/rng.hpp"
#include "lnslab/base/status.hpp"
#include "lnslab/learn/candidates.hpp"
#include "lnslab/neighborhood/strategy.hpp"
#include "lnslab/replan/replanner.hpp"
#include "lnslab/search/instance.hpp"
#include "lnslab/search/path.hpp"
#include "lnslab/search/path_table.hpp"

namespace lnslab {

/// A solution with its path table and delays, changed only by replace().
class SearchState {
public:
    /// The state of `solution` (one valid path per agent, trimmed here) on `instance` (kept by
    /// reference). Fails on a solution of the wrong size or with an empty path.
    static Result<SearchState> create(const Instance& instance, Solution solution);

    /// What strategies read of this state.
    SearchView view() const { return {*instance_, solution_, table_, delays_, version_}; }
    /// The current solution.
    const Solution& solution() const { return solution_; }
    /// The path table holding every current path.
    const PathTable& table() const { return table_; }
    /// Current sum of costs.
    std::int64_t sum_of_costs() const { return sum_of_costs_; }
    /// Current sum of delays.
    std::int64_t delay() const { return sum_of_costs_ - instance_->sum_of_distances(); }
    /// Replaces the path of agents[k] by paths[k] for every k (the result must be a valid solution).
    void replace(std::span<const int> agents, std::span<const Path> paths);

private:
    friend class CandidateEvaluator;
    SearchState(const Instance& instance, Solution solution);

    const Instance* instance_;
    Solution solution_;
    PathTable table_;
    std::vector<int> delays_;
    std::int64_t sum_of_costs_ = 0;
    std::uint64_t version_ = 0;
};

/// Which replan solver labels candidates.
enum class LabelReplanner {
    kPp,   ///< prioritized planning, `runs` times in fresh random orders (the reference's runPP)
    kPbs,  ///< PBS once, as PBS-LNS runs it (no node limit, no pruning): Ori-NNS's labels
};

/// Replans candidates to measure them. For each candidate: its paths are removed, then planned
/// with no cost bound, each run capped at `run_time_cap` seconds: by prioritized planning `runs`
/// times in a fresh random order, or by PBS once (it draws nothing, so `runs` does not apply). A
/// complete run improves the candidate by (old cost - new cost), which is negative when it is
/// worse; a failed run (no path, or out of time) counts 0. The candidate's improvement is the
/// mean over its runs. Every run is undone and the old paths put back, so the state is bit for
/// bit what it was.
class CandidateEvaluator {
public:
    /// An evaluator for `instance`, drawing priority orders from `rng` and reading `clock` (all
    /// kept by reference), labelling with `replanner`. `runs` >= 1.
    CandidateEvaluator(const Instance& instance, int runs, double run_time_cap, const Clock& clock, Rng& rng,
                       LabelReplanner replanner = LabelReplanner::kPp);
    ~CandidateEvaluator();

    /// Measures every candidate of `set` on `state`; improvements[k] is candidate k's (resized).
    void evaluate(SearchState& state, const CandidateSet& set, std::vector<double>& improvements);

    /// Per candidate of the last evaluate(): the mean over its runs of max(0, improvement), what one
    /// replan gains when only an improvement is kept (strict acceptance, as LNS runs it).
    std::span<const double> gains() const { return gains_; }

    /// True when one of candidate k's runs in the last evaluate() lowered its cost; the paths of
    /// the best such run (lowest cost, the earliest on ties) are kept for apply().
    bool improving(int k) const { return improving_[static_cast<std::size_t>(k)] != 0; }
    /// Replaces candidate k's paths in `state` by those of its best run. Only for an improving(k)
    /// candidate of the last evaluate(), on the same, unchanged state.
    void apply(SearchState& state, const CandidateSet& set, int k) const;

private:
    const Clock& clock_;
    int runs_;
    double run_time_cap_;
    std::unique_ptr<Replanner> planner_;
    std::vector<Path> scratch_;
    std::vector<std::vector<Path>> best_;  // per candidate: the best run's paths
    std::vector<char> improving_;
    std::vector<double> gains_;
};

}  // namespace lnslab
