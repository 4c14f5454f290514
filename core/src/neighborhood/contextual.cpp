#include "neighborhood/contextual.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "base/distributions.hpp"

namespace lnslab {
namespace {

constexpr int kF = ContextualStrategy::kFeatures;
constexpr double kRidge = 1.0;              // lambda: the prior's weight on theta = 0
constexpr double kAverageWeight = 0.01;     // weight of the newest value in the running averages
constexpr double kArmWorkWeight = 0.1;      // the same for a pair's own work, which changes less

constexpr std::size_t at(int row, int column) { return static_cast<std::size_t>(row * kF + column); }

}  // namespace

ContextualStrategy::ArmModel::ArmModel() {
    for (int i = 0; i < kF; ++i) a[at(i, i)] = kRidge;
    refresh();
}

void ContextualStrategy::ArmModel::refresh() {
    // Cholesky factor L of A (positive definite: the ridge keeps it so), then theta = A^-1 b.
    for (int i = 0; i < kF; ++i) {
        for (int j = 0; j <= i; ++j) {
            double sum = a[at(i, j)];
            for (int k = 0; k < j; ++k) sum -= cholesky[at(i, k)] * cholesky[at(j, k)];
            cholesky[at(i, j)] = i == j ? std::sqrt(std::max(sum, 1e-12)) : sum / cholesky[at(j, j)];
        }
    }
    Vector y{};
    for (int i = 0; i < kF; ++i) {
        double sum = b[static_cast<std::size_t>(i)];
        for (int k = 0; k < i; ++k) sum -= cholesky[at(i, k)] * y[static_cast<std::size_t>(k)];
        y[static_cast<std::size_t>(i)] = sum / cholesky[at(i, i)];
    }
    for (int i = kF - 1; i >= 0; --i) {
        double sum = y[static_cast<std::size_t>(i)];
        for (int k = i + 1; k < kF; ++k) sum -= cholesky[at(k, i)] * theta[static_cast<std::size_t>(k)];
        theta[static_cast<std::size_t>(i)] = sum / cholesky[at(i, i)];
    }
}

double ContextualStrategy::ArmModel::sample_rate(const Vector& x, double mean_work, bool floor_at_zero, Rng& rng) const {
    // Linear Thompson sampling draws theta ~ N(theta_hat, v^2 A^-1); with one model per arm,
    // theta . x is then N(theta_hat . x, v^2 x^T A^-1 x), so one normal draw per arm suffices.
    double mean = 0.0;
    double width = 0.0;  // x^T A^-1 x = |L^-1 x|^2
    Vector z{};
    for (int i = 0; i < kF; ++i) {
        mean += theta[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
        double sum = x[static_cast<std::size_t>(i)];
        for (int k = 0; k < i; ++k) sum -= cholesky[at(i, k)] * z[static_cast<std::size_t>(k)];
        z[static_cast<std::size_t>(i)] = sum / cholesky[at(i, i)];
        width += z[static_cast<std::size_t>(i)] * z[static_cast<std::size_t>(i)];
    }
    // Gain per unit of work: an arm not tried yet counts as costly as its prior says, else as the average.
    const double relative_work = work > 0.0 && mean_work > 0.0 ? work / mean_work
                                 : prior_relative_work > 0.0  ? prior_relative_work
                                                              : 1.0;
    // A gain is never negative. Evidence kept from early in the search (forgetting per
    // improvement) makes a linear fit predict one late, at delay shares not seen yet, which would
    // rank a pair that still pays below one that never did. Forgetting per pull drops that
    // evidence in time and keeps its validated runs unchanged, so it has no floor.
    if (floor_at_zero) mean = std::max(mean, 0.0);
    return (mean + noise * std::sqrt(width) * sample_normal(rng)) / relative_work;
}

void ContextualStrategy::ArmModel::refresh_noise(double exploration, bool estimated) {
    if (!estimated) {
        noise = exploration;
        return;
    }
    // The posterior mean of the noise variance under a normal-inverse-gamma prior with a0 = 2,
    // b0 = exploration^2 (whose mean is exploration^2): the residual sum of squares,
    // sum w g^2 - b . theta, over the pulls' weight, shrunk towards exploration^2 by two pulls.
    const double residual = std::max(0.0, gain_squares - fitted_squares());
    const double weight = a[at(0, 0)] - kRidge;
    noise = std::sqrt((2.0 * exploration * exploration + residual) / (2.0 + weight));
}

void ContextualStrategy::ArmModel::learn(const Vector& x, double gain, double new_work, double memory) {
    if (new_work > 0.0) work = work == 0.0 ? new_work : (1.0 - kArmWorkWeight) * work + kArmWorkWeight * new_work;
    // Discounted: old evidence keeps weight `memory`, the prior keeps its mass.
    for (int i = 0; i < kF; ++i) {
        for (int j = 0; j < kF; ++j) {
            a[at(i, j)] = memory * a[at(i, j)] + x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(j)];
        }
        a[at(i, i)] += (1.0 - memory) * kRidge;
        b[static_cast<std::size_t>(i)] = memory * b[static_cast<std::size_t>(i)] + gain * x[static_cast<std::size_t>(i)];
    }
    gain_squares = memory * gain_squares + gain * gain;
    refresh();
}

void ContextualStrategy::ArmModel::start_from(const ContextualArmPrior& prior, double weight, double prior_noise) {
    const double scale = prior.pulls > weight ? weight / prior.pulls : 1.0;
    for (int i = 0; i < kF; ++i) {
        for (int j = 0; j < kF; ++j) a[at(i, j)] = scale * prior.evidence[at(i, j)] + (i == j ? kRidge : 0.0);
        b[static_cast<std::size_t>(i)] = scale * prior.gain[static_cast<std::size_t>(i)];
    }
    prior_relative_work = prior.relative_work;
    refresh();
    // A prior saved before gain squares were kept: its residuals count as of the fixed noise.
    gain_squares = prior.gain_squares ? scale * *prior.gain_squares
                                      : fitted_squares() + scale * prior.pulls * prior_noise * prior_noise;
}

double ContextualStrategy::ArmModel::fitted_squares() const {
    double sum = 0.0;
    for (int i = 0; i < kF; ++i) sum += b[static_cast<std::size_t>(i)] * theta[static_cast<std::size_t>(i)];
    return sum;
}

ContextualArmPrior ContextualStrategy::ArmModel::as_prior(std::string name, double mean_work) const {
    ContextualArmPrior prior;
    prior.name = std::move(name);
    prior.pulls = a[at(0, 0)] - kRidge;  // the bias feature is 1, so this entry sums the pulls' weights
    prior.relative_work = work > 0.0 && mean_work > 0.0 ? work / mean_work : prior_relative_work;
    for (int i = 0; i < kF; ++i) {
        for (int j = 0; j < kF; ++j) prior.evidence[at(i, j)] = a[at(i, j)] - (i == j ? kRidge : 0.0);
        prior.gain[static_cast<std::size_t>(i)] = b[static_cast<std::size_t>(i)];
    }
    prior.gain_squares = gain_squares;
    return prior;
}

ContextualStrategy::ContextualStrategy(const StrategyContext& context)
    : map_(MapIdentity::of(context.instance.grid(), "")),
      sizes_(context.options.integers("contextual-sizes")),
      exploration_(context.options.real("contextual-exploration")),
      estimated_noise_(context.options.text("contextual-noise") == "estimated"),
      memory_(context.options.real("contextual-memory")),
      fade_after_improvement_only_(context.options.text("contextual-forgetting") == "improvement") {
    for (const std::string_view name : context.options.names("contextual-heuristics")) {
        // Every choice of the option is a registry row, made from the options declared above.
        const StrategyEntry& entry = *find_strategy(name);
        Result<std::unique_ptr<NeighborhoodStrategy>> made = entry.make(context);
        assert(made.is_ok());
        heuristics_.push_back(std::move(made).value());
        heuristic_names_.push_back(entry.name);
        for (const int size : sizes_) names_.push_back(std::string(entry.name) + "/" + std::to_string(size));
    }
    models_.resize(names_.size());
    for (ArmModel& model : models_) model.refresh_noise(exploration_, estimated_noise_);
    choices_.assign(names_.size(), 0);
}

Result<std::unique_ptr<NeighborhoodStrategy>> ContextualStrategy::make(const StrategyContext& context) {
    auto strategy = std::make_unique<ContextualStrategy>(context);
    const std::string_view text = context.options.text(kModelOption);
    if (text.empty()) return std::unique_ptr<NeighborhoodStrategy>(std::move(strategy));
    Result<ContextualPrior> prior = parse_contextual_prior(text);
    if (!prior.is_ok()) return Status::error("model: " + prior.message());
    if (Status s = check_map_identity(prior.value().map, context.instance.grid()); !s.is_ok()) {
        return Status::error("model: " + s.message());
    }
    const double weight = context.options.real("contextual-prior-weight");
    for (const ContextualArmPrior& arm : prior.value().arms) {
        const auto found = std::find(strategy->names_.begin(), strategy->names_.end(), arm.name);
        if (found == strategy->names_.end()) {
            return Status::error("model: the prior's pair '" + arm.name +
                                 "' is not one of this run's (contextual-heuristics x contextual-sizes)");
        }
        // A weight of 0 checks the prior but leaves the pairs as without one.
        if (weight > 0.0) {
            ArmModel& model = strategy->models_[static_cast<std::size_t>(found - strategy->names_.begin())];
            model.start_from(arm, weight, strategy->exploration_);
            model.refresh_noise(strategy->exploration_, strategy->estimated_noise_);
        }
    }
    return std::unique_ptr<NeighborhoodStrategy>(std::move(strategy));
}

std::string ContextualStrategy::learned_state() const {
    ContextualPrior prior;
    prior.map = map_;
    for (std::size_t i = 0; i < models_.size(); ++i) prior.arms.push_back(models_[i].as_prior(names_[i], mean_work_));
    return write_contextual_prior(prior);
}

void ContextualStrategy::refresh_delay_features(const SearchView& view) {
    if (view.version == seen_version_) return;
    seen_version_ = view.version;
    std::int64_t total = 0;
    int delayed = 0;
    for (const int d : view.delays) {
        total += d;
        delayed += d > 0;
    }
    if (initial_delay_ < 0.0) initial_delay_ = static_cast<double>(std::max<std::int64_t>(total, 1));
    delay_ = static_cast<double>(total);
    delayed_share_ = view.delays.empty() ? 0.0 : static_cast<double>(delayed) / static_cast<double>(view.delays.size());
}

int ContextualStrategy::choose_arm(const SearchView& view, Rng& rng) {
    refresh_delay_features(view);
    context_ = {1.0, delay_ / initial_delay_, delayed_share_};
    double best = -1e300;
    for (int arm = 0; arm < static_cast<int>(models_.size()); ++arm) {
        const double rate = models_[static_cast<std::size_t>(arm)].sample_rate(context_, mean_work_, fade_after_improvement_only_, rng);
        if (rate > best) {  // the first maximum wins
            best = rate;
            arm_ = arm;
        }
    }
    ++choices_[static_cast<std::size_t>(arm_)];
    return arm_;
}

bool ContextualStrategy::select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) {
    (void)size;
    choose_arm(view, rng);
    const std::size_t sizes = sizes_.size();
    NeighborhoodStrategy& heuristic = *heuristics_[static_cast<std::size_t>(arm_) / sizes];
    if (!heuristic.select(view, sizes_[static_cast<std::size_t>(arm_) % sizes], rng, agents)) {
        learn(0.0);
        return false;
    }
    path_steps_ = 0;
    for (const int agent : agents) path_steps_ += static_cast<std::int64_t>(view.solution[static_cast<std::size_t>(agent)].size());
    return true;
}

