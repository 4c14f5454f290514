#pragma once
// Training of the Neural-LNS network on collected data (nns_dataset.hpp), for `lnslab train
// nns` and the tests: batches of states whose candidate sets are padded to the largest, the
// pairwise hinge ranking loss, Adam; the validation measure (average rank of the predicted best);
// the best weights so far; checkpoints that a later run resumes from.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "lnslab/base/status.hpp"
#include "nns/nns_dataset.hpp"
#include "nns/nns_network.hpp"
#include "nns/nns_trainer_options.hpp"

namespace lnslab::native {

/// One training or validation state: a sample and the scene it belongs to (kept by reference).
struct NnsExample {
    const NnsSample* sample = nullptr;
    const NnsDatasetScene* scene = nullptr;
};

/// A batch of examples as tensors: the network's input, the labels [B, S] and which of the S
/// candidate slots are real ones [B, S] (states with fewer candidates are padded with empty
/// candidates, which the loss and the rank ignore).
struct NnsTrainingBatch {
    NnsBatch input;
    torch::Tensor labels;
    torch::Tensor valid;
};

/// `examples` (of a collection with `header`) as one batch.
NnsTrainingBatch make_training_batch(std::span<const NnsExample> examples, const NnsDatasetHeader& header);

/// Where a training run is, as checkpoints keep it.
struct NnsTrainProgress {
    std::int64_t step = 0;       ///< optimiser steps done
    std::int64_t best_step = 0;  ///< the step of the best weights (0: none measured yet)
    double best_rank = 0.0;      ///< their validation rank
    double seconds = 0.0;        ///< wall time of the steps done
    double cpu_seconds = 0.0;    ///< CPU time of the steps done
};

/// A network being trained with Adam, and the best weights seen.
class NnsTrainer {
public:
    /// A new network for `header`'s grid with `options`; LibTorch's generator seeded from
    /// options.seed.
    NnsTrainer(const NnsDatasetHeader& header, const NnsTrainerOptions& options);

    /// The examples of step `step` (0-based): consecutive stretches of per-epoch shuffles of
    /// `count` examples (a function of the seed and the step alone, so a resumed run continues
    /// the same sequence). Returns indices into the caller's examples.
    std::vector<int> batch_indices(std::int64_t step, int count) const;

    /// One optimiser step on `examples`; returns the loss.
    double step(std::span<const NnsExample> examples);

    /// The mean over `examples` of the competition rank, by label, of the candidate the network
    /// scores highest (the first on ties); 0 with no examples. Runs in eval mode without
    /// gradients and returns to training mode.
    double validation_rank(std::span<const NnsExample> examples);

    /// Keeps the current weights as the best.
    void keep_best();
    /// Writes the best weights kept (the current ones if none) as a weights file (torch_runtime.hpp).
    Status save_best_weights(const std::string& path);

    /// Writes a checkpoint: current and best weights, Adam's state, `progress`, LibTorch's generator.
    Status save_checkpoint(const std::string& path, const NnsTrainProgress& progress);
    /// Reads a checkpoint written by save_checkpoint() with the same options into this trainer.
    Result<NnsTrainProgress> load_checkpoint(const std::string& path);

    /// The network.
    NnsNetwork& network() { return network_; }

private:
    NnsDatasetHeader header_;
    NnsTrainerOptions options_;
    NnsNetwork network_;
    std::unique_ptr<torch::optim::Adam> optimizer_;
    std::vector<torch::Tensor> best_;  // clones of parameters then buffers; empty: none kept
};

}  // namespace lnslab::native
