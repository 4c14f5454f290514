#pragma once
/// @file adaptive.hpp
/// Adaptive LNS (Li et al. 2021, after Ropke & Pisinger 2006): roulette-wheel selection among
/// RandomWalk, Intersection and Random, with weights that follow each arm's recent gains.

#include <array>
#include <memory>

#include "lnslab/neighborhood/strategy.hpp"

namespace lnslab {

/// The Adaptive heuristic. Weights start at 1. After an arm's neighborhood is replanned:
/// w <- r * gain / |neighborhood| + (1 - r) * w if the sum of costs fell by `gain` > 0, else
/// w <- (1 - d) * w. A selection that finds no neighborhood leaves the weights alone.
class AdaptiveStrategy final : public NeighborhoodStrategy {
public:
    /// Number of arms.
    static constexpr int kArms = 3;

    AdaptiveStrategy(const Instance& instance, double reaction, double decay);

    bool select(const SearchView& view, int size, Rng& rng, std::vector<int>& agents) override;
    std::string_view last_choice() const override;
    void observe(std::int64_t improvement, int neighborhood_size) override;

    /// Current arm weights, in the order random-walk, intersection, random.
    const std::array<double, kArms>& weights() const { return weights_; }
    /// The arm chosen by the last select().
    int last_arm() const { return chosen_; }

private:
    std::array<std::unique_ptr<NeighborhoodStrategy>, kArms> arms_;
    std::array<double, kArms> weights_{1.0, 1.0, 1.0};
    double reaction_;
    double decay_;
    int chosen_ = 0;
};

}  // namespace lnslab
