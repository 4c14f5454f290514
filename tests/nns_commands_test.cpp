// `lnslab collect`, `lnslab train nns` and `lnslab solve --strategy nns`, end to end with the
// real binary on the bundled 16x16 map: data, a tiny network trained a few steps, resumed, and
// an LNS that runs with it and ends with a valid solution (the training and solving tests only
// in builds with LibTorch).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "eval/eval_support.hpp"
#include "nns/nns_dataset.hpp"

#ifdef LNSLAB_HAS_TORCH
#include <nlohmann/json.hpp>

#include "lnslab/learn/nns_model.hpp"
#endif

namespace lnslab {
namespace {

using testing::run_lnslab;

std::string bundled_map() { return testing::bundled_maps() + "/lnslab-empty-16-16.map"; }

std::vector<std::string> collect_args(const std::string& out, int scenes) {
    return {"collect", "--map", bundled_map(), "--agents", "20", "--scenes", std::to_string(scenes), "--iterations", "3",
            "--candidates", "10", "--runs", "2", "--out", out};
}

TEST(CollectCommand, WritesLabelledCandidatesAlongTheRun) {
    testing::TempDir dir;
    const std::string data = dir.file("data.nns");
    ASSERT_EQ(run_lnslab(collect_args(data, 1), dir.file("log")), 0) << testing::read_file(dir.file("log"));
    Result<native::NnsDataset> read = native::read_nns_dataset(data);
    ASSERT_TRUE(read.is_ok()) << read.message();
    const native::NnsDataset& d = read.value();
    EXPECT_EQ(d.header.map.name, "lnslab-empty-16-16");
    EXPECT_EQ(d.header.agents, 20);
    EXPECT_EQ(d.header.source.strategies, std::vector<std::string>{"random-walk-prob"});
    EXPECT_EQ(d.header.source.min_size, 8);
    EXPECT_EQ(d.header.replanner, "pp");
    EXPECT_EQ(d.header.runs, 2);
    EXPECT_EQ(d.header.dims.cells(), 256);
    ASSERT_EQ(d.scenes.size(), 1u);
    EXPECT_EQ(d.scenes[0].seed, 1000u);
    EXPECT_TRUE(d.scenes[0].complete);
    ASSERT_EQ(d.samples.size(), 3u);
    for (const native::NnsSample& s : d.samples) {
        EXPECT_GE(s.candidates(), 2);
        EXPECT_LE(s.candidates(), 10);
        for (int k = 0; k < s.candidates(); ++k) EXPECT_LE(s.candidate(k).size(), 8u);
        // A label is a mean of 2 runs' integer improvements.
        for (const float label : s.labels) EXPECT_EQ(label * 2.0f, std::round(label * 2.0f));
    }
    EXPECT_EQ(d.samples[2].iteration, 3);
}

TEST(CollectCommand, ResumesAfterTheLastCompleteScene) {
    testing::TempDir dir;
    const std::string data = dir.file("data.nns");
    ASSERT_EQ(run_lnslab(collect_args(data, 1)), 0);
    const std::string one_scene = testing::read_file(data);
    std::vector<std::string> more = collect_args(data, 2);
    more.push_back("--resume");
    ASSERT_EQ(run_lnslab(more, dir.file("log")), 0) << testing::read_file(dir.file("log"));
    Result<native::NnsDataset> read = native::read_nns_dataset(data);
    ASSERT_TRUE(read.is_ok()) << read.message();
    ASSERT_EQ(read.value().scenes.size(), 2u);
    EXPECT_EQ(read.value().scenes[1].seed, 1001u);
    EXPECT_EQ(testing::read_file(data).substr(0, one_scene.size()), one_scene) << "the first scene is kept as it was";
    // A resume with other options is refused and leaves the file alone.
    std::vector<std::string> other = collect_args(data, 3);
    other[4] = "21";
    other.push_back("--resume");
    EXPECT_EQ(run_lnslab(other, dir.file("log")), 2);
    EXPECT_NE(testing::read_file(dir.file("log")).find("21 agents, not 20"), std::string::npos) << testing::read_file(dir.file("log"));
}

TEST(CollectCommand, OriLabelsByPbs) {
    testing::TempDir dir;
    const std::string data = dir.file("ori.nns");
    ASSERT_EQ(run_lnslab({"collect", "--map", bundled_map(), "--agents", "30", "--iterations", "2", "--candidates", "4", "--ori",
                          "--out", data},
                         dir.file("log")),
              0)
        << testing::read_file(dir.file("log"));
    Result<native::NnsDataset> read = native::read_nns_dataset(data);
    ASSERT_TRUE(read.is_ok()) << read.message();
    EXPECT_EQ(read.value().header.setting, NnsSetting::kOri);
    EXPECT_EQ(read.value().header.replanner, "pbs");
    EXPECT_EQ(read.value().header.runs, 1);
    EXPECT_EQ(read.value().header.source.strategies, std::vector<std::string>{"random-walk"});
    EXPECT_EQ(read.value().header.source.min_size, 25);
    EXPECT_EQ(read.value().samples.size(), 2u);
}

TEST(CollectCommand, RefusesContradictoryOptions) {
    testing::TempDir dir;
    const std::string log = dir.file("log");
    EXPECT_EQ(run_lnslab({"collect", "--map", bundled_map(), "--agents", "20", "--ori", "--strategy", "random", "--out", dir.file("d")}, log), 2);
    EXPECT_NE(testing::read_file(log).find("--ori fixes the strategy"), std::string::npos);
    EXPECT_EQ(run_lnslab({"collect", "--map", bundled_map(), "--agents", "20", "--ori", "--runs", "3", "--out", dir.file("d")}, log), 2);
    EXPECT_EQ(run_lnslab({"collect", "--map", bundled_map(), "--agents", "20", "--init", "nope", "--out", dir.file("d")}, log), 2);
    EXPECT_NE(testing::read_file(log).find("unknown initial solver"), std::string::npos);
    EXPECT_EQ(run_lnslab({"collect", "--map", dir.file("none.map"), "--agents", "20", "--out", dir.file("d")}, log), 2);
    EXPECT_EQ(run_lnslab({"collect", "--map", bundled_map(), "--agents", "20", "--advance", "model", "--out", dir.file("d")}, log), 2);
    EXPECT_NE(testing::read_file(log).find("--advance model needs --model"), std::string::npos);
    EXPECT_EQ(run_lnslab({"collect", "--map", bundled_map(), "--agents", "20", "--advance", "best", "--out", dir.file("d")}, log), 2);
}

#ifdef LNSLAB_HAS_TORCH

TEST(TrainNnsCommand, TrainsResumesAndTheModelSolves) {
    testing::TempDir dir;
    const std::string data = dir.file("data.nns");
    ASSERT_EQ(run_lnslab(collect_args(data, 2)), 0);
    const std::string model_path = dir.file("tiny-nns.json");
    const std::vector<std::string> train = {"train", "nns", "--data", data, "--out", model_path, "--widths", "2,2,4", "--batch", "2",
                                            "--validate-every", "2", "--threads", "1", "--seed", "3"};
    std::vector<std::string> first = train;
    first.insert(first.end(), {"--steps", "2"});
    ASSERT_EQ(run_lnslab(first, dir.file("log")), 0) << testing::read_file(dir.file("log"));
    EXPECT_TRUE(std::filesystem::exists(dir.file("tiny-nns.pt")));
    EXPECT_TRUE(std::filesystem::exists(dir.file("tiny-nns.ckpt")));
    std::vector<std::string> resumed = train;
    resumed.insert(resumed.end(), {"--steps", "4", "--resume"});
    ASSERT_EQ(run_lnslab(resumed, dir.file("log")), 0) << testing::read_file(dir.file("log"));
    EXPECT_NE(testing::read_file(dir.file("log")).find("resumed"), std::string::npos);

    Result<NnsModel> model = parse_nns_model(testing::read_file(model_path));
    ASSERT_TRUE(model.is_ok()) << model.message();
    const NnsTraining& t = model.value().training;
    EXPECT_EQ(model.value().weights_file, "tiny-nns.pt");
    EXPECT_EQ(model.value().widths, (std::vector<int>{2, 2, 4}));
    EXPECT_EQ(t.map.name, "lnslab-empty-16-16");
    EXPECT_EQ(t.agents, 20);
    EXPECT_EQ(t.runs, 2);
    EXPECT_EQ(t.scenes, 1);
    EXPECT_EQ(t.validation_scenes, 1);
    EXPECT_EQ(t.samples, 3);
    EXPECT_EQ(t.steps, 4);
    EXPECT_TRUE(t.best_step == 2 || t.best_step == 4) << t.best_step;
    EXPECT_GE(t.validation_rank, 1.0);
    EXPECT_LE(t.validation_rank, 10.0);
    EXPECT_EQ(t.seed, 3u);
    EXPECT_GT(t.seconds, 0.0);
    EXPECT_NE(t.command.find("train nns"), std::string::npos);

    // Solving with it, from another folder: the weights are found beside the sidecar.
    const std::string result = dir.file("result.json");
    ASSERT_EQ(run_lnslab({"solve", "--map", bundled_map(), "--scen", testing::bundled_maps() + "/lnslab-empty-16-16-1.scen",
                          "--agents", "20", "--strategy", "nns", "--model", model_path, "--max-iterations", "5", "--out", result},
                         dir.file("log")),
              0)
        << testing::read_file(dir.file("log"));
    const nlohmann::json report = nlohmann::json::parse(testing::read_file(result));
    EXPECT_EQ(report.dump().find("\"nns\"") != std::string::npos, true) << report.dump();

    // A model for another map is refused, naming the file.
    EXPECT_EQ(run_lnslab({"solve", "--map", testing::bundled_maps() + "/lnslab-random-32-32-15.map", "--scen",
                          testing::bundled_maps() + "/lnslab-random-32-32-15-1.scen", "--agents", "20", "--strategy", "nns",
                          "--model", model_path, "--max-iterations", "5"},
                         dir.file("log")),
              2);
    EXPECT_NE(testing::read_file(dir.file("log")).find("tiny-nns.json"), std::string::npos) << testing::read_file(dir.file("log"));

    // Measured on a fresh scene along its own picks: the data of the states it visits, and its ranks.
    const std::string along = dir.file("along.nns");
    std::vector<std::string> measure = collect_args(along, 1);
    measure.insert(measure.end(), {"--first-seed", "5000", "--model", model_path, "--advance", "model"});
    ASSERT_EQ(run_lnslab(measure, dir.file("log")), 0) << testing::read_file(dir.file("log"));
    const std::string printed = testing::read_file(dir.file("log"));
    EXPECT_NE(printed.find("model's pick: mean rank"), std::string::npos) << printed;
    Result<native::NnsDataset> collected = native::read_nns_dataset(along);
    ASSERT_TRUE(collected.is_ok()) << collected.message();
    // Every state written is ranked (the scene may end early: no delay left to remove).
    const std::size_t states = collected.value().samples.size();
    EXPECT_GE(states, 1u);
    EXPECT_NE(printed.find("over " + std::to_string(states) + " states"), std::string::npos) << printed;
    EXPECT_EQ(collected.value().scenes[0].seed, 5000u);
    // Candidates of another strategy than the model ranks are refused.
    std::vector<std::string> other = collect_args(dir.file("other.nns"), 1);
    other.insert(other.end(), {"--strategy", "random", "--model", model_path});
    EXPECT_EQ(run_lnslab(other, dir.file("log")), 2);
    EXPECT_NE(testing::read_file(dir.file("log")).find("the model ranks candidates of random-walk-prob M 8"), std::string::npos)
        << testing::read_file(dir.file("log"));
}

// LibTorch is a plugin: lnslab itself does not link it (every other run would pay its start-up),
// and a copy of lnslab elsewhere still finds the plugin where the build put it.
TEST(TorchPlugin, LoadedOnlyByTheCommandsThatNeedIt) {
    testing::TempDir dir;
    ASSERT_EQ(std::system(("ldd " + std::string(LNSLAB_CLI) + " > " + dir.file("ldd")).c_str()), 0);
    const std::string libraries = testing::read_file(dir.file("ldd"));
    EXPECT_EQ(libraries.find("libtorch"), std::string::npos) << libraries;
    EXPECT_EQ(libraries.find("libc10"), std::string::npos) << libraries;

    const std::string copy = dir.file("lnslab");
    std::filesystem::copy_file(LNSLAB_CLI, copy);
    const std::string command = copy + " train nns --data " + dir.file("missing.nns") + " --out " + dir.file("m.json") + " > " +
                                dir.file("log") + " 2>&1";
    EXPECT_NE(std::system(command.c_str()), 0);
    const std::string log = testing::read_file(dir.file("log"));
    EXPECT_EQ(log.find("LibTorch"), std::string::npos) << log;  // it got as far as reading the data
    EXPECT_NE(log.find("missing.nns"), std::string::npos) << log;
}

#else

TEST(TrainNnsCommand, SaysTheBuildHasNoLibTorch) {
    testing::TempDir dir;
    EXPECT_EQ(run_lnslab({"train", "nns", "--data", dir.file("d"), "--out", dir.file("m.json")}, dir.file("log")), 2);
    EXPECT_NE(testing::read_file(dir.file("log")).find("without LibTorch"), std::string::npos);
}

#endif

}  // namespace
}  // namespace lnslab
