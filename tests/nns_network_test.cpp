// The Neural-LNS network in LibTorch: shapes on a tiny map, masking, learning a planted ranking,
// weights files (round trip, refusals) and the runtime built on them.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lnslab/base/rng.hpp"
#include "lnslab/learn/nns_model.hpp"
#include "nns/nns_network.hpp"
#include "nns/torch_runtime.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

// A 6 x 5 map, 3 agents, 8 steps.
constexpr NnsDims kDims{5, 6, 8};

// A random state on kDims: wandering paths, other wandering "shortest" paths, a few obstacles.
NnsInput random_input(int agents, Rng& rng) {
    NnsInput input;
    input.dims = kDims;
    input.agents = agents;
    for (auto* table : {&input.path_cells, &input.shortest_cells}) {
        for (int a = 0; a < agents; ++a) {
            int cell = rng.between(0, kDims.cells() - 1);
            for (int t = 0; t < kDims.steps; ++t) {
                table->push_back(cell);
                const int row = cell / kDims.cols + rng.between(-1, 1);
                const int col = cell % kDims.cols + rng.between(-1, 1);
                cell = std::clamp(row, 0, kDims.rows - 1) * kDims.cols + std::clamp(col, 0, kDims.cols - 1);
            }
        }
    }
    for (int c = 0; c < kDims.cells(); ++c) input.obstacles.push_back(rng.between(0, 4) == 0 ? 1 : 0);
    return input;
}

CandidateSet candidates_of(const std::vector<std::vector<int>>& sets) {
    CandidateSet out;
    for (const auto& set : sets) out.add(set, "test");
    return out;
}

NnsNetworkOptions small_options() {
    NnsNetworkOptions options;
    options.dims = kDims;
    options.widths = {8, 8, 16};
    options.subset_layers = 2;
    return options;
}

std::vector<float> to_vector(const torch::Tensor& t) {
    const auto flat = t.contiguous().view({-1});
    return {flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel()};
}

std::string temp_path(const std::string& name) {
    return (std::filesystem::path(::testing::TempDir()) / ("lnslab-nns-" + name)).string();
}

TEST(NnsNetwork, ShapesThroughTheNetwork) {
    torch::manual_seed(1);
    Rng rng(1);
    const NnsInput input = random_input(3, rng);
    const CandidateSet candidates = candidates_of({{0}, {1, 2}, {0, 1, 2}, {2}});
    const NnsBatch batch = make_batch(input, candidates);
    EXPECT_EQ(batch.path_cells.sizes(), (std::vector<std::int64_t>{1, 3, 8}));
    EXPECT_EQ(batch.shortest_cells.sizes(), (std::vector<std::int64_t>{1, 3, 8}));
    EXPECT_EQ(batch.obstacles.sizes(), (std::vector<std::int64_t>{1, 30}));
    ASSERT_EQ(batch.subsets.sizes(), (std::vector<std::int64_t>{1, 4, 3}));
    EXPECT_EQ(batch.subsets[0][1][1].item<std::int64_t>(), 2);
    EXPECT_EQ(batch.subsets[0][0][1].item<std::int64_t>(), -1) << "padding";
    EXPECT_EQ(batch.path_cells[0][2][5].item<std::int64_t>(), input.path_cells[2 * 8 + 5]);

    for (const std::vector<int>& widths : {std::vector<int>{8, 8, 16}, std::vector<int>{16, 16, 32, 64, 128}}) {
        NnsNetworkOptions options = small_options();
        options.widths = widths;
        NnsNetwork network(options);
        const torch::Tensor scores = network->forward(batch);
        ASSERT_EQ(scores.sizes(), (std::vector<std::int64_t>{1, 4}));
        EXPECT_TRUE(torch::isfinite(scores).all().item<bool>());
        // Two states in one batch.
        NnsBatch two;
        const NnsBatch other = make_batch(random_input(3, rng), candidates);
        two.path_cells = torch::cat({batch.path_cells, other.path_cells});
        two.shortest_cells = torch::cat({batch.shortest_cells, other.shortest_cells});
        two.obstacles = torch::cat({batch.obstacles, other.obstacles});
        two.subsets = torch::cat({batch.subsets, other.subsets});
        EXPECT_EQ(network->forward(two).sizes(), (std::vector<std::int64_t>{2, 4}));
    }
}

