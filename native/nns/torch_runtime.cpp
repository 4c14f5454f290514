#include "nns/torch_runtime.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "nns/heap_reuse.hpp"

namespace lnslab {

namespace {

constexpr std::int64_t kWeightsVersion = 1;
constexpr const char* kDescriptionKey = "lnslab_nns";

/// The first line of an exception's message (LibTorch's errors carry a backtrace after it).
std::string one_line(const std::exception& error) {
    const auto* torch_error = dynamic_cast<const c10::Error*>(&error);
    std::string text = torch_error != nullptr ? torch_error->what_without_backtrace() : error.what();
    const auto end = text.find('\n');
    return end == std::string::npos ? text : text.substr(0, end);
}

/// [version, rows, cols, steps, heads, subset layers, widths...] of a network.
std::vector<std::int64_t> description(const NnsNetworkOptions& options) {
    std::vector<std::int64_t> values{kWeightsVersion, options.dims.rows, options.dims.cols, options.dims.steps,
                                     options.heads, options.subset_layers};
    values.insert(values.end(), options.widths.begin(), options.widths.end());
    return values;
}

std::string describe(const std::vector<std::int64_t>& values) {
    if (values.size() < 7 || values[0] != kWeightsVersion) {
        return "a network of another format";
    }
    std::ostringstream text;
    text << values[1] << " x " << values[2] << " cells x " << values[3] << " steps, widths ";
    for (std::size_t i = 6; i < values.size(); ++i) {
        text << (i > 6 ? "," : "") << values[i];
    }
    text << ", " << values[4] << " heads, " << values[5] << " subset layers";
    return text.str();
}

/// Shapes of every parameter and buffer by dotted name.
std::map<std::string, std::vector<std::int64_t>> shapes(const torch::nn::Module& module) {
    std::map<std::string, std::vector<std::int64_t>> out;
    for (const auto& item : module.named_parameters()) {
        out[item.key()] = item.value().sizes().vec();
    }
    for (const auto& item : module.named_buffers()) {
        out[item.key()] = item.value().sizes().vec();
    }
    return out;
}

class TorchScorer final : public NeuralScorer {
public:
    explicit TorchScorer(NnsNetwork network) : network_(std::move(network)) {}

    Status score(const NnsInput& input, const CandidateSet& candidates, std::span<double> scores) override {
        if (candidates.empty()) {
            return Status::ok();
        }
        try {
            torch::NoGradGuard no_grad;
            const auto out = network_->forward(make_batch(input, candidates)).contiguous();
            const auto values = out.accessor<float, 2>();
            const std::size_t count = std::min(scores.size(), static_cast<std::size_t>(candidates.size()));
            for (std::size_t k = 0; k < count; ++k) {
                // A NaN (diverged weights) would break the ordering of the scores.
                const double v = values[0][static_cast<std::int64_t>(k)];
                scores[k] = std::isfinite(v) ? v : -std::numeric_limits<double>::infinity();
            }
            return Status::ok();
        } catch (const std::exception& error) {
            return Status::error(one_line(error));
        }
    }

private:
    NnsNetwork network_;
};

}  // namespace

NnsNetworkOptions nns_network_options(const NnsModel& model, const Instance& instance) {
    NnsNetworkOptions options;
    options.dims = nns_dims(instance.grid(), model.pooling);
    options.widths = model.widths;
    options.heads = model.heads;
    options.subset_layers = model.subset_layers;
    return options;
}

Status save_nns_weights(NnsNetwork& network, const std::string& path) {
    try {
        torch::serialize::OutputArchive archive;
        network->save(archive);
        archive.write(kDescriptionKey, torch::tensor(description(network->options()), torch::kLong));
        archive.save_to(path);
        return Status::ok();
    } catch (const std::exception& error) {
        return Status::error("cannot write the weights file " + path + ": " + one_line(error));
    }
}

Status load_nns_weights(NnsNetwork& network, const std::string& path) {
    std::error_code ignored;
    if (!std::filesystem::is_regular_file(path, ignored)) {
        return Status::error("weights file " + path + " not found");
    }
    try {
        torch::serialize::InputArchive archive;
        archive.load_from(path);
        torch::Tensor stored;
        if (!archive.try_read(kDescriptionKey, stored)) {
            return Status::error("weights file " + path + " is not an lnslab NNS weights file (no " +
                                 kDescriptionKey + ")");
        }
        const auto wanted = description(network->options());
        const auto contiguous = stored.to(torch::kLong).contiguous();
        const std::vector<std::int64_t> found(contiguous.data_ptr<std::int64_t>(),
                                              contiguous.data_ptr<std::int64_t>() + contiguous.numel());
        if (found != wanted) {
            return Status::error("weights file " + path + " holds " + describe(found) + "; the model describes " +
                                 describe(wanted));
        }
        const auto expected = shapes(*network);
        network->load(archive);
        // Module::load replaces tensors whole; a damaged file could bring other shapes.
        if (shapes(*network) != expected) {
            return Status::error("weights file " + path + " has tensors of other shapes than its description");
        }
        return Status::ok();
    } catch (const std::exception& error) {
        return Status::error("cannot read the weights file " + path + ": " + one_line(error));
    }
}

TorchRuntime::TorchRuntime(std::string folder, int threads) : folder_(std::move(folder)) {
    torch::set_num_threads(std::max(1, threads));
    keep_freed_memory_for_reuse();
}

Result<std::unique_ptr<NeuralScorer>> TorchRuntime::load(const NnsModel& model, const Instance& instance) const {
    if (model.weights_file.empty()) {
        return Status::error("the model names no weights_file");
    }
    const std::string path = (std::filesystem::path(folder_) / model.weights_file).string();
    try {
        NnsNetwork network(nns_network_options(model, instance));
        if (Status status = load_nns_weights(network, path); !status.is_ok()) {
            return status;
        }
        network->eval();
        return std::unique_ptr<NeuralScorer>(std::make_unique<TorchScorer>(std::move(network)));
    } catch (const std::exception& error) {
        return Status::error("cannot build the network of the model: " + one_line(error));
    }
}

}  // namespace lnslab
