// The Neural-LNS dataset file of `lnslab collect`: a round trip, the refusals, a killed
// collection's partial tail, and the cut a resumed collection continues from.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "eval/eval_support.hpp"
#include "lnslab/learn/nns_input.hpp"
#include "nns/nns_dataset.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

using native::NnsDataset;
using native::NnsDatasetHeader;
using native::NnsDatasetWriter;
using native::read_nns_dataset;

const std::vector<std::string> kRows = {"......", ".@@...", "......", "...@..", "......"};

Instance tiny_instance() {
    Result<Instance> made = testing::instance_from_rows(kRows, {{0, 0, 5, 4}, {5, 0, 0, 4}, {2, 2, 4, 0}});
    EXPECT_TRUE(made.is_ok()) << made.message();
    return std::move(made).value();
}

NnsDatasetHeader tiny_header(const Instance& instance) {
    NnsDatasetHeader h = native::make_nns_dataset_header(instance.grid(), "tiny", instance.agent_count(), NnsPooling{1, 1, 12});
    h.source = {{"random-walk"}, 2, 2, 4};
    h.runs = 3;
    return h;
}

CandidateSet candidates(std::vector<std::vector<int>> sets) {
    CandidateSet out;
    for (const std::vector<int>& s : sets) out.add(s, "random-walk");
    return out;
}

std::string file_bytes(const std::string& path) { return testing::read_file(path); }

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Writes two scenes (two samples, then one) and returns the builder's inputs per sample.
struct Written {
    std::vector<std::vector<std::int32_t>> paths;
    std::vector<std::int32_t> shortest;
    std::vector<std::uint8_t> obstacles;
};

Written write_two_scenes(const std::string& path, const Instance& instance) {
    Result<NnsDatasetWriter> writer = NnsDatasetWriter::create(path, tiny_header(instance));
    EXPECT_TRUE(writer.is_ok()) << writer.message();
    NnsInputBuilder builder(instance, NnsPooling{1, 1, 12});
    Written w;
    w.shortest = builder.input().shortest_cells;
    w.obstacles = builder.input().obstacles;
    Solution solution;
    for (int a = 0; a < instance.agent_count(); ++a) {
        // Every agent still on its start: any state will do.
        solution.push_back({instance.agent(a).start});
    }
    EXPECT_TRUE(writer.value().begin_scene(1000, builder.input()).is_ok());
    builder.set_state(solution);
    w.paths.push_back(builder.input().path_cells);
    const std::vector<double> labels1 = {1.5, -2.0, 0.0};
    EXPECT_TRUE(writer.value().add_sample(1, builder.input(), candidates({{0, 2}, {1}, {0, 1, 2}}), labels1).is_ok());
    const std::vector<double> labels2 = {3.0, 0.25};
    EXPECT_TRUE(writer.value().add_sample(2, builder.input(), candidates({{1, 2}, {0}}), labels2).is_ok());
    EXPECT_TRUE(writer.value().end_scene().is_ok());
    EXPECT_TRUE(writer.value().begin_scene(1001, builder.input()).is_ok());
    w.paths.push_back(builder.input().path_cells);
    const std::vector<double> labels3 = {7.0};
    EXPECT_TRUE(writer.value().add_sample(1, builder.input(), candidates({{2}}), labels3).is_ok());
    EXPECT_TRUE(writer.value().end_scene().is_ok());
    return w;
}

