#pragma once
/// @file torch_runtime.hpp
/// The LibTorch NeuralRuntime of the native command line, and the weights files it reads.
///
/// A weights file is LibTorch's own archive (torch::serialize::OutputArchive): the network's
/// parameters and buffers as torch::nn::Module::save() writes them (nested per layer), plus one
/// int64 tensor "lnslab_nns" = [format version, rows, cols, steps, heads, subset layers,
/// widths...] describing the network, so that a file is checked against its sidecar before any
/// weight is read (the number of heads does not show in the weights' shapes).

#include <memory>
#include <string>

#include "lnslab/base/status.hpp"
#include "lnslab/learn/neural_runtime.hpp"
#include "nns/nns_network.hpp"

namespace lnslab {

/// The options of the network `model` describes, for `instance`'s map (dropout as trained: 0.1).
NnsNetworkOptions nns_network_options(const NnsModel& model, const Instance& instance);

/// Writes `network`'s weights to `path`, or says why it could not.
Status save_nns_weights(NnsNetwork& network, const std::string& path);

/// Reads the weights at `path` into `network`, which must have been built with the options the
/// file was saved from; otherwise, or when the file is missing or not a weights file, says why
/// and leaves `network` unspecified. Does not change the train/eval mode.
Status load_nns_weights(NnsNetwork& network, const std::string& path);

/// Loads networks with LibTorch on the CPU.
class TorchRuntime final : public NeuralRuntime {
public:
    /// A runtime finding weights files in `folder` (the sidecar's), running LibTorch on `threads`
    /// threads (set process-wide here: LNS is single-threaded, so 1 by default), keeping freed
    /// memory for reuse from now on (heap_reuse.hpp).
    explicit TorchRuntime(std::string folder, int threads = 1);

    /// The network of `model` for `instance`'s pooled grid with the weights of its weights_file,
    /// in eval mode. Its score() runs under torch::NoGradGuard and never throws: should LibTorch
    /// fail, it returns LibTorch's message (the search stops with it); a non-finite output scores
    /// -infinity.
    Result<std::unique_ptr<NeuralScorer>> load(const NnsModel& model, const Instance& instance) const override;

private:
    std::string folder_;
};

}  // namespace lnslab
