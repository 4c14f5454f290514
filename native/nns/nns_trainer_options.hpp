#pragma once
/// @file nns_trainer_options.hpp
/// What a Neural-LNS training run is, without LibTorch, so `lnslab train nns` declares its
/// options (and their defaults, written here once) in builds without it too.

#include <cstdint>
#include <vector>

#include "lnslab/learn/nns_model.hpp"

namespace lnslab::native {

/// A training run's network shape and optimiser settings.
struct NnsTrainerOptions {
    /// Channels of the input embedding, then of each stage. Smaller than the reference's
    /// 16, 16, 32, 64, 128: on one CPU thread a forward pass over 100 candidates takes 57 ms on
    /// empty-32-32 against 0.6-1.2 s (bench/RESULTS.md, "Neural-LNS").
    std::vector<int> widths{4, 4, 8, 16, 32};
    int heads = kNnsHeads;
    int subset_layers = kNnsSubsetLayers;
    int batch = 16;  ///< states per step (the reference's)
    double learning_rate = 1e-3;
    std::uint64_t seed = 0;
};

}  // namespace lnslab::native
