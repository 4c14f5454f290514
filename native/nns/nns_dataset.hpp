#pragma once
// Neural-LNS training data as `lnslab collect` writes it and `lnslab train nns` reads it: a
// compact little-endian binary file. A versioned header says what was collected (map, pooling,
// agents, how candidates were made and labelled); then records, each a tag, a payload length and
// the payload: a scene (its fixed input: shortest paths and obstacles, pooled), the samples of
// that scene (the pooled current paths, the candidates and their labels), and an end-of-scene
// mark. Records are appended and flushed one by one, so a killed collection keeps every sample it
// wrote; a record cut short at the end of the file is dropped on reading, with a warning.
//
// Layout (integers little-endian; strings are a uint16 length and bytes):
//   "LNSNNSDS" uint32 version, uint32 header length, header:
//     map name, int32 width, height, free cells, uint64 map hash, int32 space, time, cutoff,
//     int32 rows, cols, steps, int32 agents, uint8 setting (0 unified, 1 ori), uint16 strategy
//     count and names, int32 min size, max size, candidates, replanner name, int32 runs,
//     float64 run time cap
//   records: uint8 tag, uint32 payload length, payload:
//     'S' scene:  uint32 scene index, uint64 scene seed, uint16 shortest cells [agents x steps],
//                 uint8 obstacles [rows x cols]
//     'X' sample: uint32 scene index, uint32 iteration, uint16 path cells [agents x steps],
//                 uint16 candidates S, uint16 sizes [S], uint16 agent ids [sum of sizes],
//                 float32 labels [S]
//     'E' end:    uint32 scene index, uint32 samples of the scene

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "lnslab/base/status.hpp"
#include "lnslab/learn/candidates.hpp"
#include "lnslab/learn/map_identity.hpp"
#include "lnslab/learn/nns_input.hpp"
#include "lnslab/learn/nns_model.hpp"

namespace lnslab::native {

/// The dataset format version this lnslab reads and writes.
inline constexpr std::uint32_t kNnsDatasetVersion = 1;

/// What a collection is: the same for every scene and sample of a file.
struct NnsDatasetHeader {
    MapIdentity map;
    NnsPooling pooling;
    NnsDims dims;
    int agents = 0;
    NnsSetting setting = NnsSetting::kUnified;
    CandidateSource source;       ///< base strategies, sizes and candidates wanted per state
    std::string replanner = "pp";  ///< what labelled the candidates: "pp" or "pbs"
    int runs = 1;                 ///< replans per candidate, averaged into its label
    double run_time_cap = kCandidateReplanCap;  ///< CPU seconds per labelling replan
};

/// One scene: what its samples share.
struct NnsDatasetScene {
    std::uint64_t seed = 0;                     ///< its `lnslab gen scen --seed`
    std::vector<std::uint16_t> shortest_cells;  ///< agents x steps, pooled cells
    std::vector<std::uint8_t> obstacles;        ///< per pooled cell: 1 when blocked
    int samples = 0;                            ///< its samples in the file
    bool complete = false;                      ///< its end mark was written
};

/// One state of a scene with its candidates and their labels (measured improvements).
struct NnsSample {
    int scene = 0;  ///< index into NnsDataset::scenes
    int iteration = 0;
    std::vector<std::uint16_t> path_cells;  ///< agents x steps, pooled cells
    std::vector<std::uint32_t> offsets;     ///< candidate k's agents are agents[offsets[k], offsets[k + 1])
    std::vector<std::uint16_t> agents;      ///< each candidate's agent ids, ascending
    std::vector<float> labels;              ///< per candidate

    /// Number of candidates.
    int candidates() const { return static_cast<int>(labels.size()); }
    /// The agents of candidate k.
    std::span<const std::uint16_t> candidate(int k) const {
        const auto i = static_cast<std::size_t>(k);
        return std::span<const std::uint16_t>(agents).subspan(offsets[i], offsets[i + 1] - offsets[i]);
    }
};

/// A whole file in memory.
struct NnsDataset {
    NnsDatasetHeader header;
    std::vector<NnsDatasetScene> scenes;
    std::vector<NnsSample> samples;
    /// Bytes up to the end mark of the last complete scene (before any incomplete one): where a
    /// resumed collection continues.
    std::int64_t complete_bytes = 0;
    /// Scenes before the first incomplete one.
    int complete_scenes = 0;
    /// Why part of the file was dropped (a record cut short), or empty.
    std::string warning;
};

/// The header of a collection on `grid` (called `map_name`) of `agents` agents under `pooling`.
NnsDatasetHeader make_nns_dataset_header(const Grid& grid, const std::string& map_name, int agents, NnsPooling pooling);

/// OK when a file with header `other` can be read or written together with one of `first`:
/// same map, pooling, agents, setting, candidates and labelling; else what differs.
Status check_same_collection(const NnsDatasetHeader& first, const NnsDatasetHeader& other);

/// The file at `path`, or why not: unreadable, not a dataset (wrong magic), another version, a
/// header or record that does not fit its declared sizes (with its byte offset). A record cut
/// short at the end (a killed collection) is dropped and described in `warning`.
Result<NnsDataset> read_nns_dataset(const std::string& path);

/// Appends scenes and samples to a dataset file, flushing each record.
class NnsDatasetWriter {
public:
    /// A new file at `path` (replaced) with `header`. Fails when the pooled grid has more than
    /// 65535 cells, more than 65535 agents, or the file cannot be written.
    static Result<NnsDatasetWriter> create(const std::string& path, const NnsDatasetHeader& header);
    /// Continues `dataset`, read from `path`: the file is cut after its last complete scene
    /// (dataset.complete_bytes) and appended to; the next scene is dataset.complete_scenes.
    static Result<NnsDatasetWriter> resume(const std::string& path, const NnsDataset& dataset);

    NnsDatasetWriter(NnsDatasetWriter&& other) noexcept;
    NnsDatasetWriter& operator=(NnsDatasetWriter&&) = delete;
    ~NnsDatasetWriter();

    /// Starts the next scene: its seed and the fixed parts of `input` (shortest cells, obstacles).
    Status begin_scene(std::uint64_t seed, const NnsInput& input);
    /// Writes one sample of the current scene: the current paths of `input`, `candidates` and
    /// their `labels` (as many). Fails on more than 65535 candidates or agents in one.
    Status add_sample(int iteration, const NnsInput& input, const CandidateSet& candidates, std::span<const double> labels);
    /// Marks the current scene complete.
    Status end_scene();
    /// Scenes begun in the file so far (complete ones of a resumed file included).
    int scenes() const { return scene_; }

private:
    NnsDatasetWriter(std::FILE* file, std::string path, const NnsDatasetHeader& header, int scenes);
    Status write_record(char tag);
    // OK when `input` has the header's agents and pooled grid.
    Status check_input(const NnsInput& input) const;

    std::FILE* file_;
    std::string path_;
    NnsDatasetHeader header_;
    int scene_ = 0;          // scenes begun
    int scene_samples_ = 0;  // samples of the current scene
    std::vector<std::uint8_t> buffer_;
};

}  // namespace lnslab::native
