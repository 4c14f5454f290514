#pragma once
/// @file contextual.hpp
/// A contextual bandit over (destroy heuristic, neighborhood size) pairs: linear Thompson sampling
/// chooses the pair by the rate of gain per unit of work that its discounted ridge regression
/// predicts from a small context of the current search. No published MAPF-LNS code has one; the paper names it
/// the most promising next step. Why this design and what each feature means: README, "The
/// contextual bandit".

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "lnslab/neighborhood/strategy_registry.hpp"
#include "neighborhood/contextual_prior.hpp"
#include "neighborhood/random_walk_prob.hpp"
#include "neighborhood/top_delayed.hpp"

namespace lnslab {

/// The contextual strategy (`--strategy contextual`).
class ContextualStrategy final : public NeighborhoodStrategy {
public:
    /// Context features: bias, remaining delay share, delayed-agent share.
    static constexpr int kFeatures = kContextFeatures;
    /// Its options: contextual-heuristics, contextual-sizes, contextual-exploration,
    /// contextual-memory, its prior (model, contextual-prior-weight), contextual-noise,
    /// contextual-forgetting, and those of its walks and of TACKLE's start agents.
    static constexpr std::string_view kHeuristicNames[] = {"random-walk", "random-walk-prob", "intersection", "random",
                                                            "tackle"};
    static constexpr std::string_view kNoiseNames[] = {"fixed", "estimated"};
    static constexpr std::string_view kForgettingNames[] = {"pull", "improvement"};
    static constexpr OptionSpec kOptions[] = {
        {"contextual-heuristics", OptionType::kChoiceList, "random-walk,random-walk-prob,tackle",
         "Contextual: the destroy heuristics paired with each size", 0.0, 0.0, false, false, kHeuristicNames},
        {"contextual-sizes", OptionType::kIntegerList, "8,16,32",
         "Contextual: the neighborhood sizes paired with each heuristic", 2.0, 1e6},
        {"contextual-exploration", OptionType::kReal, "0.1",
         "Contextual: the gain's noise scale v, or its prior with contextual-noise estimated (0 with fixed: greedy)",
         0.0, 100.0},
        {"contextual-memory", OptionType::kReal, "0.99",
         "Contextual: weight a pair's past evidence keeps each time it fades (contextual-forgetting; 1: never forget)",
         0.0, 1.0},
        kModelOptionSpec,  // optional here: a prior
        {"contextual-prior-weight", OptionType::kReal, "100",
         "Contextual: the most pulls of evidence a pair's prior counts for (0: the prior is checked, not used)", 0.0, 1e15},
        {"contextual-noise", OptionType::kChoice, "estimated",
         "Contextual: the gain's noise scale: estimated per pair from its residuals (contextual-exploration its prior) "
         "or fixed (contextual-exploration)",
         0.0, 0.0, false, false, kNoiseNames},
        {"contextual-forgetting", OptionType::kChoice, "pull",
         "Contextual: a pair's evidence fades at every pull (pull) or only at its pulls after the sum of costs fell, "
         "its predicted gain then floored at 0 (improvement)",
         0.0, 0.0, false, false, kForgettingNames},
        kWalkConflictsOption,
        kStartJoinsOption,
        kTopKOption,
    };

    explicit ContextualStrategy(const StrategyContext& context);

    /// Makes the strategy and starts its pairs from the prior in its model option, if any; fails
    /// for a malformed prior, one of another map, or one naming a pair it does not have.
    static Result<std::unique_ptr<NeighborhoodStrategy>> make(const StrategyContext& context);

    /// Chooses the pair whose rate drawn from its posterior at the current context is highest and
    /// lets its heuristic select; `size` is ignored. A selection that finds nothing counts as a
    /// gain of 0 at once.
    bool select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) override;
    /// The chosen pair's heuristic as named in contextual-heuristics (e.g. "tackle").
    std::string_view last_choice() const override;
    void observe(const NeighborhoodOutcome& outcome) override;
    /// One arm per pair, named like "random-walk-prob/16".
    ArmReport arms() const override { return {names_, choices_, arm_}; }
    /// Every pair's evidence so far, as a prior for later runs on this map.
    std::string learned_state() const override;