TEST(NnsDataset, RoundTrip) {
    testing::TempDir dir;
    const Instance instance = tiny_instance();
    const std::string path = dir.file("data.nns");
    const Written w = write_two_scenes(path, instance);
    Result<NnsDataset> read = read_nns_dataset(path);
    ASSERT_TRUE(read.is_ok()) << read.message();
    const NnsDataset& d = read.value();
    EXPECT_TRUE(d.warning.empty());
    EXPECT_TRUE(native::check_same_collection(tiny_header(instance), d.header).is_ok());
    EXPECT_EQ(d.header.map.name, "tiny");
    EXPECT_EQ(d.header.dims.rows, 5);
    EXPECT_EQ(d.header.dims.cols, 6);
    EXPECT_EQ(d.header.dims.steps, 12);
    EXPECT_EQ(d.header.runs, 3);
    EXPECT_EQ(d.header.source.strategies, std::vector<std::string>{"random-walk"});
    ASSERT_EQ(d.scenes.size(), 2u);
    EXPECT_EQ(d.scenes[0].seed, 1000u);
    EXPECT_EQ(d.scenes[1].seed, 1001u);
    EXPECT_TRUE(d.scenes[0].complete && d.scenes[1].complete);
    EXPECT_EQ(d.complete_scenes, 2);
    EXPECT_EQ(d.complete_bytes, static_cast<std::int64_t>(std::filesystem::file_size(path)));
    EXPECT_EQ(std::vector<std::int32_t>(d.scenes[0].shortest_cells.begin(), d.scenes[0].shortest_cells.end()), w.shortest);
    EXPECT_EQ(d.scenes[0].obstacles, w.obstacles);
    EXPECT_EQ(std::count(w.obstacles.begin(), w.obstacles.end(), 1), 3);
    ASSERT_EQ(d.samples.size(), 3u);
    const native::NnsSample& s = d.samples[0];
    EXPECT_EQ(s.scene, 0);
    EXPECT_EQ(s.iteration, 1);
    EXPECT_EQ(std::vector<std::int32_t>(s.path_cells.begin(), s.path_cells.end()), w.paths[0]);
    ASSERT_EQ(s.candidates(), 3);
    EXPECT_EQ(std::vector<std::uint16_t>(s.candidate(0).begin(), s.candidate(0).end()), (std::vector<std::uint16_t>{0, 2}));
    EXPECT_EQ(std::vector<std::uint16_t>(s.candidate(2).begin(), s.candidate(2).end()), (std::vector<std::uint16_t>{0, 1, 2}));
    EXPECT_EQ(s.labels, (std::vector<float>{1.5f, -2.0f, 0.0f}));
    EXPECT_EQ(d.samples[1].iteration, 2);
    EXPECT_EQ(d.samples[1].labels, (std::vector<float>{3.0f, 0.25f}));
    EXPECT_EQ(d.samples[2].scene, 1);
    EXPECT_EQ(d.samples[2].labels, (std::vector<float>{7.0f}));
}

TEST(NnsDataset, TruncatedTailDropsThePartialSampleWithAWarning) {
    testing::TempDir dir;
    const Instance instance = tiny_instance();
    const std::string path = dir.file("data.nns");
    write_two_scenes(path, instance);
    const std::string bytes = file_bytes(path);
    // Cut inside the last scene's end mark, then inside its sample: that scene is incomplete.
    for (const std::size_t cut : {std::size_t{3}, std::size_t{12}, std::size_t{30}}) {
        write_bytes(path, bytes.substr(0, bytes.size() - cut));
        Result<NnsDataset> read = read_nns_dataset(path);
        ASSERT_TRUE(read.is_ok()) << read.message();
        EXPECT_NE(read.value().warning.find("cut short"), std::string::npos) << cut;
        EXPECT_EQ(read.value().complete_scenes, 1) << cut;
        EXPECT_FALSE(read.value().scenes.back().complete);
    }
    // Cut in the middle of the last sample: it is dropped, the first scene's two are kept.
    write_bytes(path, bytes.substr(0, bytes.size() - 30));
    Result<NnsDataset> read = read_nns_dataset(path);
    ASSERT_TRUE(read.is_ok());
    EXPECT_EQ(read.value().samples.size(), 2u);
    EXPECT_EQ(read.value().scenes.size(), 2u);
}

TEST(NnsDataset, ResumeCutsTheIncompleteSceneAndAppends) {
    testing::TempDir dir;
    const Instance instance = tiny_instance();
    const std::string path = dir.file("data.nns");
    write_two_scenes(path, instance);
    const std::string bytes = file_bytes(path);
    write_bytes(path, bytes.substr(0, bytes.size() - 12));
    Result<NnsDataset> cut = read_nns_dataset(path);
    ASSERT_TRUE(cut.is_ok());
    {
        Result<NnsDatasetWriter> writer = NnsDatasetWriter::resume(path, cut.value());
        ASSERT_TRUE(writer.is_ok()) << writer.message();
        EXPECT_EQ(writer.value().scenes(), 1);
        NnsInputBuilder builder(instance, NnsPooling{1, 1, 12});
        ASSERT_TRUE(writer.value().begin_scene(1005, builder.input()).is_ok());
        ASSERT_TRUE(writer.value().end_scene().is_ok());
    }
    Result<NnsDataset> read = read_nns_dataset(path);
    ASSERT_TRUE(read.is_ok()) << read.message();
    EXPECT_TRUE(read.value().warning.empty());
    ASSERT_EQ(read.value().scenes.size(), 2u);
    EXPECT_EQ(read.value().scenes[1].seed, 1005u);
    EXPECT_EQ(read.value().samples.size(), 2u);
    EXPECT_EQ(read.value().complete_scenes, 2);
}

