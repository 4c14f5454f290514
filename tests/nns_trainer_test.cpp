// The Neural-LNS trainer: padded batches, the sample order, and checkpoints that resume a run
// exactly (weights, Adam, dropout's generator) and keep the best weights apart.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "eval/eval_support.hpp"
#include "nns/nns_trainer.hpp"
#include "nns/torch_runtime.hpp"

namespace lnslab {
namespace {

using native::NnsExample;

// A 4x4 grid, 3 agents, 6 steps, and states whose labels favour candidates with agent 0.
struct Synthetic {
    native::NnsDatasetHeader header;
    native::NnsDatasetScene scene;
    std::vector<native::NnsSample> samples;
    std::vector<NnsExample> examples;
};

Synthetic synthetic(int count) {
    Synthetic s;
    s.header.map.name = "synthetic";
    s.header.dims = {4, 4, 6};
    s.header.agents = 3;
    s.scene.shortest_cells.assign(18, 0);
    for (int i = 0; i < 18; ++i) s.scene.shortest_cells[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(i % 16);
    s.scene.obstacles.assign(16, 0);
    s.scene.obstacles[5] = 1;
    Rng rng(7);
    for (int i = 0; i < count; ++i) {
        native::NnsSample sample;
        for (int j = 0; j < 18; ++j) sample.path_cells.push_back(static_cast<std::uint16_t>(rng.below(16)));
        const int candidates = 2 + i % 2;  // 2 or 3: batches pad
        sample.offsets = {0};
        const std::vector<std::vector<std::uint16_t>> sets = {{0, 1}, {2}, {0, 2}};
        for (int k = 0; k < candidates; ++k) {
            sample.agents.insert(sample.agents.end(), sets[static_cast<std::size_t>(k)].begin(), sets[static_cast<std::size_t>(k)].end());
            sample.offsets.push_back(static_cast<std::uint32_t>(sample.agents.size()));
            sample.labels.push_back(sets[static_cast<std::size_t>(k)].front() == 0 ? 2.0f + static_cast<float>(k) : -1.0f);
        }
        s.samples.push_back(std::move(sample));
    }
    for (const native::NnsSample& sample : s.samples) s.examples.push_back({&sample, &s.scene});
    return s;
}

native::NnsTrainerOptions tiny_options() {
    native::NnsTrainerOptions o;
    o.widths = {2, 2, 4};
    o.batch = 2;
    o.seed = 11;
    return o;
}

std::vector<float> flat_weights(native::NnsTrainer& trainer) {
    std::vector<float> out;
    for (const torch::Tensor& p : trainer.network()->parameters()) {
        const torch::Tensor c = p.detach().flatten().contiguous();
        out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    }
    return out;
}

TEST(NnsTrainer, BatchesPadCandidatesAndMarkThemInvalid) {
    const Synthetic s = synthetic(2);
    const native::NnsTrainingBatch b = native::make_training_batch(s.examples, s.header);
    EXPECT_EQ(b.input.path_cells.sizes(), (std::vector<std::int64_t>{2, 3, 6}));
    EXPECT_EQ(b.input.shortest_cells.sizes(), (std::vector<std::int64_t>{2, 3, 6}));
    EXPECT_EQ(b.input.obstacles.sizes(), (std::vector<std::int64_t>{2, 16}));
    EXPECT_EQ(b.input.subsets.sizes(), (std::vector<std::int64_t>{2, 3, 2}));
    EXPECT_EQ(b.input.obstacles[1][5].item<float>(), 1.0f);
    EXPECT_EQ(b.input.path_cells[1][2][5].item<std::int64_t>(), s.samples[1].path_cells[17]);
    // Sample 0 has 2 candidates: the third slot is padding, all -1, invalid.
    EXPECT_EQ(b.valid[0][2].item<bool>(), false);
    EXPECT_EQ(b.valid[1][2].item<bool>(), true);
    EXPECT_EQ(b.input.subsets[0][2][0].item<std::int64_t>(), -1);
    EXPECT_EQ(b.input.subsets[0][1][0].item<std::int64_t>(), 2);
    EXPECT_EQ(b.input.subsets[0][1][1].item<std::int64_t>(), -1);
    EXPECT_EQ(b.labels[1][2].item<float>(), 4.0f);
}

TEST(NnsTrainer, EachEpochVisitsEveryExampleOnce) {
    const Synthetic s = synthetic(5);
    native::NnsTrainer trainer(s.header, tiny_options());
    std::vector<int> seen;
    for (std::int64_t step = 0; step < 5; ++step) {
        const std::vector<int> b = trainer.batch_indices(step, 5);
        EXPECT_EQ(b, trainer.batch_indices(step, 5));
        seen.insert(seen.end(), b.begin(), b.end());
    }
    ASSERT_EQ(seen.size(), 10u);
    for (const int epoch : {0, 1}) {
        std::vector<int> part(seen.begin() + epoch * 5, seen.begin() + epoch * 5 + 5);
        std::sort(part.begin(), part.end());
        EXPECT_EQ(part, (std::vector<int>{0, 1, 2, 3, 4}));
    }
}

TEST(NnsTrainer, ACheckpointResumesExactlyAndKeepsTheBestApart) {
    testing::TempDir dir;
    const Synthetic s = synthetic(6);
    const auto run_steps = [&](native::NnsTrainer& trainer, std::int64_t from, std::int64_t to) {
        for (std::int64_t step = from; step < to; ++step) {
            std::vector<NnsExample> batch;
            for (const int i : trainer.batch_indices(step, 6)) batch.push_back(s.examples[static_cast<std::size_t>(i)]);
            EXPECT_TRUE(std::isfinite(trainer.step(batch)));
        }
    };
    native::NnsTrainer straight(s.header, tiny_options());
    run_steps(straight, 0, 3);
    straight.keep_best();
    const std::vector<float> best = flat_weights(straight);
    const double rank = straight.validation_rank(s.examples);
    EXPECT_GE(rank, 1.0);
    EXPECT_LE(rank, 3.0);
    native::NnsTrainProgress progress{3, 3, rank, 1.0, 1.0};
    ASSERT_TRUE(straight.save_checkpoint(dir.file("c.ckpt"), progress).is_ok());
    run_steps(straight, 3, 6);
    const std::vector<float> after = flat_weights(straight);
    EXPECT_NE(after, best);

    native::NnsTrainer resumed(s.header, tiny_options());
    Result<native::NnsTrainProgress> loaded = resumed.load_checkpoint(dir.file("c.ckpt"));
    ASSERT_TRUE(loaded.is_ok()) << loaded.message();
    EXPECT_EQ(loaded.value().step, 3);
    EXPECT_EQ(loaded.value().best_rank, rank);
    EXPECT_EQ(flat_weights(resumed), best);
    run_steps(resumed, 3, 6);
    EXPECT_EQ(flat_weights(resumed), after) << "resumed steps are the uninterrupted ones";

    // The best weights are saved, the current ones stay.
    ASSERT_TRUE(resumed.save_best_weights(dir.file("w.pt")).is_ok());
    EXPECT_EQ(flat_weights(resumed), after);
    native::NnsTrainer fresh(s.header, tiny_options());
    ASSERT_TRUE(load_nns_weights(fresh.network(), dir.file("w.pt")).is_ok());
    EXPECT_EQ(flat_weights(fresh), best);

    // Another network refuses the checkpoint.
    native::NnsTrainerOptions wider = tiny_options();
    wider.widths = {2, 4, 4};
    native::NnsTrainer other(s.header, wider);
    EXPECT_FALSE(other.load_checkpoint(dir.file("c.ckpt")).is_ok());
}

}  // namespace
}  // namespace lnslab
