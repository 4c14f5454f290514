#pragma once
/// @file nns_model.hpp
/// The description of a trained Neural-LNS model: a JSON sidecar beside the network's weights
/// (LibTorch's own serialisation, which only a native front end reads). The core parses and
/// writes the sidecar text; front ends read and write the files.
///
/// Format (version 1):
///     {"format": "lnslab-nns-model", "version": 1, "setting": "unified" | "ori",
///      "weights_file": file name beside the sidecar,
///      "pooling": {"space": s, "time": tau, "cutoff": c},
///      "widths": [w0, w1, ...], "heads": h, "subset_layers": l,
///      "diversity": "at-most" | "below" | "none",
///      "training": {"map": name, "map_width": W, "map_height": H, "map_free_cells": F,
///                   "map_hash": 16 hex digits, "agents": N, "base_strategies": [names],
///                   "min_size": a, "max_size": b, "candidates": k, "runs": r, "scenes": s,
///                   "validation_scenes": v, "samples": n, "steps": i, "best_step": j,
///                   "validation_rank": x, "seed": n, "seconds": t, "cpu_seconds": u,
///                   "command": text}}
/// Members not listed are ignored.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lnslab/base/status.hpp"
#include "lnslab/learn/candidates.hpp"
#include "lnslab/learn/map_identity.hpp"
#include "lnslab/learn/nns_input.hpp"
#include "lnslab/search/grid.hpp"

namespace lnslab {

/// The sidecar format version this lnslab reads and writes.
inline constexpr int kNnsModelVersion = 1;

/// How a model's candidates are made: the paper's unified setting (the best rule-based strategy
/// and size of the map, PP replanning) or Yan & Wu's (`ori-nns`: per map random or random-walk
/// with a fixed size, PBS replanning).
enum class NnsSetting { kUnified, kOri };

/// Name of a setting in sidecars: unified, ori.
std::string_view nns_setting_name(NnsSetting setting);

/// Candidates Neural-LNS proposes and scores per state (Yan & Wu's and the benchmark's 100); the
/// nns-candidates option's default says the same.
inline constexpr int kNnsCandidates = 100;
/// The reference network's attention heads and subset transformer layers.
inline constexpr int kNnsHeads = 2;
inline constexpr int kNnsSubsetLayers = 3;

/// The candidate source of Yan & Wu's setting on the map called `map_name`: random, size 50 on
/// empty-32-32; random-walk, size 10 on ost003d; random-walk, size 25 on every other map;
/// kNnsCandidates candidates.
CandidateSource ori_nns_candidate_source(std::string_view map_name);

/// Which candidates the diversity filter keeps, against a threshold drawn from the candidates'
/// selection counts: `at-most` (<=, Yan & Wu's code) or `below` (<, the benchmark's code, which
/// can drop every candidate and then falls back to the first one proposed); `none` keeps every
/// candidate (an ablation: the network's argmax alone).
enum class NnsDiversity { kAtMost, kBelow, kNone };

/// Where and how a model was trained.
struct NnsTraining {
    MapIdentity map;
    int agents = 0;
    CandidateSource source;   ///< base strategies, sizes and candidates per state
    int runs = 0;             ///< replans per candidate for its label
    int scenes = 0;           ///< training scenes
    int validation_scenes = 0;
    std::int64_t samples = 0;  ///< training states
    std::int64_t steps = 0;    ///< optimiser steps run
    std::int64_t best_step = 0;  ///< the step whose weights these are
    double validation_rank = 0.0;  ///< their average rank of the predicted best on validation
    std::uint64_t seed = 0;
    double seconds = 0.0;      ///< training wall time
    double cpu_seconds = 0.0;  ///< training CPU time
    std::string command;       ///< the command that trained it
};

/// A trained network's description.
struct NnsModel {
    NnsSetting setting = NnsSetting::kUnified;
    std::string weights_file;        ///< beside the sidecar
    NnsPooling pooling;
    std::vector<int> widths;         ///< channels of the input embedding, then per stage
    int heads = 0;                   ///< attention heads
    int subset_layers = 0;           ///< layers of the subset transformer
    NnsDiversity diversity = NnsDiversity::kAtMost;
    NnsTraining training;
};

/// The model in `text`, or why `text` is not one: not JSON (with line and column), not an lnslab
/// NNS sidecar, another format version, a missing or malformed member (named), or an "ori" model
/// whose candidates are not ori_nns_candidate_source() of its map.
Result<NnsModel> parse_nns_model(std::string_view text);

/// Ok when `model` was trained in `setting` on `grid`'s map, else why not (the strategy each
/// setting is for, or check_map_identity's reason).
Status check_nns_model(const NnsModel& model, NnsSetting setting, const Grid& grid);

/// `model` as JSON text that parse_nns_model() reads back exactly.
std::string write_nns_model(const NnsModel& model);

}  // namespace lnslab
