#include "nns/nns_network.hpp"

#include <algorithm>
#include <string>

namespace lnslab {

namespace {

/// One agent-major int32 table [N * T] as an int64 tensor [1, N, T].
torch::Tensor cell_table(const std::vector<std::int32_t>& cells, int agents, int steps) {
    TORCH_CHECK(cells.size() == static_cast<std::size_t>(agents) * static_cast<std::size_t>(steps),
                "a path table has ", cells.size(), " entries, expected ", agents, " x ", steps);
    // from_blob only reads here: to() copies into a tensor of its own.
    auto* data = const_cast<std::int32_t*>(cells.data());
    return torch::from_blob(data, {1, agents, steps}, torch::kInt32).to(torch::kLong);
}

}  // namespace

NnsBatch make_batch(const NnsInput& input, const CandidateSet& candidates) {
    const int agents = input.agents;
    const int steps = input.dims.steps;
    const int cells = input.dims.cells();
    NnsBatch batch;
    batch.path_cells = cell_table(input.path_cells, agents, steps);
    batch.shortest_cells = cell_table(input.shortest_cells, agents, steps);
    TORCH_CHECK(input.obstacles.size() == static_cast<std::size_t>(cells), "the obstacle table has ",
                input.obstacles.size(), " entries, expected ", cells);
    auto* obstacles = const_cast<std::uint8_t*>(input.obstacles.data());
    batch.obstacles = torch::from_blob(obstacles, {1, cells}, torch::kUInt8).to(torch::kFloat);

    // P is at least 1 so that an empty set still has a well-formed [1, 0, 1] tensor.
    int largest = 1;
    for (int k = 0; k < candidates.size(); ++k) {
        largest = std::max(largest, static_cast<int>(candidates.agents(k).size()));
    }
    batch.subsets = torch::full({1, candidates.size(), largest}, -1, torch::kLong);
    auto subsets = batch.subsets.accessor<std::int64_t, 3>();
    for (int k = 0; k < candidates.size(); ++k) {
        const auto members = candidates.agents(k);
        for (std::size_t p = 0; p < members.size(); ++p) {
            subsets[0][k][static_cast<std::int64_t>(p)] = members[p];
        }
    }
    return batch;
}

NnsNetworkImpl::NnsNetworkImpl(const NnsNetworkOptions& options) : options_(options) {
    const auto& widths = options_.widths;
    const NnsDims& dims = options_.dims;
    TORCH_CHECK(dims.rows > 0 && dims.cols > 0 && dims.steps > 0, "the pooled grid is empty");
    TORCH_CHECK(widths.size() >= 2, "widths need the input embedding and at least one stage");
    TORCH_CHECK(options_.heads >= 1, "heads must be at least 1");
    TORCH_CHECK(options_.subset_layers >= 1, "subset_layers must be at least 1");
    TORCH_CHECK(widths[0] >= 2 && widths[0] % 2 == 0, "the input embedding width must be even, got ", widths[0]);
    for (std::size_t l = 1; l < widths.size(); ++l) {
        TORCH_CHECK(widths[l] >= 1 && widths[l] % options_.heads == 0, "width ", widths[l],
                    " is not a multiple of the ", options_.heads, " heads");
    }

    const std::int64_t w0 = widths[0];
    curr_time_ = register_module("curr_time", torch::nn::Embedding(dims.steps, w0 / 2));
    shortest_time_ = register_module("shortest_time", torch::nn::Embedding(dims.steps, w0 / 2));
    position_ = register_module("position", torch::nn::Embedding(dims.cells(), w0));
    // A one-row embedding in the reference; N(0, 1) as nn.Embedding initialises it.
    obstacle_ = register_parameter("obstacle", torch::randn({w0}));

    const std::size_t stages = widths.size() - 1;
    for (std::size_t l = 0; l < stages; ++l) {
        const std::int64_t in = widths[l];
        const std::int64_t out = widths[l + 1];
        const std::string suffix = std::to_string(l);
        convs_.push_back(register_module("conv" + suffix,
                                         torch::nn::Conv3d(torch::nn::Conv3dOptions(in, out, 3).padding(1))));
        norms_.push_back(register_module("norm" + suffix,
                                         torch::nn::BatchNorm3d(torch::nn::BatchNorm3dOptions(out).momentum(0.2))));
        if (l + 1 < stages) {
            path_layers_.push_back(register_module(
                "path" + suffix,
                torch::nn::TransformerEncoderLayer(torch::nn::TransformerEncoderLayerOptions(out, options_.heads)
                                                       .dim_feedforward(4 * out)
                                                       .dropout(options_.dropout))));
        }
    }
    // The last stage is the self-attention block alone (the reference never runs its FFN).
    const std::int64_t last = widths.back();
    last_attention_ = register_module(
        "last_attention",
        torch::nn::MultiheadAttention(torch::nn::MultiheadAttentionOptions(last, options_.heads).dropout(options_.dropout)));
    last_norm_ = register_module("last_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({last})));
    last_dropout_ = register_module("last_dropout", torch::nn::Dropout(options_.dropout));

    cls_ = register_parameter("cls", torch::randn({last}));
    for (int l = 0; l < options_.subset_layers; ++l) {
        subset_layers_.push_back(register_module(
            "subset" + std::to_string(l),
            torch::nn::TransformerEncoderLayer(torch::nn::TransformerEncoderLayerOptions(last, options_.heads)
                                                   .dim_feedforward(4 * last)
                                                   .dropout(options_.dropout))));
    }
    out_ = register_module("out", torch::nn::Linear(last, 1));
}

torch::Tensor NnsNetworkImpl::convolve(std::size_t stage, const torch::Tensor& x) {
    // For one state with few channels LibTorch 1.13 chooses its generic 3D convolution (unfold
    // and a reference BLAS on Debian), 10-100x slower than oneDNN's; so call oneDNN directly
    // (it has a backward pass, so training goes the same way).
    if (at::hasMKLDNN() && x.scalar_type() == torch::kFloat && x.device().is_cpu()) {
        const auto& conv = convs_[stage];
        return at::mkldnn_convolution(x, conv->weight, conv->bias, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, 1);
    }
    return convs_[stage]->forward(x);
}

torch::Tensor NnsNetworkImpl::forward(const NnsBatch& batch) {
    const NnsDims& dims = options_.dims;
    const std::int64_t rows = dims.rows;
    const std::int64_t cols = dims.cols;
    const std::int64_t steps = dims.steps;
    const std::int64_t cells = dims.cells();
    TORCH_CHECK(batch.path_cells.dim() == 3 && batch.path_cells.size(2) == steps, "path_cells must be [B, N, ",
                steps, "], got ", batch.path_cells.sizes());
    const std::int64_t b = batch.path_cells.size(0);
    const std::int64_t n = batch.path_cells.size(1);
    TORCH_CHECK(batch.shortest_cells.sizes() == batch.path_cells.sizes(), "shortest_cells must be shaped as path_cells");
    TORCH_CHECK(batch.obstacles.dim() == 2 && batch.obstacles.size(0) == b && batch.obstacles.size(1) == cells,
                "obstacles must be [B, ", cells, "], got ", batch.obstacles.sizes());
    TORCH_CHECK(batch.subsets.dim() == 3 && batch.subsets.size(0) == b, "subsets must be [B, S, P], got ",
                batch.subsets.sizes());
    TORCH_CHECK(n > 0, "a state needs at least one agent");

    // Flat (step, cell) positions of every path token, step-major as the grid: [B, N * T].
    const auto step_offsets = torch::arange(steps, torch::kLong) * cells;
    const auto path_index = (batch.path_cells + step_offsets).view({b, n * steps});
    const auto shortest_index = (batch.shortest_cells + step_offsets).view({b, n * steps});
    // Binary occupancy: scatter_ (not add), so agents sharing a (cell, step) count once.
    const auto occupancy = [&](const torch::Tensor& index) {
        return torch::zeros({b, steps * cells}).scatter_(1, index, 1.0).view({b, 1, steps, cells});
    };

    // Input embedding [B, w0, T, F]: time embeddings where occupied, obstacles, cell positions.
    const std::int64_t w0 = options_.widths[0];
    const auto curr_time = curr_time_->weight.t().view({1, w0 / 2, steps, 1});
    const auto shortest_time = shortest_time_->weight.t().view({1, w0 / 2, steps, 1});
    auto x = torch::cat({occupancy(path_index) * curr_time, occupancy(shortest_index) * shortest_time}, 1);
    x = x + batch.obstacles.view({b, 1, 1, cells}) * obstacle_.view({1, w0, 1, 1}) +
        position_->weight.t().view({1, w0, 1, cells});
    x = x.view({b, w0, steps, rows, cols});

    torch::Tensor agent_tokens;  // [B, N, C_last]
    const std::size_t stages = convs_.size();
    for (std::size_t l = 0; l < stages; ++l) {
        x = torch::relu(norms_[l]->forward(convolve(l, x)));
        const std::int64_t c = options_.widths[l + 1];
        const auto grid = x.view({b, c, steps * cells});
        const auto index = path_index.unsqueeze(1).expand({b, c, n * steps});
        // Path tokens as a sequence along time per agent: [T, B * N, C].
        auto tokens = grid.gather(2, index).view({b, c, n, steps}).permute({3, 0, 2, 1}).reshape({steps, b * n, c});
        if (l + 1 < stages) {
            tokens = path_layers_[l]->forward(tokens);
            const auto back = tokens.view({steps, b, n, c}).permute({1, 3, 2, 0}).reshape({b, c, n * steps});
            // Out of place: the ReLU's output is needed by its backward pass.
            x = grid.scatter_add(2, index, back).view({b, c, steps, rows, cols});
        } else {
            // Only the agent's first step is read afterwards, so it is the only query.
            const auto first = tokens.narrow(0, 0, 1);
            const auto attended = std::get<0>(last_attention_->forward(first, tokens, tokens, {}, false));
            agent_tokens = last_norm_->forward(first + last_dropout_->forward(attended)).view({b, n, c});
        }
    }

    // Subset transformer over [CLS; the candidate's agents], padding masked out: [P + 1, B * S, C].
    const std::int64_t c = options_.widths.back();
    const std::int64_t s = batch.subsets.size(1);
    const std::int64_t p = batch.subsets.size(2);
    const auto padding = batch.subsets.lt(0);
    const auto members_index = batch.subsets.clamp_min(0).view({b, s * p, 1}).expand({b, s * p, c});
    const auto members = agent_tokens.gather(1, members_index).view({b * s, p, c}).transpose(0, 1);
    auto sequence = torch::cat({cls_.view({1, 1, c}).expand({1, b * s, c}), members}, 0);
    const auto mask = torch::cat({torch::zeros({b * s, 1}, torch::kBool), padding.view({b * s, p})}, 1);
    for (auto& layer : subset_layers_) {
        sequence = layer->forward(sequence, {}, mask);
    }
    return out_->forward(sequence[0]).view({b, s});
}

torch::Tensor pairwise_hinge_loss(const torch::Tensor& scores, const torch::Tensor& labels, const torch::Tensor& valid) {
    TORCH_CHECK(scores.dim() == 2 && labels.sizes() == scores.sizes() && valid.sizes() == scores.sizes(),
                "scores, labels and valid must all be [B, S]");
    const std::int64_t b = scores.size(0);
    const std::int64_t s = scores.size(1);
    if (s < 2) {
        return scores.sum() * 0.0;  // no pairs; keeps the graph so backward() still works
    }
    // [B, S, S]: pair (i, j) counts when both are valid and i is labelled better than j.
    const auto score_gap = scores.unsqueeze(2) - scores.unsqueeze(1);
    const auto better = labels.unsqueeze(2).gt(labels.unsqueeze(1)) & valid.unsqueeze(2) & valid.unsqueeze(1);
    const auto hinge = torch::relu(1.0 - score_gap) * better.to(scores.scalar_type());
    // Each unordered pair once here, twice in the reference's sum.
    return hinge.sum() * (2.0 / static_cast<double>(b * s * (s - 1)));
}

}  // namespace lnslab
