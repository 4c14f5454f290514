#pragma once
/// @file neural_runtime.hpp
/// The seam between the portable core and a neural network library: Neural-LNS asks a runtime,
/// given by the front end, to load a model and score candidates. The native command line gives
/// one backed by LibTorch; the WebAssembly build has none, so `nns` is native-only there.

#include <memory>
#include <span>

#include "lnslab/base/status.hpp"
#include "lnslab/learn/candidates.hpp"
#include "lnslab/learn/nns_input.hpp"
#include "lnslab/learn/nns_model.hpp"
#include "lnslab/search/instance.hpp"

namespace lnslab {

/// A loaded network.
class NeuralScorer {
public:
    virtual ~NeuralScorer() = default;
    /// Writes a score per candidate of `candidates` (higher: predicted to improve more) for the
    /// state `input` into `scores` (as long as the candidates), or says why it could not (the
    /// library failed); the search then stops with that message.
    virtual Status score(const NnsInput& input, const CandidateSet& candidates, std::span<double> scores) = 0;
};

/// Loads networks.
class NeuralRuntime {
public:
    virtual ~NeuralRuntime() = default;
    /// The network `model` describes, for states of `instance`, or why it cannot be loaded
    /// (weights missing or unreadable, shapes that do not match the description).
    virtual Result<std::unique_ptr<NeuralScorer>> load(const NnsModel& model, const Instance& instance) const = 0;
};

}  // namespace lnslab
