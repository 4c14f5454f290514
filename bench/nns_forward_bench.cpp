// lnslab-nns-bench: one Neural-LNS prediction (make_batch + forward pass, 100 candidates) on the
// pooled grids of empty-32-32 (400 agents, 48 steps) and den520d (700 agents, 65 x 65 cells, 55
// steps), at the reference widths and smaller ones, on one LibTorch thread as LNS runs it. The
// timing does not depend on where the agents are, so the states are random walks on the pooled
// grid; the weights are the untrained initial ones.

#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <algorithm>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "lnslab/base/rng.hpp"
#include "nns/nns_network.hpp"

namespace lnslab::bench {
namespace {

constexpr int kCandidates = 100;

struct PooledMap {
    const char* name;
    NnsDims dims;
    int agents;
};

// One agent-major table of random walks (wait or move to a 4-neighbour each step).
std::vector<std::int32_t> random_walks(const NnsDims& dims, int agents, Rng& rng) {
    std::vector<std::int32_t> cells;
    cells.reserve(static_cast<std::size_t>(agents) * static_cast<std::size_t>(dims.steps));
    for (int a = 0; a < agents; ++a) {
        int row = rng.between(0, dims.rows - 1);
        int col = rng.between(0, dims.cols - 1);
        for (int t = 0; t < dims.steps; ++t) {
            cells.push_back(row * dims.cols + col);
            switch (rng.between(0, 4)) {
                case 0: row = std::min(row + 1, dims.rows - 1); break;
                case 1: row = std::max(row - 1, 0); break;
                case 2: col = std::min(col + 1, dims.cols - 1); break;
                case 3: col = std::max(col - 1, 0); break;
                default: break;
            }
        }
    }
    return cells;
}

NnsInput random_state(const PooledMap& map, Rng& rng) {
    NnsInput input;
    input.dims = map.dims;
    input.agents = map.agents;
    input.path_cells = random_walks(map.dims, map.agents, rng);
    input.shortest_cells = random_walks(map.dims, map.agents, rng);
    for (int c = 0; c < map.dims.cells(); ++c) input.obstacles.push_back(rng.chance(0.2) ? 1 : 0);
    return input;
}

// 100 distinct candidates of `size` distinct agents.
CandidateSet random_candidates(int agents, int size, Rng& rng) {
    std::vector<int> ids(static_cast<std::size_t>(agents));
    for (int a = 0; a < agents; ++a) ids[static_cast<std::size_t>(a)] = a;
    CandidateSet out;
    while (out.size() < kCandidates) {
        rng.shuffle(std::span<int>(ids));
        std::vector<int> chosen(ids.begin(), ids.begin() + size);
        std::sort(chosen.begin(), chosen.end());
        out.add(chosen, "random");
    }
    return out;
}

void forward_pass(benchmark::State& state, PooledMap map, std::vector<int> widths, int size) {
    torch::manual_seed(1);
    Rng rng(1);
    NnsNetworkOptions options;
    options.dims = map.dims;
    options.widths = widths;
    NnsNetwork network(options);
    network->eval();
    const NnsInput input = random_state(map, rng);
    const CandidateSet candidates = random_candidates(map.agents, size, rng);
    torch::NoGradGuard no_grad;
    for (auto _ : state) {
        const torch::Tensor scores = network->forward(make_batch(input, candidates));
        benchmark::DoNotOptimize(scores.data_ptr<float>());
    }
    const std::vector<torch::Tensor> parameters = network->parameters();
    state.counters["parameters"] = static_cast<double>(
        std::accumulate(parameters.begin(), parameters.end(), std::int64_t{0},
                        [](std::int64_t sum, const torch::Tensor& p) { return sum + p.numel(); }));
}

std::string joined(const std::vector<int>& widths) {
    std::string text;
    for (int w : widths) text += (text.empty() ? "" : "-") + std::to_string(w);
    return text;
}

}  // namespace
}  // namespace lnslab::bench

int main(int argc, char** argv) {
    using namespace lnslab::bench;
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    torch::set_num_threads(1);
    const PooledMap maps[] = {{"empty-32-32", {32, 32, 48}, 400}, {"den520d", {65, 65, 55}, 700}};
    const std::vector<std::vector<int>> widths = {{16, 16, 32, 64, 128}, {8, 8, 16, 32, 64}, {4, 4, 8, 16, 32}};
    for (const PooledMap& map : maps) {
        for (const auto& w : widths) {
            for (int size : {8, 16, 32}) {
                const std::string name = std::string("nns_forward/") + map.name + "/w" + joined(w) + "/size" +
                                         std::to_string(size);
                benchmark::RegisterBenchmark(name.c_str(), forward_pass, map, w, size)
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            }
        }
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
