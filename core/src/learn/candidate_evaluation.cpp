#include "lnslab/learn/candidate_evaluation.hpp"

#include <algorithm>
#include <limits>

#include "replan/pbs_replanner.hpp"
#include "replan/prioritized_replanner.hpp"
#include "search/loaded_solution.hpp"

namespace lnslab {

namespace {

// No cost bound: a run plans every agent, however long its path (the reference plans in full
// and compares afterwards), so worse results are measured too.
constexpr std::int64_t kUnbounded = std::numeric_limits<std::int64_t>::max() / 4;

// The labelling replanner: PP, or PBS as PBS-LNS (and so Yan & Wu) run it, bounded by the run's
// deadline alone.
std::unique_ptr<Replanner> label_replanner(const Instance& instance, Rng& rng, LabelReplanner replanner,
                                           double run_time_cap) {
    if (replanner == LabelReplanner::kPbs) {
        return std::make_unique<PbsReplanner>(instance, PbsOptions{std::numeric_limits<int>::max(), run_time_cap, false});
    }
    return std::make_unique<PrioritizedReplanner>(instance, rng);
}

}  // namespace

Result<SearchState> SearchState::create(const Instance& instance, Solution solution) {
    if (static_cast<int>(solution.size()) != instance.agent_count()) {
        return Status::error("solution has " + std::to_string(solution.size()) + " paths for " +
                             std::to_string(instance.agent_count()) + " agents");
    }
    for (const Path& p : solution) {
        if (p.empty()) return Status::error("solution has an empty path");
    }
    return SearchState(instance, std::move(solution));
}

SearchState::SearchState(const Instance& instance, Solution solution)
    : instance_(&instance),
      solution_(std::move(solution)),
      table_(instance.grid().cell_count()),
      delays_(static_cast<std::size_t>(instance.agent_count())) {
    sum_of_costs_ = load_solution(instance, solution_, table_, delays_);
}

void SearchState::replace(std::span<const int> agents, std::span<const Path> paths) {
    for (const int a : agents) table_.remove(a, solution_[static_cast<std::size_t>(a)]);
    for (std::size_t k = 0; k < agents.size(); ++k) {
        const auto i = static_cast<std::size_t>(agents[k]);
        sum_of_costs_ += path_cost(paths[k]) - path_cost(solution_[i]);
        solution_[i] = paths[k];
        trim_trailing_waits(solution_[i]);
        delays_[i] = path_cost(solution_[i]) - instance_->shortest_cost(agents[k]);
        table_.insert(agents[k], solution_[i]);
    }
    ++version_;
}

CandidateEvaluator::CandidateEvaluator(const Instance& instance, int runs, double run_time_cap, const Clock& clock,
                                       Rng& rng, LabelReplanner replanner)
    : clock_(clock),
      runs_(replanner == LabelReplanner::kPbs ? 1 : runs),
      run_time_cap_(run_time_cap),
      planner_(label_replanner(instance, rng, replanner, run_time_cap)) {}

CandidateEvaluator::~CandidateEvaluator() = default;

void CandidateEvaluator::evaluate(SearchState& state, const CandidateSet& set, std::vector<double>& improvements) {
    const auto count = static_cast<std::size_t>(set.size());
    improvements.assign(count, 0.0);
    improving_.assign(count, 0);
    gains_.assign(count, 0.0);
    if (best_.size() < count) best_.resize(count);
    for (int k = 0; k < set.size(); ++k) {
        const std::span<const int> agents = set.agents(k);
        std::int64_t old_cost = 0;
        for (const int a : agents) {
            old_cost += path_cost(state.solution_[static_cast<std::size_t>(a)]);
            state.table_.remove(a, state.solution_[static_cast<std::size_t>(a)]);
        }
        if (scratch_.size() < agents.size()) scratch_.resize(agents.size());
        const std::span<Path> planned(scratch_.data(), agents.size());
        std::int64_t best_cost = old_cost;
        double total = 0.0;
        double gain = 0.0;
        for (int run = 0; run < runs_; ++run) {
            const Deadline deadline(clock_, run_time_cap_);
            if (!planner_->replan(agents, kUnbounded, state.table_, planned, &deadline)) continue;  // counts 0
            std::int64_t new_cost = 0;
            for (std::size_t j = 0; j < agents.size(); ++j) {
                new_cost += path_cost(planned[j]);
                state.table_.remove(agents[j], planned[j]);
            }
            total += static_cast<double>(old_cost - new_cost);
            gain += static_cast<double>(std::max<std::int64_t>(0, old_cost - new_cost));
            if (new_cost < best_cost) {
                best_cost = new_cost;
                best_[static_cast<std::size_t>(k)].assign(planned.begin(), planned.end());
                improving_[static_cast<std::size_t>(k)] = 1;
            }
        }
        for (const int a : agents) state.table_.insert(a, state.solution_[static_cast<std::size_t>(a)]);
        improvements[static_cast<std::size_t>(k)] = total / runs_;
        gains_[static_cast<std::size_t>(k)] = gain / runs_;
    }
}

void CandidateEvaluator::apply(SearchState& state, const CandidateSet& set, int k) const {
    state.replace(set.agents(k), best_[static_cast<std::size_t>(k)]);
}

}  // namespace lnslab
