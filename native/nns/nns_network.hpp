#pragma once
/// @file nns_network.hpp
/// The Neural-LNS network (Yan & Wu, ICLR 2024, as in the paper's benchmark code
/// nns/model/model.py) in LibTorch: the pooled occupancy of the current and the shortest paths
/// and the obstacles, embedded per (cell, step); 3D convolution blocks (batch norm, ReLU), each
/// followed by attention along every agent's path whose tokens are added back to the grid; then
/// a transformer over each candidate's agent tokens with a CLS token, and a linear score.
/// Attention masks are real key-padding masks (the reference adds a boolean mask, which masks
/// nothing).

#include <torch/torch.h>

#include <vector>

#include "lnslab/learn/candidates.hpp"
#include "lnslab/learn/nns_input.hpp"
#include "lnslab/learn/nns_model.hpp"

namespace lnslab {

/// Shapes and widths of a network.
struct NnsNetworkOptions {
    NnsDims dims;             ///< the pooled grid
    std::vector<int> widths;  ///< input embedding, then one per stage (the model's or trainer's)
    int heads = kNnsHeads;
    int subset_layers = kNnsSubsetLayers;
    double dropout = 0.1;     ///< the reference's
};

/// A batch of states and their candidates as tensors (CPU). B states, N agents, T steps, S
/// candidates of at most P agents.
struct NnsBatch {
    torch::Tensor path_cells;      ///< int64 [B, N, T]
    torch::Tensor shortest_cells;  ///< int64 [B, N, T]
    torch::Tensor obstacles;       ///< float [B, F] (0 or 1)
    torch::Tensor subsets;         ///< int64 [B, S, P], agent ids, -1 = padding
};

/// One state's batch (B = 1) from `input` and `candidates` (P = the largest candidate).
NnsBatch make_batch(const NnsInput& input, const CandidateSet& candidates);

class NnsNetworkImpl : public torch::nn::Module {
public:
    explicit NnsNetworkImpl(const NnsNetworkOptions& options);
    /// Scores [B, S]; higher: predicted to improve more. Padding subsets (all -1) get any value.
    torch::Tensor forward(const NnsBatch& batch);
    const NnsNetworkOptions& options() const { return options_; }

private:
    torch::Tensor convolve(std::size_t stage, const torch::Tensor& x);

    NnsNetworkOptions options_;
    torch::nn::Embedding curr_time_{nullptr};      ///< per step, where a current path is
    torch::nn::Embedding shortest_time_{nullptr};  ///< per step, where a shortest path is
    torch::nn::Embedding position_{nullptr};       ///< per cell
    torch::Tensor obstacle_;                       ///< added at blocked cells
    std::vector<torch::nn::Conv3d> convs_;         ///< per stage, over (T, rows, cols)
    std::vector<torch::nn::BatchNorm3d> norms_;
    std::vector<torch::nn::TransformerEncoderLayer> path_layers_;  ///< stages before the last
    torch::nn::MultiheadAttention last_attention_{nullptr};        ///< the last stage's path attention
    torch::nn::LayerNorm last_norm_{nullptr};
    torch::nn::Dropout last_dropout_{nullptr};
    torch::Tensor cls_;                            ///< the subset transformer's CLS token
    std::vector<torch::nn::TransformerEncoderLayer> subset_layers_;
    torch::nn::Linear out_{nullptr};
};
TORCH_MODULE(NnsNetwork);

/// The reference's pairwise hinge ranking loss with margin 1: the mean over every ordered pair
/// (i, j) of valid candidates of one state with labels[i] > labels[j] of relu(1 - (s_i - s_j)),
/// normalised as the reference (by B * S * (S - 1), counting each unordered pair twice).
/// scores, labels [B, S] float; valid [B, S] bool.
torch::Tensor pairwise_hinge_loss(const torch::Tensor& scores, const torch::Tensor& labels, const torch::Tensor& valid);

}  // namespace lnslab
