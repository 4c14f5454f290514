#pragma once
/// @file svm_model.hpp
/// A trained SVM-LNS ranking model: a linear function of the 128 normalised neighborhood features
/// (svm_features.hpp) with what it was trained on. Models travel as JSON text; the core parses
/// and writes the text, front ends read and write the files.
///
/// Format (version 1):
///     {"format": "lnslab-svm-model", "version": 1, "setting": "unified" | "ori",
///      "features": 128, "normalisation": "per-query min-max", "weights": [128 numbers],
///      "training": {"map": name, "map_width": W, "map_height": H, "map_free_cells": F,
///                   "map_hash": 16 hex digits, "agents": N, "base_strategies": [names],
///                   "min_size": a, "max_size": b, "candidates": k, "runs": r, "scenes": s,
///                   "validation_scenes": v, "iterations": i, "best_iteration": j,
///                   "validation_rank": x, "c": C, "seed": n, "seconds": t, "cpu_seconds": u,
///                   "command": text}}
/// Members not listed are ignored.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lnslab/base/status.hpp"
#include "lnslab/learn/candidates.hpp"
#include "lnslab/learn/map_identity.hpp"
#include "lnslab/search/grid.hpp"

namespace lnslab {

/// The model format version this lnslab reads and writes.
inline constexpr int kSvmModelVersion = 1;

/// How a model's candidates were made: the paper's unified setting (one base strategy and size
/// per map) or Huang et al.'s (random-walk or intersection, sizes 5..16), used by ori-svm.
enum class SvmSetting { kUnified, kOri };

/// Name of a setting in model files: unified, ori.
std::string_view svm_setting_name(SvmSetting setting);

/// The candidate source of Huang et al.'s setting: random-walk or intersection with equal
/// probability, sizes uniform in [5, 16], 20 candidates.
CandidateSource ori_candidate_source();

/// Where and how a model was trained.
struct SvmTraining {
    MapIdentity map;
    int agents = 0;
    CandidateSource source;     ///< base strategies, sizes and candidates per state
    int runs = 0;               ///< PP replans per candidate for its label
    int scenes = 0;             ///< training scenes
    int validation_scenes = 0;
    int iterations = 0;         ///< training iterations run
    int best_iteration = 0;     ///< the iteration whose model this is (1-based)
    double validation_rank = 0.0;  ///< its average rank of the predicted best on validation
    double c = 0.0;             ///< the SVM's regularisation constant
    std::uint64_t seed = 0;
    double seconds = 0.0;       ///< training wall time
    double cpu_seconds = 0.0;   ///< training CPU time
    std::string command;        ///< the command that trained it
};

/// A trained ranking model.
struct SvmModel {
    SvmSetting setting = SvmSetting::kUnified;
    std::vector<double> weights;  ///< kNeighborhoodFeatureCount of them
    SvmTraining training;
};

/// The model in `text`, or why `text` is not one: not JSON (with line and column), not an lnslab
/// SVM model, another format version, a wrong number of weights, a missing or malformed member
/// (named).
Result<SvmModel> parse_svm_model(std::string_view text);

/// `model` as JSON text that parse_svm_model() reads back exactly (numbers in 17 digits).
std::string write_svm_model(const SvmModel& model);

/// The model's score of one row of normalised features: the dot product with its weights.
double svm_score(std::span<const double> weights, std::span<const double> features);

}  // namespace lnslab