std::string_view ContextualStrategy::last_choice() const {
    // The option's name: TACKLE's own last_choice() names the walk it ends in.
    return heuristic_names_[arm_ < 0 ? 0 : static_cast<std::size_t>(arm_) / sizes_.size()];
}

void ContextualStrategy::observe(const NeighborhoodOutcome& outcome) {
    heuristics_[static_cast<std::size_t>(arm_) / sizes_.size()]->observe(outcome);  // TACKLE learns too
    // Work: single-agent search expansions plus the path steps removed and reinserted, which
    // together explain over 90% of an iteration's time on the benchmark maps and, unlike a
    // clock, are the same on every run.
    const double work = static_cast<double>(outcome.planner_expansions + path_steps_ + 1);
    if (outcome.improvement <= 0) {
        learn(0.0, work);
        return;
    }
    // The share of the delay left that the neighborhood removed: the same move is worth the same
    // early and late in the search.
    const double gain = static_cast<double>(outcome.improvement) / std::max(1.0, delay_);
    gain_scale_ = gain_scale_ == 0.0 ? gain : (1.0 - kAverageWeight) * gain_scale_ + kAverageWeight * gain;
    learn(gain / gain_scale_, work);
    ++improvements_;
}

void ContextualStrategy::learn(double gain, double work) {
    if (work > 0.0) mean_work_ = mean_work_ == 0.0 ? work : (1.0 - kAverageWeight) * mean_work_ + kAverageWeight * work;
    ArmModel& model = models_[static_cast<std::size_t>(arm_)];
    // Late in a search successes are rare, and evidence that faded at every pull would hold too
    // few of them to tell the pairs apart; while the sum of costs stays as it was, nothing is stale.
    const bool fade = !fade_after_improvement_only_ || model.seen_improvements != improvements_;
    model.seen_improvements = improvements_;
    model.learn(context_, gain, work, fade ? memory_ : 1.0);
    model.refresh_noise(exploration_, estimated_noise_);
}

}  // namespace lnslab