TEST(NnsNetwork, PaddingIsMaskedOut) {
    torch::manual_seed(2);
    Rng rng(2);
    NnsNetwork network(small_options());
    network->eval();
    torch::NoGradGuard no_grad;
    NnsBatch batch = make_batch(random_input(3, rng), candidates_of({{0}, {1, 2}, {0, 1, 2}, {2}}));
    const auto scores = to_vector(network->forward(batch));

    // Two more padding slots per candidate (a bigger P).
    NnsBatch wider = batch;
    wider.subsets = torch::cat({batch.subsets, torch::full({1, 4, 2}, -1, torch::kLong)}, 2);
    const auto wider_scores = to_vector(network->forward(wider));
    // One more candidate: the others' scores do not depend on it (eval mode).
    NnsBatch more = batch;
    more.subsets = torch::cat({batch.subsets, torch::tensor({1, 0, -1}, torch::kLong).view({1, 1, 3})}, 1);
    const auto more_scores = to_vector(network->forward(more));
    ASSERT_EQ(wider_scores.size(), 4U);
    ASSERT_EQ(more_scores.size(), 5U);
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_NEAR(wider_scores[k], scores[k], 1e-5) << k;
        EXPECT_NEAR(more_scores[k], scores[k], 1e-5) << k;
    }
    // The order of a candidate's agents does not matter either (no position in the subset).
    NnsBatch swapped = batch;
    swapped.subsets = batch.subsets.clone();
    swapped.subsets[0][1][0] = 2;
    swapped.subsets[0][1][1] = 1;
    EXPECT_NEAR(to_vector(network->forward(swapped))[1], scores[1], 1e-5);
}

TEST(NnsNetwork, HingeLossCountsOrderedPairs) {
    // Two candidates, the first labelled better: each pair's hinge counts twice over S * (S - 1).
    const auto scores = torch::tensor({0.5F, 0.0F, 3.0F}).view({1, 3});
    const auto labels = torch::tensor({2.0F, 1.0F, 1.0F}).view({1, 3});
    const auto all = torch::ones({1, 3}, torch::kBool);
    // Pairs with label[i] > label[j]: (0, 1): relu(1 - 0.5) = 0.5; (0, 2): relu(1 + 2.5) = 3.5.
    EXPECT_NEAR(pairwise_hinge_loss(scores, labels, all).item<float>(), (0.5 + 3.5) * 2.0 / 6.0, 1e-6);
    // Candidate 2 invalid: only (0, 1) remains; the normaliser stays.
    const auto valid = torch::tensor({true, true, false}).view({1, 3});
    EXPECT_NEAR(pairwise_hinge_loss(scores, labels, valid).item<float>(), 0.5 * 2.0 / 6.0, 1e-6);
}

TEST(NnsNetwork, LossFallsOnAPlantedRanking) {
    torch::manual_seed(3);
    Rng rng(3);
    NnsNetworkOptions options = small_options();
    options.dropout = 0.0;  // a deterministic objective to compare
    NnsNetwork network(options);
    // Four states of 4 agents; every candidate of 1-3 agents; label: the more even agents the
    // better, agent 0 breaking ties.
    std::vector<std::vector<int>> sets;
    for (int mask = 1; mask < 16; ++mask) {
        if (std::popcount(static_cast<unsigned>(mask)) > 3) continue;
        std::vector<int> set;
        for (int a = 0; a < 4; ++a)
            if ((mask >> a) & 1) set.push_back(a);
        sets.push_back(set);
    }
    const CandidateSet candidates = candidates_of(sets);
    std::vector<NnsBatch> states;
    for (int i = 0; i < 4; ++i) states.push_back(make_batch(random_input(4, rng), candidates));
    NnsBatch batch;
    for (auto member : {&NnsBatch::path_cells, &NnsBatch::shortest_cells, &NnsBatch::obstacles, &NnsBatch::subsets}) {
        std::vector<torch::Tensor> parts;
        for (const auto& s : states) parts.push_back(s.*member);
        batch.*member = torch::cat(parts);
    }
    std::vector<float> label_row;
    for (const auto& set : sets) {
        float label = 0.0F;
        for (int a : set) label += (a % 2 == 0 ? 1.0F : 0.0F) + (a == 0 ? 0.5F : 0.0F);
        label_row.push_back(label);
    }
    const auto s = static_cast<std::int64_t>(sets.size());
    const auto labels = torch::tensor(label_row).view({1, s}).expand({4, s});
    const auto valid = torch::ones({4, s}, torch::kBool);

    torch::optim::Adam adam(network->parameters(), torch::optim::AdamOptions(1e-3));
    network->train();
    double first = 0.0;
    double last = 0.0;
    for (int step = 0; step < 300; ++step) {
        adam.zero_grad();
        const auto loss = pairwise_hinge_loss(network->forward(batch), labels, valid);
        loss.backward();
        adam.step();
        if (step == 0) first = loss.item<double>();
        last = loss.item<double>();
    }
    EXPECT_GT(first, 0.1);
    EXPECT_LT(last, first / 2.0) << "first " << first << ", last " << last;
}

