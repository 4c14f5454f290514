// The LibTorch plugin's entry point (torch_plugin.hpp): the only symbol liblnslab_torch_plugin.so exports.

#include "nns/nns_train_run.hpp"
#include "nns/torch_runtime.hpp"
#include "torch_plugin.hpp"

namespace lnslab::native {
namespace {

std::unique_ptr<NeuralRuntime> make_torch_runtime(const std::string& folder, int threads) {
    return std::make_unique<TorchRuntime>(folder, threads);
}

constexpr TorchPlugin kPlugin{kTorchPluginLayout, make_torch_runtime, run_train_nns_with_torch};

}  // namespace
}  // namespace lnslab::native

extern "C" __attribute__((visibility("default"))) const lnslab::native::TorchPlugin* lnslab_torch_plugin() {
    return &lnslab::native::kPlugin;
}
