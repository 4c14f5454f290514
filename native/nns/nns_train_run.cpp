#include "nns/nns_train_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <span>
#include <vector>

#include <torch/torch.h>

#include "cpu_clock.hpp"
#include "file_io.hpp"
#include "lnslab/learn/nns_model.hpp"
#include "lnslab/learn/ranking.hpp"
#include "nns/heap_reuse.hpp"
#include "nns/nns_dataset.hpp"
#include "nns/nns_trainer.hpp"
#include "progress_line.hpp"
#include "steady_clock.hpp"

namespace lnslab::native {
namespace {

// Reads dataset files that must all be of one collection (the first's, or `first` when given).
Result<std::vector<NnsDataset>> read_datasets(const std::vector<std::string>& paths, const NnsDatasetHeader* first) {
    std::vector<NnsDataset> out;
    for (const std::string& path : paths) {
        Result<NnsDataset> data = read_nns_dataset(path);
        if (!data.is_ok()) return data.status();
        if (!data.value().warning.empty()) std::fprintf(stderr, "lnslab: warning: %s\n", data.value().warning.c_str());
        const NnsDatasetHeader* reference = first != nullptr ? first : out.empty() ? nullptr : &out.front().header;
        if (reference != nullptr) {
            if (Status s = check_same_collection(*reference, data.value().header); !s.is_ok()) {
                return Status::error(path + ": " + s.message() + " (unlike " + paths.front() + ")");
            }
        }
        out.push_back(std::move(data).value());
    }
    return out;
}

// What the validation rank is to beat: the mean rank of a candidate drawn uniformly (ties share
// the better rank, so below the middle when many candidates tie) and of the first one proposed
// (the base strategy's own choice).
struct BaselineRanks {
    double uniform = 0.0;
    double first = 0.0;
};

BaselineRanks baseline_ranks(std::span<const NnsExample> examples) {
    BaselineRanks out;
    if (examples.empty()) return out;
    std::vector<double> truth;
    for (const NnsExample& e : examples) {
        const NnsSample& sample = *e.sample;
        truth.assign(sample.labels.begin(), sample.labels.end());
        double sum = 0.0;
        for (int k = 0; k < sample.candidates(); ++k) sum += competition_rank(truth, k);
        out.uniform += sample.candidates() > 0 ? sum / sample.candidates() : 0.0;
        out.first += sample.candidates() > 0 ? competition_rank(truth, 0) : 0.0;
    }
    out.uniform /= static_cast<double>(examples.size());
    out.first /= static_cast<double>(examples.size());
    return out;
}

// The examples of `data`'s scenes [from, to) in the files' order of scenes.
std::vector<NnsExample> examples_of(const std::vector<NnsDataset>& data, int from, int to) {
    std::vector<NnsExample> out;
    int first = 0;  // global index of a file's first scene
    for (const NnsDataset& d : data) {
        for (const NnsSample& s : d.samples) {
            const int scene = first + s.scene;
            if (scene >= from && scene < to) out.push_back({&s, &d.scenes[static_cast<std::size_t>(s.scene)]});
        }
        first += static_cast<int>(d.scenes.size());
    }
    return out;
}

int scene_count(const std::vector<NnsDataset>& data) {
    int n = 0;
    for (const NnsDataset& d : data) n += static_cast<int>(d.scenes.size());
    return n;
}

// run_train_nns without its guard against LibTorch's exceptions.
int train_nns(const TrainNnsOptions& o) {
    SteadyClock clock;
    ProcessCpuClock cpu_clock;
    const double began = clock.now_seconds();
    const double cpu_began = cpu_clock.now_seconds();
    if (!o.validation_paths.empty() && o.validation_scenes > 0) {
        return fail_train_nns("give --validation-scenes or --validation, not both");
    }
    Result<std::vector<NnsDataset>> data = read_datasets(o.data_paths, nullptr);
    if (!data.is_ok()) return fail_input(data.message());
    const NnsDatasetHeader& header = data.value().front().header;
    Result<std::vector<NnsDataset>> validation_data = read_datasets(o.validation_paths, &header);
    if (!validation_data.is_ok()) return fail_input(validation_data.message());

    const int scenes = scene_count(data.value());
    const int held_out = o.validation_paths.empty() ? (o.validation_scenes < 0 ? 1 : o.validation_scenes) : 0;
    if (held_out >= scenes) {
        return fail_train_nns("the data has " + std::to_string(scenes) + " scenes: none left for training after " +
                              std::to_string(held_out) + " validation scenes");
    }
    const std::vector<NnsExample> training = examples_of(data.value(), 0, scenes - held_out);
    const std::vector<NnsExample> validation = o.validation_paths.empty()
                                                   ? examples_of(data.value(), scenes - held_out, scenes)
                                                   : examples_of(validation_data.value(), 0, scene_count(validation_data.value()));
    const int validation_scenes = o.validation_paths.empty() ? held_out : scene_count(validation_data.value());
    if (training.empty()) return fail_train_nns("the training scenes have no samples");

    const std::filesystem::path out(o.out_path);
    const std::filesystem::path weights_path = std::filesystem::path(out).replace_extension(".pt");
    const std::filesystem::path checkpoint_path = std::filesystem::path(out).replace_extension(".ckpt");
    torch::set_num_threads(o.threads);
    keep_freed_memory_for_reuse();
    const NnsTrainerOptions& options = o.trainer;
    if (options.widths.size() < 2) return fail_train_nns("--widths needs at least two numbers (embedding, one stage)");
    NnsTrainer trainer(header, options);
    NnsTrainProgress progress;
    if (o.resume && std::filesystem::exists(checkpoint_path)) {
        Result<NnsTrainProgress> loaded = trainer.load_checkpoint(checkpoint_path.string());
        if (!loaded.is_ok()) return fail_input(loaded.message());
        progress = loaded.value();
        std::printf("resumed %s at step %lld\n", checkpoint_path.string().c_str(), static_cast<long long>(progress.step));
    }
    std::printf("%s: %d agents, %zu training states (%d scene%s), %zu validation states (%d scene%s); widths",
                header.map.name.c_str(), header.agents, training.size(), scenes - held_out, scenes - held_out == 1 ? "" : "s",
                validation.size(), validation_scenes, validation_scenes == 1 ? "" : "s");
    for (const int w : o.trainer.widths) std::printf(" %d", w);
    std::printf(", batch %d, lr %g\n", o.trainer.batch, o.trainer.learning_rate);
    if (!validation.empty()) {
        const BaselineRanks baseline = baseline_ranks(validation);
        std::printf("validation rank to beat: %.3f for a uniformly drawn candidate, %.3f for the first one proposed\n",
                    baseline.uniform, baseline.first);
    }
    std::fflush(stdout);

    ProgressLine progress_line;
    const double seconds_before = progress.seconds;
    const double cpu_before = progress.cpu_seconds;
    const auto record_time = [&] {
        progress.seconds = seconds_before + clock.now_seconds() - began;
        progress.cpu_seconds = cpu_before + cpu_clock.now_seconds() - cpu_began;
    };
    double loss_sum = 0.0;
    int loss_count = 0;
    double last_rank = 0.0;
    std::vector<NnsExample> batch;
    while (progress.step < o.steps) {
        batch.clear();
        for (const int i : trainer.batch_indices(progress.step, static_cast<int>(training.size()))) {
            batch.push_back(training[static_cast<std::size_t>(i)]);
        }
        loss_sum += trainer.step(batch);
        ++loss_count;
        ++progress.step;
        if (const double now = clock.now_seconds(); progress_line.due(now)) {
            char text[160];
            std::snprintf(text, sizeof text, "step %lld/%lld, loss %.4f, validation rank %.2f (best %.2f at %lld), %s",
                          static_cast<long long>(progress.step), static_cast<long long>(o.steps), loss_sum / loss_count,
                          last_rank, progress.best_rank, static_cast<long long>(progress.best_step),
                          duration_text(seconds_before + now - began).c_str());
            progress_line.draw(now, text);
        }
        if (progress.step % o.validate_every != 0 && progress.step != o.steps) continue;
        last_rank = trainer.validation_rank(validation);
        // Without validation states the latest weights are the ones kept.
        if (validation.empty() || progress.best_step == 0 || last_rank < progress.best_rank) {
            trainer.keep_best();
            progress.best_step = progress.step;
            progress.best_rank = last_rank;
        }
        record_time();
        if (Status s = trainer.save_checkpoint(checkpoint_path.string(), progress); !s.is_ok()) return fail_input(s.message());
        progress_line.clear();
        std::printf("step %lld/%lld: loss %.4f, validation rank %.3f (best %.3f at %lld), %s\n", static_cast<long long>(progress.step),
                    static_cast<long long>(o.steps), loss_sum / loss_count, last_rank, progress.best_rank,
                    static_cast<long long>(progress.best_step), duration_text(progress.seconds).c_str());
        std::fflush(stdout);
        loss_sum = 0.0;
        loss_count = 0;
    }
    progress_line.finish();
    record_time();
    if (Status s = trainer.save_best_weights(weights_path.string()); !s.is_ok()) return fail_input(s.message());

    NnsModel model;
    model.setting = header.setting;
    model.weights_file = weights_path.filename().string();
    model.pooling = header.pooling;
    model.widths = o.trainer.widths;
    model.heads = options.heads;
    model.subset_layers = options.subset_layers;
    NnsTraining& t = model.training;
    t.map = header.map;
    t.agents = header.agents;
    t.source = header.source;
    t.runs = header.runs;
    t.scenes = scenes - held_out;
    t.validation_scenes = validation_scenes;
    t.samples = static_cast<std::int64_t>(training.size());
    t.steps = progress.step;
    t.best_step = progress.best_step;
    t.validation_rank = progress.best_rank;
    t.seed = o.trainer.seed;
    t.seconds = progress.seconds;
    t.cpu_seconds = progress.cpu_seconds;
    t.command = o.command;
    if (Status s = write_text_file(o.out_path, write_nns_model(model)); !s.is_ok()) return fail_input(s.message());
    std::printf("wrote %s and %s: validation rank %.3f (step %lld of %lld), %s (%.0f CPU seconds)\n", o.out_path.c_str(),
                weights_path.filename().string().c_str(), t.validation_rank, static_cast<long long>(t.best_step),
                static_cast<long long>(t.steps), duration_text(t.seconds).c_str(), t.cpu_seconds);
    return kExitOk;
}

}  // namespace

int run_train_nns_with_torch(const TrainNnsOptions& o) {
    try {
        return train_nns(o);
    } catch (const std::bad_alloc&) {
        throw;  // main() reports running out of memory
    } catch (const std::exception& error) {
        // LibTorch checks (e.g. widths the network cannot take) throw c10::Error.
        const std::string text = error.what();
        return fail_train_nns(text.substr(0, text.find('\n')));
    }
}

}  // namespace lnslab::native
