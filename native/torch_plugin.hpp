#pragma once
/// @file torch_plugin.hpp
/// LibTorch is in a plugin, liblnslab_torch_plugin.so, that the command line loads only when a command
/// needs it (`solve --strategy nns|ori-nns`, `collect --model`, `train nns`). Linking LibTorch into
/// `lnslab` itself cost every run about 0.7 s of start-up (its operator registry and the 280
/// shared libraries Debian's build pulls in), including the many short runs an evaluation starts.

#include <memory>
#include <string>

#include "lnslab/base/status.hpp"
#include "lnslab/learn/neural_runtime.hpp"
#include "lnslab/learn/nns_model.hpp"
#include "lnslab/search/instance.hpp"
#include "nns_train_command.hpp"

namespace lnslab::native {

/// What the plugin provides, returned by its entry point kTorchPluginEntry.
struct TorchPlugin {
    /// kTorchPluginLayout of the plugin's build.
    std::size_t layout;
    /// The LibTorch runtime (nns/torch_runtime.hpp): weights files found in `folder`, LibTorch on
    /// `threads` threads.
    std::unique_ptr<NeuralRuntime> (*make_runtime)(const std::string& folder, int threads);
    /// Runs `lnslab train nns`; returns the process exit code.
    int (*train_nns)(const TrainNnsOptions& options);
};

/// A fingerprint of the types that cross between lnslab and the plugin (each holds its own copy
/// of the core), so that a plugin of another build is refused rather than misread.
inline constexpr std::size_t kTorchPluginLayout =
    ((sizeof(Instance) * 1009 + sizeof(NnsModel)) * 1009 + sizeof(TrainNnsOptions)) * 1009 + sizeof(TorchPlugin);

/// Name of the plugin's entry point: extern "C" const TorchPlugin* lnslab_torch_plugin().
inline constexpr const char* kTorchPluginEntry = "lnslab_torch_plugin";

/// The plugin, loaded on the first call from beside the running executable, else from the build
/// tree; or why it cannot be (a build without LibTorch, no plugin file, the loader's message).
Result<const TorchPlugin*> torch_plugin();

/// The plugin's runtime on one thread (LNS is single-threaded), finding weights beside the model
/// sidecar at `model_path` (in "." when the path has no folder); or why LibTorch cannot be loaded.
Result<std::unique_ptr<NeuralRuntime>> torch_runtime_for(const std::string& model_path);

}  // namespace lnslab::native
