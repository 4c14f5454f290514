#include "lnslab/lns/lns.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/replan/replanner_registry.hpp"
#include "base/name_table.hpp"
#include "io/text_lines.hpp"
#include "search/loaded_solution.hpp"

namespace lnslab {

namespace {

constexpr std::pair<StopReason, std::string_view> kStopReasons[] = {
    {StopReason::kRunning, "running"},
    {StopReason::kTimeLimit, "time limit"},
    {StopReason::kIterationLimit, "iteration limit"},
    {StopReason::kOptimal, "optimal"},
    {StopReason::kStrategyFailed, "strategy failed"},
};
constexpr std::pair<Acceptance, std::string_view> kAcceptances[] = {
    {Acceptance::kStrict, "strict"},
    {Acceptance::kNonWorsening, "non-worsening"},
};
constexpr std::pair<BudgetClock, std::string_view> kBudgetClocks[] = {
    {BudgetClock::kCore, "core"},
    {BudgetClock::kWall, "wall"},
};

}  // namespace

std::string_view stop_reason_name(StopReason reason) { return name_in<StopReason>(kStopReasons, reason); }

std::string_view acceptance_name(Acceptance acceptance) { return name_in<Acceptance>(kAcceptances, acceptance); }
std::optional<Acceptance> parse_acceptance(std::string_view name) { return kind_named<Acceptance>(kAcceptances, name); }
std::vector<std::string_view> acceptance_names() { return names_in<Acceptance>(kAcceptances); }


std::string_view budget_clock_name(BudgetClock clock) { return name_in<BudgetClock>(kBudgetClocks, clock); }
std::optional<BudgetClock> parse_budget_clock(std::string_view name) { return kind_named<BudgetClock>(kBudgetClocks, name); }
std::vector<std::string_view> budget_clock_names() { return names_in<BudgetClock>(kBudgetClocks); }

Status check_lns_options(const LnsOptions& options) {
    if (find_strategy(options.strategy) == nullptr) return Status::error("unknown strategy '" + text::printable_excerpt(options.strategy) + "'");
    if (find_replanner(options.replanner) == nullptr) {
        return Status::error("unknown replan solver '" + text::printable_excerpt(options.replanner) + "'");
    }
    if (options.neighborhood_size < 1) {
        return Status::error("neighborhood size must be at least 1, got " + std::to_string(options.neighborhood_size));
    }
    if (!(options.time_limit >= 0.0)) return Status::error("time limit must be >= 0");
    return Status::ok();
}

Result<std::unique_ptr<Lns>> Lns::create(const Instance& instance, Solution initial, const LnsOptions& options,
                                         RunClocks clocks, std::unique_ptr<NeighborhoodStrategy> strategy) {
    if (Status s = check_lns_options(options); !s.is_ok()) return s;
    if (static_cast<int>(initial.size()) != instance.agent_count()) {
        return Status::error("initial solution has " + std::to_string(initial.size()) + " paths for " +
                             std::to_string(instance.agent_count()) + " agents");
    }
    for (const Path& p : initial) {
        if (p.empty()) return Status::error("initial solution has an empty path");
    }
    std::unique_ptr<Lns> lns(new Lns(instance, std::move(initial), options, clocks));
    if (!strategy) {
        Result<std::unique_ptr<NeighborhoodStrategy>> made =
            make_strategy(options.strategy, instance, options.options, clocks.core, options.neural_runtime);
        if (!made.is_ok()) return made.status();
        strategy = std::move(made).value();
    }
    Result<std::unique_ptr<Replanner>> replanner = make_replanner(options.replanner, instance, lns->rng_, options.options);
    if (!replanner.is_ok()) return replanner.status();
    lns->strategy_ = std::move(strategy);
    lns->replanner_ = std::move(replanner).value();
    return lns;
}

Lns::Lns(const Instance& instance, Solution initial, const LnsOptions& options, RunClocks clocks)
    : instance_(instance),
      core_clock_(*clocks.core),
      wall_clock_(*clocks.wall),
      options_(options),
      rng_(options.seed),
      table_(instance.grid().cell_count()),
      solution_(std::move(initial)),
      delays_(static_cast<std::size_t>(instance.agent_count())) {
    sum_of_costs_ = load_solution(instance, solution_, table_, delays_);
    last_.old_sum_of_costs = last_.new_sum_of_costs = sum_of_costs_;
    wall_start_ = wall_clock_.now_seconds();
    curve_.push_back({0.0, 0.0, 0, delay()});
}

StopReason Lns::stop_reason() const {
    if (!strategy_failure_.is_ok()) return StopReason::kStrategyFailed;
    if (delay() == 0) return StopReason::kOptimal;
    if (options_.max_iterations >= 0 && last_.index >= options_.max_iterations) return StopReason::kIterationLimit;
    if (budget_used() >= options_.time_limit) return StopReason::kTimeLimit;
    return StopReason::kRunning;
}

bool Lns::iterate() {
    if (finished()) return false;
    const double began = core_clock_.now_seconds();
    // Replanning may not outlast the time budget: pass the rest of it as a deadline.
    const double remaining = options_.time_limit - budget_used();
    const Deadline deadline(budget_clock(), remaining);

    IterationRecord record;
    record.index = last_.index + 1;
    record.old_sum_of_costs = sum_of_costs_;
    bool selected;
    const bool all_agents = options_.neighborhood_size >= instance_.agent_count();
    if (all_agents) {
        neighborhood_.resize(static_cast<std::size_t>(instance_.agent_count()));
        std::iota(neighborhood_.begin(), neighborhood_.end(), 0);
        selected = true;
        record.strategy = "all agents";
    } else {
        const SearchView view{instance_, solution_, table_, delays_, version_};
        selected = strategy_->select(view, options_.neighborhood_size, rng_, neighborhood_);
        record.strategy = strategy_->last_choice();
    }
    const double chosen = core_clock_.now_seconds();
    if (!all_agents) record.prediction_us = strategy_->last_prediction_seconds() * 1e6;

    if (selected && !neighborhood_.empty()) {
        // A ranked strategy offers its next candidate while the loop rejects them, each replan
        // within its cap; rule-based strategies offer one neighborhood.
        const double cap = all_agents ? std::numeric_limits<double>::infinity() : strategy_->replan_time_cap();
        for (;;) {
            const bool accepted =
                std::isinf(cap) ? replan_neighborhood(deadline, !all_agents, record)
                                : replan_neighborhood(Deadline(budget_clock(), std::min(cap, deadline.remaining())), true, record);
            if (accepted || all_agents || deadline.expired() || !strategy_->next_candidate(neighborhood_)) break;
        }
        if (!all_agents) record.strategy = strategy_->last_choice();
    } else {
        neighborhood_.clear();
        ++failed_selections_;
        if (!all_agents) strategy_failure_ = strategy_->failure();
    }
    const double ended = core_clock_.now_seconds();

    core_time_ += ended - began;
    selection_time_ += chosen - began;
    prediction_time_ += record.prediction_us * 1e-6;
    neighborhoods_tried_ += record.tries;
    record.core_time = core_time_;
    // One clock for both: reuse the reading (a test's stepping clock moves at every read).
    record.wall_time = &wall_clock_ == &core_clock_ ? ended - wall_start_ : wall_time();
    record.new_sum_of_costs = sum_of_costs_;
    record.selection_us = (chosen - began) * 1e6;
    record.replan_us = (ended - chosen) * 1e6;
    if (record.accepted) ++accepted_;
    if (record.new_sum_of_costs < record.old_sum_of_costs) {
        curve_.push_back({record.core_time, record.wall_time, record.index, delay()});
    }
    last_ = record;
    return true;
}

// Replans the current neighborhood against everyone else within `deadline`, keeps the result
// if the acceptance rule allows, tells the strategy if `observed`, and returns whether it was kept.
bool Lns::replan_neighborhood(const Deadline& deadline, bool observed, IterationRecord& record) {
    std::int64_t old_cost = 0;
    for (const int a : neighborhood_) {
        old_cost += path_cost(solution_[static_cast<std::size_t>(a)]);
        table_.remove(a, solution_[static_cast<std::size_t>(a)]);
    }
    if (new_paths_.size() < neighborhood_.size()) new_paths_.resize(neighborhood_.size());
    const std::int64_t limit = options_.acceptance == Acceptance::kStrict ? old_cost - 1 : old_cost;
    const std::int64_t expansions_before = replanner_->planner_stats().expansions;
    const bool replanned = replanner_->replan(
        neighborhood_, limit, table_, std::span<Path>(new_paths_.data(), neighborhood_.size()), &deadline);
    const std::int64_t cost_before = sum_of_costs_;
    if (replanned) {
        commit(old_cost);
        record.accepted = true;
    } else {
        for (const int a : neighborhood_) table_.insert(a, solution_[static_cast<std::size_t>(a)]);
    }
    const std::int64_t expansions = replanner_->planner_stats().expansions - expansions_before;
    record.planner_expansions += expansions;
    record.neighborhood_size = static_cast<int>(neighborhood_.size());
    ++record.tries;
    if (observed) {
        strategy_->observe({cost_before - sum_of_costs_, static_cast<int>(neighborhood_.size()), expansions});
    }
    return replanned;
}

void Lns::commit(std::int64_t old_cost) {
    std::int64_t new_cost = 0;
    for (std::size_t k = 0; k < neighborhood_.size(); ++k) {
        const int a = neighborhood_[k];
        std::swap(solution_[static_cast<std::size_t>(a)], new_paths_[k]);
        const int cost = path_cost(solution_[static_cast<std::size_t>(a)]);
        new_cost += cost;
        delays_[static_cast<std::size_t>(a)] = cost - instance_.shortest_cost(a);
    }
    sum_of_costs_ += new_cost - old_cost;
    ++version_;
}

void Lns::restore_paths(std::span<const int> agents, const Solution& source) {
    for (const int a : agents) table_.remove(a, solution_[static_cast<std::size_t>(a)]);
    for (const int a : agents) {
        const auto i = static_cast<std::size_t>(a);
        sum_of_costs_ += path_cost(source[i]) - path_cost(solution_[i]);
        solution_[i] = source[i];
        delays_[i] = path_cost(solution_[i]) - instance_.shortest_cost(a);
        table_.insert(a, solution_[i]);
    }
    ++version_;
}

double Lns::area_under_curve() const {
    const bool wall = options_.budget_clock == BudgetClock::kWall;
    const double spent = wall ? last_.wall_time : core_time_;
    const double horizon = stop_reason() == StopReason::kTimeLimit ? options_.time_limit : spent;
    return lnslab::area_under_curve(curve_, horizon, wall ? CurveTime::kWall : CurveTime::kCore);
}

}  // namespace lnslab