    /// The bandit's own work of one iteration, without the heuristic (for tests and the benchmark
    /// of its overhead): builds the context of `view` and returns the chosen arm.
    int choose_arm(const SearchView& view, Rng& rng);
    /// The bandit's update of the arm chosen last: `gain` already normalised (about 1 for a
    /// typical improvement, 0 for none) and the iteration's `work` (0: leave the arm's average).
    /// Only observe() counts improvements, which contextual-forgetting improvement fades after.
    void learn(double gain, double work = 0.0);
    /// The heuristic of the pairs `index` * (number of sizes) onwards (for tests).
    const NeighborhoodStrategy& heuristic(int index) const { return *heuristics_[static_cast<std::size_t>(index)]; }
    /// The noise scale v that pair `arm`'s draws use now (for tests).
    double noise_scale(int arm) const { return models_[static_cast<std::size_t>(arm)].noise; }
    /// The context of the last choice (for tests).
    const std::array<double, kFeatures>& last_context() const { return context_; }

private:
    using Vector = std::array<double, kFeatures>;
    using Matrix = std::array<double, kFeatures * kFeatures>;

    // A discounted ridge regression of one pair's gain on the context: A = sum of w x x^T plus the
    // ridge, b = sum of w g x, the Cholesky factor of A and theta = A^-1 b (refreshed when it
    // learns), and the arm's average work.
    struct ArmModel {
        Matrix a{};
        Vector b{};
        Matrix cholesky{};  // lower triangle
        Vector theta{};
        double work = 0.0;  // running average of its iterations' work (0: not tried yet)
        double prior_relative_work = 0.0;  // its work over the average, from a prior (0: none)
        double gain_squares = 0.0;  // sum of w g^2, for the noise estimate
        double noise = 0.0;         // v, the scale of its draws' noise
        std::int64_t seen_improvements = 0;  // the strategy's improvement count at its last pull

        ArmModel();
        // A draw of the arm's gain per unit of work at context `x`, relative to `mean_work`; the
        // fit's mean gain floored at 0 first if `floor_at_zero`.
        double sample_rate(const Vector& x, double mean_work, bool floor_at_zero, Rng& rng) const;
        // Sets `noise` to `exploration`, or to the noise estimated from the residuals with it as
        // the prior's scale; called whenever the evidence changes, so a choice only reads it.
        void refresh_noise(double exploration, bool estimated);
        // Adds the evidence (x, gain, work); old evidence keeps weight `memory`.
        void learn(const Vector& x, double gain, double work, double memory);
        void refresh();
        // Replaces the evidence by `prior`'s, scaled down to at most `weight` pulls; a prior
        // without gain squares counts as of noise scale `prior_noise`.
        void start_from(const ContextualArmPrior& prior, double weight, double prior_noise);
        // b . theta: the part of the sum of w g^2 that the regression explains.
        double fitted_squares() const;
        // The evidence as a prior, the work relative to `mean_work`.
        ContextualArmPrior as_prior(std::string name, double mean_work) const;
    };

    void refresh_delay_features(const SearchView& view);

    MapIdentity map_;  // the map its evidence is of
    std::vector<std::unique_ptr<NeighborhoodStrategy>> heuristics_;
    std::vector<std::string_view> heuristic_names_;  // their registry names
    std::vector<int> sizes_;
    double exploration_;
    bool estimated_noise_;
    double memory_;
    bool fade_after_improvement_only_;
    std::vector<ArmModel> models_;  // one per (heuristic, size), heuristic-major
    std::vector<std::string> names_;
    std::vector<std::int64_t> choices_;
    int arm_ = -1;
    Vector context_{};
    // Search state the context reads, refreshed when the solution changes.
    std::uint64_t seen_version_ = ~std::uint64_t{0};
    double initial_delay_ = -1.0;
    double delay_ = 0.0;
    double delayed_share_ = 1.0;
    std::int64_t path_steps_ = 0;   // of the chosen agents: part of the work of their replan
    double mean_work_ = 0.0;        // average work of an iteration, any arm
    double gain_scale_ = 0.0;       // average positive relative gain, for normalisation
    std::int64_t improvements_ = 0;  // iterations that lowered the sum of costs
};

}  // namespace lnslab