TEST(NnsWeights, RoundTripGivesIdenticalScores) {
    torch::manual_seed(4);
    Rng rng(4);
    const NnsBatch batch = make_batch(random_input(3, rng), candidates_of({{0}, {1, 2}, {0, 1, 2}, {2}}));
    NnsNetwork trained(small_options());
    // Move the batch-norm statistics off their initial values, as training does.
    trained->train();
    for (int i = 0; i < 3; ++i) trained->forward(batch);
    trained->eval();
    const std::string path = temp_path("round-trip.pt");
    ASSERT_TRUE(save_nns_weights(trained, path).is_ok());

    torch::manual_seed(5);
    NnsNetwork loaded(small_options());
    loaded->eval();
    torch::NoGradGuard no_grad;
    EXPECT_NE(to_vector(loaded->forward(batch)), to_vector(trained->forward(batch))) << "fresh weights differ";
    const Status status = load_nns_weights(loaded, path);
    ASSERT_TRUE(status.is_ok()) << status.message();
    EXPECT_EQ(to_vector(loaded->forward(batch)), to_vector(trained->forward(batch)));
    std::filesystem::remove(path);
}

TEST(NnsWeights, WrongFilesAreRefused) {
    torch::manual_seed(6);
    NnsNetwork network(small_options());
    const std::string path = temp_path("refused.pt");

    Status status = load_nns_weights(network, temp_path("missing.pt"));
    EXPECT_NE(status.message().find("not found"), std::string::npos) << status.message();

    std::ofstream(path) << "not a weights file\n";
    status = load_nns_weights(network, path);
    EXPECT_NE(status.message().find("cannot read the weights file"), std::string::npos) << status.message();
    EXPECT_EQ(status.message().find('\n'), std::string::npos) << "one line: " << status.message();

    // Saved from other widths, or another head count (which no weight's shape shows).
    NnsNetworkOptions wider = small_options();
    wider.widths = {8, 8, 32};
    NnsNetwork other(wider);
    ASSERT_TRUE(save_nns_weights(other, path).is_ok());
    status = load_nns_weights(network, path);
    EXPECT_NE(status.message().find("widths 8,8,32"), std::string::npos) << status.message();
    EXPECT_NE(status.message().find("the model describes 5 x 6 cells x 8 steps, widths 8,8,16"), std::string::npos)
        << status.message();
    NnsNetworkOptions four_heads = small_options();
    four_heads.heads = 4;
    NnsNetwork heads(four_heads);
    ASSERT_TRUE(save_nns_weights(heads, path).is_ok());
    status = load_nns_weights(network, path);
    EXPECT_NE(status.message().find("4 heads"), std::string::npos) << status.message();

    EXPECT_FALSE(save_nns_weights(network, "/nonexistent-folder/x.pt").is_ok());
    std::filesystem::remove(path);
}

TEST(TorchRuntime, LoadsTheSidecarsNetworkAndScores) {
    // The 6 x 5 map unpooled, 8 steps: kDims.
    const Instance instance =
        testing::instance_from_rows({"......", "..@...", "......", "...@..", "......"},
                                    {{0, 0, 5, 4}, {5, 0, 0, 4}, {2, 2, 4, 2}})
            .value();
    NnsModel model;
    model.pooling = {1, 1, 8};
    model.widths = {8, 8, 16};
    model.heads = 2;
    model.subset_layers = 2;
    model.weights_file = "runtime-weights.pt";
    NnsNetworkOptions options = nns_network_options(model, instance);
    ASSERT_EQ(options.dims.rows, kDims.rows);
    ASSERT_EQ(options.dims.cols, kDims.cols);
    ASSERT_EQ(options.dims.steps, kDims.steps);

    torch::manual_seed(7);
    NnsNetwork network(options);
    network->eval();
    const std::string folder = ::testing::TempDir();
    ASSERT_TRUE(save_nns_weights(network, (std::filesystem::path(folder) / model.weights_file).string()).is_ok());

    const TorchRuntime runtime(folder);
    auto scorer = runtime.load(model, instance);
    ASSERT_TRUE(scorer.is_ok()) << scorer.message();
    Rng rng(7);
    const NnsInput input = random_input(3, rng);
    const CandidateSet candidates = candidates_of({{0}, {1, 2}, {0, 1, 2}});
    std::vector<double> scores(3);
    ASSERT_TRUE(scorer.value()->score(input, candidates, scores).is_ok());
    torch::NoGradGuard no_grad;
    const auto expected = to_vector(network->forward(make_batch(input, candidates)));
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(scores[k], static_cast<double>(expected[k]));

    // An input of another map does not throw: LibTorch's message comes back.
    NnsInput wrong = input;
    wrong.obstacles.pop_back();
    const Status failed = scorer.value()->score(wrong, candidates, scores);
    EXPECT_FALSE(failed.is_ok());
    EXPECT_NE(failed.message().find("obstacle table"), std::string::npos) << failed.message();

    // Another pooling describes another network.
    model.pooling = {1, 1, 12};
    auto refused = runtime.load(model, instance);
    ASSERT_FALSE(refused.is_ok());
    EXPECT_NE(refused.message().find("12 steps"), std::string::npos) << refused.message();
    model.weights_file = "absent.pt";
    EXPECT_NE(runtime.load(model, instance).message().find("not found"), std::string::npos);
    std::filesystem::remove(std::filesystem::path(folder) / "runtime-weights.pt");
}

}  // namespace
}  // namespace lnslab