TEST(NnsDataset, RefusesWhatIsNotADatasetOfThisVersion) {
    testing::TempDir dir;
    const Instance instance = tiny_instance();
    const std::string path = dir.file("data.nns");
    write_two_scenes(path, instance);
    const std::string bytes = file_bytes(path);

    EXPECT_NE(read_nns_dataset(dir.file("missing.nns")).message().find("cannot read"), std::string::npos);
    write_bytes(path, "{\"format\": \"lnslab-nns-model\"}");
    EXPECT_NE(read_nns_dataset(path).message().find("not an lnslab Neural-LNS dataset"), std::string::npos);
    std::string other_version = bytes;
    other_version[8] = 7;
    write_bytes(path, other_version);
    EXPECT_NE(read_nns_dataset(path).message().find("version 7"), std::string::npos);
    write_bytes(path, bytes.substr(0, 30));
    EXPECT_NE(read_nns_dataset(path).message().find("truncated header"), std::string::npos);
    // An unknown record tag right after the header.
    std::string unknown = bytes;
    const std::size_t first_record = 16 + (static_cast<unsigned char>(bytes[12]) | static_cast<unsigned char>(bytes[13]) << 8);
    unknown[first_record] = 'Q';
    write_bytes(path, unknown);
    EXPECT_NE(read_nns_dataset(path).message().find("unknown record"), std::string::npos);
    // A cell outside the pooled grid in the first scene's shortest paths.
    std::string bad_cell = bytes;
    bad_cell[first_record + 5 + 12] = static_cast<char>(0xff);
    bad_cell[first_record + 5 + 13] = static_cast<char>(0xff);
    write_bytes(path, bad_cell);
    EXPECT_NE(read_nns_dataset(path).message().find("outside the pooled grid"), std::string::npos);
}

TEST(NnsDataset, RefusesMismatchedCollectionsAndTooLargeGrids) {
    const Instance instance = tiny_instance();
    const NnsDatasetHeader h = tiny_header(instance);
    NnsDatasetHeader other_map = h;
    other_map.map.hash ^= 1;
    other_map.map.name = "elsewhere";
    EXPECT_NE(native::check_same_collection(h, other_map).message().find("map 'elsewhere'"), std::string::npos);
    NnsDatasetHeader other_agents = h;
    other_agents.agents = 4;
    EXPECT_NE(native::check_same_collection(h, other_agents).message().find("4 agents"), std::string::npos);
    NnsDatasetHeader other_source = h;
    other_source.source.min_size = other_source.source.max_size = 9;
    EXPECT_NE(native::check_same_collection(h, other_source).message().find("M 9"), std::string::npos);
    NnsDatasetHeader other_labels = h;
    other_labels.replanner = "pbs";
    other_labels.runs = 1;
    EXPECT_NE(native::check_same_collection(h, other_labels).message().find("pbs"), std::string::npos);

    testing::TempDir dir;
    const Grid big = testing::grid_from_rows(std::vector<std::string>(256, std::string(256, '.')));
    const NnsDatasetHeader unpooled = native::make_nns_dataset_header(big, "big", 10, NnsPooling{1, 1, 48});
    Result<NnsDatasetWriter> refused = NnsDatasetWriter::create(dir.file("big.nns"), unpooled);
    ASSERT_FALSE(refused.is_ok());
    EXPECT_NE(refused.message().find("65535"), std::string::npos);
    const NnsDatasetHeader pooled = native::make_nns_dataset_header(big, "big", 10, NnsPooling{4, 4, 216});
    EXPECT_TRUE(NnsDatasetWriter::create(dir.file("big.nns"), pooled).is_ok());
}

}  // namespace
}  // namespace lnslab
