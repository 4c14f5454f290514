#include "torch_plugin.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>
#include <vector>

namespace lnslab::native {
namespace {

#ifdef LNSLAB_TORCH_PLUGIN_PATH
// Where the plugin is looked for: beside the executable (a copied or installed lnslab with its
// plugin), then where the build put it.
std::vector<std::filesystem::path> plugin_candidates() {
    std::vector<std::filesystem::path> out;
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    const std::filesystem::path built = LNSLAB_TORCH_PLUGIN_PATH;
    if (!error) out.push_back(self.parent_path() / built.filename());
    out.push_back(built);
    return out;
}

Result<const TorchPlugin*> load_plugin() {
    std::string why;
    for (const std::filesystem::path& path : plugin_candidates()) {
        std::error_code unreadable;  // a path that cannot be checked counts as absent
        if (!std::filesystem::exists(path, unreadable)) continue;
        void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (library == nullptr) {
            why = dlerror();
            continue;
        }
        using Entry = const TorchPlugin* (*)();
        const auto entry = reinterpret_cast<Entry>(dlsym(library, kTorchPluginEntry));
        if (entry == nullptr) {
            why = path.string() + " is not lnslab's LibTorch plugin: it has no " + kTorchPluginEntry;
            continue;
        }
        if (entry()->layout != kTorchPluginLayout) {
            why = path.string() + " is the LibTorch plugin of another build of lnslab";
            continue;
        }
        return entry();
    }
    if (!why.empty()) return Status::error("cannot load LibTorch: " + why);
    return Status::error("LibTorch's plugin " + std::filesystem::path(LNSLAB_TORCH_PLUGIN_PATH).filename().string() +
                         " is neither beside lnslab nor in " + std::filesystem::path(LNSLAB_TORCH_PLUGIN_PATH).parent_path().string());
}
#else
Result<const TorchPlugin*> load_plugin() {
    return Status::error("this lnslab was built without LibTorch (LNSLAB_TORCH=OFF)");
}
#endif

}  // namespace

Result<const TorchPlugin*> torch_plugin() {
    static const Result<const TorchPlugin*> loaded = load_plugin();  // dlopen once per process
    return loaded;
}

Result<std::unique_ptr<NeuralRuntime>> torch_runtime_for(const std::string& model_path) {
    const Result<const TorchPlugin*> plugin = torch_plugin();
    if (!plugin.is_ok()) return plugin.status();
    const std::string folder = std::filesystem::path(model_path).parent_path().string();
    return plugin.value()->make_runtime(folder.empty() ? "." : folder, 1);
}

}  // namespace lnslab::native
