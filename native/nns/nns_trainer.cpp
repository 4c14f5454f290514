#include "nns/nns_trainer.hpp"

#include <algorithm>
#include <filesystem>
#include <numeric>

#include "lnslab/base/rng.hpp"
#include "lnslab/learn/ranking.hpp"
#include "nns/torch_runtime.hpp"

namespace lnslab::native {
namespace {

// Checkpoint members.
constexpr const char* kModelKey = "model";
constexpr const char* kBestKey = "best";
constexpr const char* kOptimizerKey = "optimizer";
constexpr const char* kCountersKey = "counters";  // int64 [step, best_step, best kept]
constexpr const char* kTimesKey = "times";        // float64 [best_rank, seconds, cpu_seconds]
constexpr const char* kGeneratorKey = "generator";

NnsNetworkOptions network_options(const NnsDatasetHeader& header, const NnsTrainerOptions& options) {
    NnsNetworkOptions o;
    o.dims = header.dims;
    o.widths = options.widths;
    o.heads = options.heads;
    o.subset_layers = options.subset_layers;
    return o;
}

// The parameters, then the buffers (batch norm statistics), in registration order.
std::vector<torch::Tensor> state_tensors(NnsNetwork& network) {
    std::vector<torch::Tensor> out = network->parameters();
    for (const torch::Tensor& b : network->buffers()) out.push_back(b);
    return out;
}

std::string one_line(const std::exception& error) {
    std::string text = error.what();
    text = text.substr(0, text.find('\n'));
    return text;
}

}  // namespace

NnsTrainingBatch make_training_batch(std::span<const NnsExample> examples, const NnsDatasetHeader& header) {
    const auto b = static_cast<std::int64_t>(examples.size());
    const std::int64_t n = header.agents;
    const std::int64_t t = header.dims.steps;
    const std::int64_t f = header.dims.cells();
    std::int64_t s = 1;
    std::int64_t p = 1;
    for (const NnsExample& e : examples) {
        s = std::max<std::int64_t>(s, e.sample->candidates());
        for (int k = 0; k < e.sample->candidates(); ++k) p = std::max<std::int64_t>(p, static_cast<std::int64_t>(e.sample->candidate(k).size()));
    }
    NnsTrainingBatch out;
    out.input.path_cells = torch::empty({b, n, t}, torch::kLong);
    out.input.shortest_cells = torch::empty({b, n, t}, torch::kLong);
    out.input.obstacles = torch::empty({b, f}, torch::kFloat);
    out.input.subsets = torch::full({b, s, p}, -1, torch::kLong);
    out.labels = torch::zeros({b, s}, torch::kFloat);
    out.valid = torch::zeros({b, s}, torch::kBool);
    auto* path = out.input.path_cells.data_ptr<std::int64_t>();
    auto* shortest = out.input.shortest_cells.data_ptr<std::int64_t>();
    auto* obstacles = out.input.obstacles.data_ptr<float>();
    auto* subsets = out.input.subsets.data_ptr<std::int64_t>();
    auto* labels = out.labels.data_ptr<float>();
    auto* valid = out.valid.data_ptr<bool>();
    for (std::int64_t i = 0; i < b; ++i) {
        const NnsSample& sample = *examples[static_cast<std::size_t>(i)].sample;
        const NnsDatasetScene& scene = *examples[static_cast<std::size_t>(i)].scene;
        std::copy(sample.path_cells.begin(), sample.path_cells.end(), path + i * n * t);
        std::copy(scene.shortest_cells.begin(), scene.shortest_cells.end(), shortest + i * n * t);
        std::copy(scene.obstacles.begin(), scene.obstacles.end(), obstacles + i * f);
        for (int k = 0; k < sample.candidates(); ++k) {
            const std::span<const std::uint16_t> agents = sample.candidate(k);
            std::copy(agents.begin(), agents.end(), subsets + (i * s + k) * p);
            labels[i * s + k] = sample.labels[static_cast<std::size_t>(k)];
            valid[i * s + k] = true;
        }
    }
    return out;
}

NnsTrainer::NnsTrainer(const NnsDatasetHeader& header, const NnsTrainerOptions& options)
    : header_(header), options_(options), network_(nullptr) {
    torch::manual_seed(options.seed);
    network_ = NnsNetwork(network_options(header, options));
    network_->train();
    optimizer_ = std::make_unique<torch::optim::Adam>(network_->parameters(), torch::optim::AdamOptions(options.learning_rate));
}

std::vector<int> NnsTrainer::batch_indices(std::int64_t step, int count) const {
    std::vector<int> out;
    std::vector<int> order;
    std::int64_t epoch = -1;
    for (std::int64_t position = step * options_.batch; position < (step + 1) * options_.batch; ++position) {
        if (position / count != epoch) {
            epoch = position / count;
            order.resize(static_cast<std::size_t>(count));
            std::iota(order.begin(), order.end(), 0);
            Rng rng(Rng::derive_seed(options_.seed, static_cast<std::uint64_t>(epoch)));
            rng.shuffle(std::span<int>(order));
        }
        out.push_back(order[static_cast<std::size_t>(position % count)]);
    }
    return out;
}

double NnsTrainer::step(std::span<const NnsExample> examples) {
    const NnsTrainingBatch batch = make_training_batch(examples, header_);
    optimizer_->zero_grad();
    const torch::Tensor scores = network_->forward(batch.input);
    const torch::Tensor loss = pairwise_hinge_loss(scores, batch.labels, batch.valid);
    loss.backward();
    optimizer_->step();
    return loss.item<double>();
}

double NnsTrainer::validation_rank(std::span<const NnsExample> examples) {
    if (examples.empty()) return 0.0;
    torch::NoGradGuard no_grad;
    network_->eval();
    double total = 0.0;
    std::vector<double> truth;
    for (std::size_t from = 0; from < examples.size(); from += static_cast<std::size_t>(options_.batch)) {
        const std::span<const NnsExample> part = examples.subspan(from, std::min(examples.size() - from, static_cast<std::size_t>(options_.batch)));
        const NnsTrainingBatch batch = make_training_batch(part, header_);
        const torch::Tensor scores = network_->forward(batch.input).to(torch::kDouble).contiguous();
        const auto* s = scores.data_ptr<double>();
        const std::int64_t width = scores.size(1);
        for (std::size_t i = 0; i < part.size(); ++i) {
            const NnsSample& sample = *part[i].sample;
            int best = 0;
            for (int k = 1; k < sample.candidates(); ++k) {
                if (s[static_cast<std::int64_t>(i) * width + k] > s[static_cast<std::int64_t>(i) * width + best]) best = k;
            }
            truth.assign(sample.labels.begin(), sample.labels.end());
            total += competition_rank(truth, best);
        }
    }
    network_->train();
    return total / static_cast<double>(examples.size());
}

void NnsTrainer::keep_best() {
    torch::NoGradGuard no_grad;
    best_.clear();
    for (const torch::Tensor& t : state_tensors(network_)) best_.push_back(t.detach().clone());
}

Status NnsTrainer::save_best_weights(const std::string& path) {
    if (best_.empty()) return save_nns_weights(network_, path);
    // Save the best, then put the current weights back (a later step continues from them).
    std::vector<torch::Tensor> current;
    {
        torch::NoGradGuard no_grad;
        std::vector<torch::Tensor> live = state_tensors(network_);
        for (std::size_t i = 0; i < live.size(); ++i) {
            current.push_back(live[i].detach().clone());
            live[i].copy_(best_[i]);
        }
    }
    Status saved = save_nns_weights(network_, path);
    torch::NoGradGuard no_grad;
    std::vector<torch::Tensor> live = state_tensors(network_);
    for (std::size_t i = 0; i < live.size(); ++i) live[i].copy_(current[i]);
    return saved;
}

Status NnsTrainer::save_checkpoint(const std::string& path, const NnsTrainProgress& progress) {
    try {
        torch::serialize::OutputArchive archive;
        torch::serialize::OutputArchive model;
        network_->save(model);
        archive.write(kModelKey, model);
        torch::serialize::OutputArchive best;
        for (std::size_t i = 0; i < best_.size(); ++i) best.write(std::to_string(i), best_[i]);
        archive.write(kBestKey, best);
        torch::serialize::OutputArchive optimizer;
        optimizer_->save(optimizer);
        archive.write(kOptimizerKey, optimizer);
        archive.write(kCountersKey, torch::tensor(std::vector<std::int64_t>{progress.step, progress.best_step,
                                                                            static_cast<std::int64_t>(best_.size())},
                                                  torch::kLong));
        archive.write(kTimesKey, torch::tensor(std::vector<double>{progress.best_rank, progress.seconds, progress.cpu_seconds},
                                               torch::kDouble));
        archive.write(kGeneratorKey, at::globalContext().defaultGenerator(at::kCPU).get_state());
        // Written beside and renamed, so a kill while saving keeps the previous checkpoint.
        const std::string partial = path + ".partial";
        archive.save_to(partial);
        std::filesystem::rename(partial, path);
        return Status::ok();
    } catch (const std::exception& error) {
        return Status::error("cannot write the checkpoint " + path + ": " + one_line(error));
    }
}

Result<NnsTrainProgress> NnsTrainer::load_checkpoint(const std::string& path) {
    try {
        torch::serialize::InputArchive archive;
        archive.load_from(path);
        torch::serialize::InputArchive model;
        archive.read(kModelKey, model);
        // Module::load takes the stored tensors whatever their shapes: compare them after.
        std::vector<std::vector<std::int64_t>> shapes;
        for (const torch::Tensor& t : state_tensors(network_)) shapes.push_back(t.sizes().vec());
        network_->load(model);
        const std::vector<torch::Tensor> after = state_tensors(network_);
        for (std::size_t i = 0; i < after.size(); ++i) {
            if (after.size() != shapes.size() || after[i].sizes().vec() != shapes[i]) {
                return Status::error("checkpoint " + path + " is of another network (other --widths?)");
            }
        }
        // Module::load may replace the parameter tensors: give Adam the ones now in the network.
        optimizer_ = std::make_unique<torch::optim::Adam>(network_->parameters(), torch::optim::AdamOptions(options_.learning_rate));
        torch::serialize::InputArchive optimizer;
        archive.read(kOptimizerKey, optimizer);
        optimizer_->load(optimizer);
        torch::Tensor counters;
        torch::Tensor times;
        torch::Tensor generator;
        archive.read(kCountersKey, counters);
        archive.read(kTimesKey, times);
        archive.read(kGeneratorKey, generator);
        counters = counters.to(torch::kLong).contiguous();
        times = times.to(torch::kDouble).contiguous();
        if (counters.numel() != 3 || times.numel() != 3) return Status::error("checkpoint " + path + " is damaged");
        NnsTrainProgress progress;
        progress.step = counters[0].item<std::int64_t>();
        progress.best_step = counters[1].item<std::int64_t>();
        const std::int64_t kept = counters[2].item<std::int64_t>();
        progress.best_rank = times[0].item<double>();
        progress.seconds = times[1].item<double>();
        progress.cpu_seconds = times[2].item<double>();
        best_.clear();
        if (kept > 0) {
            torch::serialize::InputArchive best;
            archive.read(kBestKey, best);
            for (std::int64_t i = 0; i < kept; ++i) {
                torch::Tensor t;
                best.read(std::to_string(i), t);
                if (static_cast<std::size_t>(i) >= after.size() || t.sizes() != after[static_cast<std::size_t>(i)].sizes()) {
                    return Status::error("checkpoint " + path + " is damaged (best weights)");
                }
                best_.push_back(t);
            }
        }
        at::Generator cpu_generator = at::globalContext().defaultGenerator(at::kCPU);  // shares the global one
        cpu_generator.set_state(generator);
        network_->train();
        return progress;
    } catch (const std::exception& error) {
        return Status::error("cannot read the checkpoint " + path + ": " + one_line(error));
    }
}

}  // namespace lnslab::native
