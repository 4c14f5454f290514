#include "lnslab/lns/session.hpp"

#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"

#include "lnslab/io/paths_format.hpp"
#include "lnslab/check/validator.hpp"
#include "io/text_lines.hpp"

namespace lnslab {
namespace {

// Random streams derived from the session seed: the initial solver and the LNS draw from
// separate streams, so either can be replayed alone.
constexpr std::uint64_t kInitialStream = 0;
constexpr std::uint64_t kLnsStream = 1;

}  // namespace

Status Session::load(std::string_view map_text, std::string_view scenario_text, int agents) {
    Result<Instance> loaded = load_instance(map_text, scenario_text, agents);
    if (!loaded.is_ok()) return loaded.status();
    load(std::move(loaded).value());
    return Status::ok();
}

void Session::load(Instance instance) {
    lns_.reset();
    checked_strategy_.reset();
    initial_.reset();
    initial_stats_ = InitialSolveStats{};
    instance_ = std::move(instance);
}

Status Session::configure(const SessionConfig& config) {
    if (Status s = check_session_config(config); !s.is_ok()) return s;
    // The strategy's options (e.g. a learned strategy's model, which must fit the map) are
    // checked against the loaded instance now, before an initial solver runs for nothing; the
    // strategy is kept for the next start (a model is loaded once).
    std::unique_ptr<NeighborhoodStrategy> checked;
    if (instance_) {
        Result<std::unique_ptr<NeighborhoodStrategy>> strategy =
            make_strategy(config.lns.strategy, *instance_, config.lns.options, clocks_.core, config.lns.neural_runtime);
        if (!strategy.is_ok()) return strategy.status();
        checked = std::move(strategy).value();
    }
    checked_strategy_ = std::move(checked);
    config_ = config;
    return Status::ok();
}

Status Session::start() {
    if (!instance_) return Status::error("no instance loaded");
    lns_.reset();
    initial_.reset();
    Rng rng(Rng::derive_seed(config_.seed, kInitialStream));
    Solution solution;
    const Status solved = solve_initial(config_.initial_solver, *instance_, rng, Deadline(*clocks_.core, config_.initial_time_limit),
                                        solution, initial_stats_, config_.lns.options);
    if (!solved.is_ok()) return solved;
    return start_from(std::move(solution));
}

Status Session::start_from_paths_text(std::string_view paths_text) {
    if (!instance_) return Status::error("no instance loaded");
    Result<Solution> parsed = parse_paths(paths_text, instance_->grid());
    if (!parsed.is_ok()) return parsed.status();
    const Violation v = validate_solution(*instance_, parsed.value());
    if (!v.ok()) return Status::error("not a valid solution: " + v.message);
    return start_from(std::move(parsed).value());
}

Status Session::start_from(Solution initial) {
    if (!instance_) return Status::error("no instance loaded");
    LnsOptions options = config_.lns;
    options.seed = Rng::derive_seed(config_.seed, kLnsStream);
    // A strategy serves one search: the one configure() built, then new ones.
    Result<std::unique_ptr<Lns>> created = Lns::create(*instance_, initial, options, clocks_, std::move(checked_strategy_));
    if (!created.is_ok()) return created.status();
    initial_ = std::move(initial);
    lns_ = std::move(created).value();
    return Status::ok();
}

Result<StepReport> Session::step(double budget_seconds, std::int64_t max_iterations) {
    if (!lns_) return Status::error("the search has not been started");
    StepReport report;
    const std::int64_t delay_before = lns_->delay();
    const std::int64_t accepted_before = lns_->accepted_iterations();
    const Deadline deadline(*clocks_.wall, budget_seconds);
    while ((max_iterations < 0 || report.iterations_done < max_iterations) && lns_->iterate()) {
        ++report.iterations_done;
        if (deadline.expired()) break;
    }
    report.iterations = lns_->iterations();
    report.sum_of_costs = lns_->sum_of_costs();
    report.delay = lns_->delay();
    report.core_time = lns_->core_time();
    report.wall_time = lns_->wall_time();
    report.improved = report.delay < delay_before;
    report.paths_changed = lns_->accepted_iterations() > accepted_before;
    report.finished = lns_->finished();
    return report;
}

Status check_session_config(const SessionConfig& config) {
    if (find_initial_solver(config.initial_solver) == nullptr) {
        return Status::error("unknown initial solver '" + text::printable_excerpt(config.initial_solver) + "'");
    }
    if (!(config.initial_time_limit > 0.0)) return Status::error("initial time limit must be positive");
    return check_lns_options(config.lns);
}

const Solution* Session::solution() const {
    if (lns_) return &lns_->solution();
    return initial_ ? &*initial_ : nullptr;
}

}  // namespace lnslab
