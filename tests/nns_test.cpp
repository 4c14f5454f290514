// The portable half of Neural-LNS: pooled input, the model sidecar, the diversity filter and the
// nns / ori-nns strategies with a fake network runtime (no LibTorch here).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "learn/diversity_filter.hpp"
#include "learn/nns_strategy.hpp"
#include "lnslab/learn/neural_runtime.hpp"
#include "lnslab/learn/nns_input.hpp"
#include "lnslab/learn/nns_model.hpp"
#include "lnslab/check/validator.hpp"
#include "lnslab/learn/ranking.hpp"
#include "lnslab/lns/lns.hpp"
#include "lnslab/lns/session.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lns_fixture.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

Grid open_grid(int width, int height) {
    return Grid(width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height, 1));
}

struct DimsCase {
    const char* map;
    int width;
    int height;
    NnsDims dims;
};

TEST(NnsInput, TheReferenceMapsPoolToTheReferenceGrids) {
    const DimsCase cases[] = {
        {"empty-32-32", 32, 32, {32, 32, 48}},
        {"random-32-32-20", 32, 32, {32, 32, 48}},
        {"warehouse-10-20-10-2-1", 161, 63, {63, 161, 49}},
        {"ost003d", 194, 194, {49, 49, 49}},
        {"den520d", 256, 257, {65, 65, 55}},
        {"Paris_1_256", 256, 256, {65, 65, 55}},
    };
    for (const DimsCase& c : cases) {
        const Grid grid = open_grid(c.width, c.height);
        const NnsDims d = nns_dims(grid, default_nns_pooling(grid, c.map));
        EXPECT_EQ(d.rows, c.dims.rows) << c.map;
        EXPECT_EQ(d.cols, c.dims.cols) << c.map;
        EXPECT_EQ(d.steps, c.dims.steps) << c.map;
    }
    // Maps of their own: no pooling up to 64 x 64, else 4; cutoff 1.5 (W + H) up to a multiple of time.
    const NnsPooling small = default_nns_pooling(open_grid(20, 30), "mine");
    EXPECT_EQ(small.space, 1);
    EXPECT_EQ(small.time, 1);
    EXPECT_EQ(small.cutoff, 75);
    const NnsPooling large = default_nns_pooling(open_grid(100, 70), "mine");
    EXPECT_EQ(large.space, 4);
    EXPECT_EQ(large.time, 4);
    EXPECT_EQ(large.cutoff, 256);  // 255 rounded up
}

TEST(NnsInput, PathsPoolIntoBankersBinsTheLastStepWinsAndAgentsWaitAtTheirGoals) {
    // Agent 0 walks row 0 from column 0 to 10; agent 1 takes two steps on row 1.
    Result<Instance> made = testing::instance_from_rows({"............", "............"}, {{0, 0, 10, 0}, {0, 1, 2, 1}});
    ASSERT_TRUE(made.is_ok()) << made.message();
    const Instance& instance = made.value();
    const Solution solution{{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, {12, 13, 14}};

    // time 2, cutoff 8: 5 bins; steps 0,1 -> 0; 2 -> 1; 3,4,5 -> 2; 6 -> 3; 7,8,9 -> 4; 10 is cut.
    NnsInputBuilder time_only(instance, {1, 2, 8});
    time_only.set_state(solution);
    const NnsInput& a = time_only.input();
    EXPECT_EQ(a.dims.rows, 2);
    EXPECT_EQ(a.dims.cols, 12);
    ASSERT_EQ(a.dims.steps, 5);
    EXPECT_EQ(a.agents, 2);
    EXPECT_EQ(a.path_cells, (std::vector<std::int32_t>{1, 2, 5, 6, 9, 13, 14, 14, 14, 14}));

    // Space 2 as well: 2 x 7 cells; row 1 rounds to 0 (half to even), column c to round(c / 2).
    NnsInputBuilder pooled(instance, {2, 2, 8});
    pooled.set_state(solution);
    const NnsInput& b = pooled.input();
    EXPECT_EQ(b.dims.rows, 2);
    EXPECT_EQ(b.dims.cols, 7);
    EXPECT_EQ(b.path_cells, (std::vector<std::int32_t>{0, 1, 2, 3, 4, 0, 1, 1, 1, 1}));
    EXPECT_EQ(nns_cell(instance.grid(), {2, 2, 8}, b.dims, instance.grid().vertex(0, 3)), 2);  // 1.5 -> 2
    EXPECT_EQ(nns_cell(instance.grid(), {2, 2, 8}, b.dims, instance.grid().vertex(0, 11)), 6);  // 5.5 -> 6

    // A new state replaces the old one in place.
    pooled.set_state({{0, 1}, {12}});
    EXPECT_EQ(b.path_cells, (std::vector<std::int32_t>{0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
}

TEST(NnsInput, ShortestPathsPreferRightThenDownThenLeftThenUp) {
    Result<Instance> made =
        testing::instance_from_rows({"...", "...", "..."}, {{0, 0, 2, 2}, {0, 2, 2, 0}, {2, 1, 1, 0}});
    ASSERT_TRUE(made.is_ok()) << made.message();
    const NnsInputBuilder builder(made.value(), {1, 1, 6});
    // (0,0) -> (2,2): right, right, down, down.  (2,0) -> (0,2): right, right, up, up.
    // (1,2) -> (0,1): left (before up), then up.  Goals held to the last step.
    EXPECT_EQ(builder.input().shortest_cells,
              (std::vector<std::int32_t>{0, 1, 2, 5, 8, 8, 6, 7, 8, 5, 2, 2, 5, 4, 1, 1, 1, 1}));
}

TEST(NnsInput, ObstaclesPoolWithThePathsCellMapping) {
    Result<Instance> made = testing::instance_from_rows({"....", ".@..", "....", "...@"}, {{0, 0, 2, 0}});
    ASSERT_TRUE(made.is_ok()) << made.message();
    const NnsInputBuilder pooled(made.value(), {2, 1, 4});
    // 3 x 3 cells: (1,1) -> (0,0) and (3,3) -> (2,2), rounding half to even.
    EXPECT_EQ(pooled.input().obstacles, (std::vector<std::uint8_t>{1, 0, 0, 0, 0, 0, 0, 0, 1}));
    const NnsInputBuilder plain(made.value(), {1, 1, 4});
    std::vector<std::uint8_t> blocked(16, 0);
    blocked[5] = blocked[15] = 1;
    EXPECT_EQ(plain.input().obstacles, blocked);
}

NnsModel sample_model() {
    NnsModel m;
    m.setting = NnsSetting::kUnified;
    m.weights_file = "den520d-nns.pt";
    m.pooling = {4, 2, 100};
    m.widths = {8, 8, 16, 32};
    m.heads = 4;
    m.subset_layers = 2;
    m.diversity = NnsDiversity::kBelow;
    NnsTraining& t = m.training;
    t.map = {"den520d", 256, 257, 28178, 0x0123456789abcdefULL};
    t.agents = 500;
    t.source = {{"random-walk", "intersection"}, 4, 16, 100};
    t.runs = 2;
    t.scenes = 12;
    t.validation_scenes = 3;
    t.samples = 1234567890123;
    t.steps = 5000;
    t.best_step = 4000;
    t.validation_rank = 3.1415926535897931;
    t.seed = 42;
    t.seconds = 1234.5678901234567;
    t.cpu_seconds = 0.1;
    t.command = "lnslab train nns --map \"maps/den520d.map\"";
    return m;
}

TEST(NnsModel, TheSidecarReadsBackExactly) {
    const NnsModel m = sample_model();
    const std::string text = write_nns_model(m);
    Result<NnsModel> back = parse_nns_model(text);
    ASSERT_TRUE(back.is_ok()) << back.message();
    const NnsModel& b = back.value();
    EXPECT_EQ(b.setting, m.setting);
    EXPECT_EQ(b.weights_file, m.weights_file);
    EXPECT_EQ(b.pooling.space, 4);
    EXPECT_EQ(b.pooling.time, 2);
    EXPECT_EQ(b.pooling.cutoff, 100);
    EXPECT_EQ(b.widths, m.widths);
    EXPECT_EQ(b.heads, 4);
    EXPECT_EQ(b.subset_layers, 2);
    EXPECT_EQ(b.diversity, NnsDiversity::kBelow);
    const NnsTraining& t = b.training;
    EXPECT_EQ(t.map.name, "den520d");
    EXPECT_EQ(t.map.width, 256);
    EXPECT_EQ(t.map.height, 257);
    EXPECT_EQ(t.map.free_cells, 28178);
    EXPECT_EQ(t.map.hash, 0x0123456789abcdefULL);
    EXPECT_EQ(t.agents, 500);
    EXPECT_EQ(t.source.strategies, m.training.source.strategies);
    EXPECT_EQ(t.source.min_size, 4);
    EXPECT_EQ(t.source.max_size, 16);
    EXPECT_EQ(t.source.count, 100);
    EXPECT_EQ(t.runs, 2);
    EXPECT_EQ(t.scenes, 12);
    EXPECT_EQ(t.validation_scenes, 3);
    EXPECT_EQ(t.samples, 1234567890123);
    EXPECT_EQ(t.steps, 5000);
    EXPECT_EQ(t.best_step, 4000);
    EXPECT_EQ(t.validation_rank, m.training.validation_rank);
    EXPECT_EQ(t.seed, 42U);
    EXPECT_EQ(t.seconds, m.training.seconds);
    EXPECT_EQ(t.cpu_seconds, m.training.cpu_seconds);
    EXPECT_EQ(t.command, m.training.command);
    EXPECT_EQ(write_nns_model(b), text);
}

// The sample sidecar with `from` replaced by `to` (exactly once).
std::string edited(const std::string& from, const std::string& to, NnsModel m = sample_model()) {
    std::string text = write_nns_model(m);
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

TEST(NnsModel, BadSidecarsAreRefusedWithTheirReason) {
    EXPECT_EQ(parse_nns_model("{\"format\": ").message().rfind("not JSON: line 1, column ", 0), 0U);
    const std::string not_nns = "not an lnslab NNS model (it has no \"format\": \"lnslab-nns-model\")";
    EXPECT_EQ(parse_nns_model("[1, 2]").message(), not_nns);
    EXPECT_EQ(parse_nns_model(edited("lnslab-nns-model", "lnslab-svm-model")).message(), not_nns);
    EXPECT_EQ(parse_nns_model(edited("\"version\": 1", "\"version\": 2")).message(),
              "model format version 2 is not supported (this lnslab reads version 1)");
    EXPECT_EQ(parse_nns_model(edited("  \"heads\": 4,\n", "")).message(), "\"heads\" is missing");
    EXPECT_EQ(parse_nns_model(edited("    \"samples\": 1234567890123,\n", "")).message(), "training: \"samples\" is missing");
    EXPECT_EQ(parse_nns_model(edited("\"map_hash\": \"", "\"map_hash\": \"x")).message(),
              "training: \"map_hash\" must be 16 lower-case hex digits");
    EXPECT_EQ(parse_nns_model(edited("\"space\": 4", "\"space\": 0")).message(),
              "pooling: \"space\" must be a whole number in [1, 1024], got 0");
    EXPECT_EQ(parse_nns_model(edited("[8, 8, 16, 32]", "[8]")).message(),
              "\"widths\" must hold the embedding's width and at least one stage's");
    EXPECT_EQ(parse_nns_model(edited("[8, 8, 16, 32]", "[8, 8, 6]")).message(),
              "\"widths\" after the first must be multiples of \"heads\" (4), got 6");
    EXPECT_EQ(parse_nns_model(edited("\"below\"", "\"sometimes\"")).message(),
              "\"diversity\" must be \"at-most\", \"below\" or \"none\", got \"sometimes\"");
    EXPECT_EQ(parse_nns_model(edited("\"den520d-nns.pt\"", "\"../den520d-nns.pt\"")).message(),
              "\"weights_file\" must name a file beside the sidecar (no folders), got \"../den520d-nns.pt\"");
    EXPECT_EQ(parse_nns_model(edited("\"setting\": \"unified\"", "\"setting\": \"ori\"")).message(),
              "an \"ori\" model of map 'den520d' must be trained on candidates of random-walk with size 25 (Yan & Wu's "
              "setting for it)");
    NnsModel ori = sample_model();
    ori.setting = NnsSetting::kOri;
    ori.training.source = ori_nns_candidate_source("den520d");
    EXPECT_TRUE(parse_nns_model(write_nns_model(ori)).is_ok());
}

TEST(NnsModel, OriCandidatesFollowYanAndWuPerMap) {
    const CandidateSource empty = ori_nns_candidate_source("empty-32-32");
    EXPECT_EQ(empty.strategies, std::vector<std::string>{"random"});
    EXPECT_EQ(empty.min_size, 50);
    EXPECT_EQ(empty.max_size, 50);
    EXPECT_EQ(empty.count, 100);
    const CandidateSource ost = ori_nns_candidate_source("ost003d");
    EXPECT_EQ(ost.strategies, std::vector<std::string>{"random-walk"});
    EXPECT_EQ(ost.min_size, 10);
    for (const char* map : {"random-32-32-20", "warehouse-10-20-10-2-1", "den520d", "Paris_1_256", "mine"}) {
        const CandidateSource s = ori_nns_candidate_source(map);
        EXPECT_EQ(s.strategies, std::vector<std::string>{"random-walk"}) << map;
        EXPECT_EQ(s.min_size, 25) << map;
        EXPECT_EQ(s.max_size, 25) << map;
    }
}

TEST(DiversityFilter, MasksByTheCountOfADrawnCandidateInBothModes) {
    // Counts 2, 1, 1, 0 after three accepted neighborhoods.
    const auto counted = [](NnsDiversity mode) {
        DiversityFilter f(4, mode);
        f.accept(std::vector<int>{0, 1});
        f.accept(std::vector<int>{0});
        f.accept(std::vector<int>{2});
        return f;
    };
    const DiversityFilter scripted = counted(NnsDiversity::kAtMost);
    EXPECT_EQ(std::vector<std::int64_t>(scripted.counts().begin(), scripted.counts().end()),
              (std::vector<std::int64_t>{2, 1, 1, 0}));
    CandidateSet set;
    set.add(std::vector<int>{0}, "a");     // count 2
    set.add(std::vector<int>{1, 3}, "b");  // 1
    set.add(std::vector<int>{3}, "c");     // 0
    set.add(std::vector<int>{0, 1}, "d");  // 3
    set.add(std::vector<int>{2, 3}, "e");  // 1
    const std::vector<std::int64_t> sums{2, 1, 0, 3, 1};
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<bool> thresholds_seen(4, false);
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
        for (const NnsDiversity mode : {NnsDiversity::kAtMost, NnsDiversity::kBelow}) {
            Rng probe(seed);
            const std::int64_t threshold = sums[probe.below(5)];
            thresholds_seen[static_cast<std::size_t>(threshold)] = true;
            DiversityFilter f = counted(mode);
            Rng rng(seed);
            std::vector<double> scores{1, 2, 3, 4, 5};
            f.apply(set, rng, scores);
            EXPECT_EQ(rng.next_u64(), probe.next_u64()) << "one draw";
            for (std::size_t k = 0; k < sums.size(); ++k) {
                const bool kept = mode == NnsDiversity::kAtMost ? sums[k] <= threshold : sums[k] < threshold;
                EXPECT_EQ(scores[k], kept ? static_cast<double>(k + 1) : -inf) << "seed " << seed << " candidate " << k;
            }
        }
    }
    EXPECT_EQ(thresholds_seen, std::vector<bool>(4, true)) << "every candidate count drawn as the threshold";
}

TEST(DiversityFilter, BelowCanMaskEveryCandidateAndTheFirstIsThenTaken) {
    CandidateSet set;
    set.add(std::vector<int>{1}, "a");
    set.add(std::vector<int>{0, 2}, "b");
    DiversityFilter below(3, NnsDiversity::kBelow);  // all counts 0: nothing is below 0
    Rng rng(5);
    std::vector<double> scores{1.0, 9.0};
    below.apply(set, rng, scores);
    EXPECT_TRUE(std::isinf(scores[0]) && std::isinf(scores[1]));
    std::vector<int> order;
    order_by_score(scores, order);
    EXPECT_EQ(order.front(), 0);
    DiversityFilter at_most(3, NnsDiversity::kAtMost);  // the drawn candidate itself is kept
    scores = {1.0, 9.0};
    at_most.apply(set, rng, scores);
    EXPECT_EQ(scores, (std::vector<double>{1.0, 9.0}));
}

TEST(DiversityFilter, NoneKeepsEveryCandidateAndDrawsNothing) {
    CandidateSet set;
    set.add(std::vector<int>{1}, "a");
    set.add(std::vector<int>{0, 2}, "b");
    DiversityFilter none(3, NnsDiversity::kNone);
    none.accept(std::vector<int>{0, 2});
    none.accept(std::vector<int>{0});
    Rng rng(5);
    Rng untouched(5);
    std::vector<double> scores{1.0, 9.0};
    none.apply(set, rng, scores);
    EXPECT_EQ(scores, (std::vector<double>{1.0, 9.0}));
    EXPECT_EQ(rng.next_u64(), untouched.next_u64());
}

// The planted rule the fake network scores by: the sum of the candidate's agent ids.
double planted_score(std::span<const int> agents) {
    double sum = 0.0;
    for (const int a : agents) sum += a;
    return sum;
}

class PlantedScorer final : public NeuralScorer {
public:
    PlantedScorer(int* calls, int fail_from) : calls_(calls), fail_from_(fail_from) {}
    Status score(const NnsInput& input, const CandidateSet& candidates, std::span<double> scores) override {
        ++*calls_;
        if (fail_from_ > 0 && *calls_ >= fail_from_) return Status::error("planted failure");
        EXPECT_EQ(input.path_cells.size(), static_cast<std::size_t>(input.agents) * input.dims.steps);
        for (int k = 0; k < candidates.size(); ++k) scores[static_cast<std::size_t>(k)] = planted_score(candidates.agents(k));
        return Status::ok();
    }

private:
    int* calls_;
    int fail_from_;
};

class FakeRuntime final : public NeuralRuntime {
public:
    Result<std::unique_ptr<NeuralScorer>> load(const NnsModel& model, const Instance& instance) const override {
        ++loads;
        if (!error.empty()) return Status::error(error);
        EXPECT_EQ(model.training.map.width, instance.grid().width());
        return std::unique_ptr<NeuralScorer>(std::make_unique<PlantedScorer>(&calls, fail_from));
    }
    std::string error;  // when set, load() fails with it
    int fail_from = 0;  // when positive, score() fails from this call on
    mutable int loads = 0;
    mutable int calls = 0;
};

std::string nns_test_model(const Grid& grid, NnsSetting setting, NnsDiversity diversity = NnsDiversity::kAtMost) {
    NnsModel m;
    m.setting = setting;
    m.weights_file = "test.pt";
    m.pooling = default_nns_pooling(grid, "test");
    m.widths = {4, 4, 8};
    m.heads = 2;
    m.subset_layers = 1;
    m.diversity = diversity;
    NnsTraining& t = m.training;
    t.map = MapIdentity::of(grid, "test");
    t.agents = 10;
    t.source = setting == NnsSetting::kOri ? ori_nns_candidate_source("test") : CandidateSource{{"random-walk-prob"}, 6, 6, 100};
    t.runs = 1;
    t.scenes = 1;
    t.steps = 1;
    t.best_step = 1;
    t.command = "handmade for the tests";
    return write_nns_model(m);
}

OptionValues nns_options(std::string_view strategy, const std::string& model, std::string_view candidates = "") {
    OptionValues values;
    for (const OptionSpec& spec : find_strategy(strategy)->options) {
        if (spec.name == kModelOption) {
            EXPECT_TRUE(values.set(spec, model).is_ok());
        } else if (spec.name == "nns-candidates" && !candidates.empty()) {
            EXPECT_TRUE(values.set(spec, candidates).is_ok());
        }
    }
    return values;
}

TEST(NnsOptions, TheCandidatesOptionDefaultsToTheReferencesCount) {
    for (const std::string_view name : {"nns", "ori-nns"}) {
        int found = 0;
        for (const OptionSpec& spec : find_strategy(name)->options) {
            if (spec.name != "nns-candidates") continue;
            ++found;
            EXPECT_EQ(spec.default_value, std::to_string(kNnsCandidates)) << name;
        }
        EXPECT_EQ(found, 1) << name;
    }
    EXPECT_EQ(ori_nns_candidate_source("den520d").count, kNnsCandidates);
}

class NnsStrategyTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { fixture_ = new testing::SolvedInstance(testing::solved_random_instance(16, 10.0, 60, 21)); }
    static void TearDownTestSuite() {
        delete fixture_;
        fixture_ = nullptr;
    }
    static const Instance& instance() { return fixture_->instance; }
    static const Solution& solution() { return fixture_->solution; }

    static testing::SolvedInstance* fixture_;
};
testing::SolvedInstance* NnsStrategyTest::fixture_ = nullptr;

TEST_F(NnsStrategyTest, OffersTheArgmaxOfTheScoresAloneAndCountsItsAgentsWhenItImproves) {
    const FakeRuntime runtime;
    const std::string model = nns_test_model(instance().grid(), NnsSetting::kUnified);
    auto made = make_strategy("nns", instance(), nns_options("nns", model, "30"), nullptr, &runtime);
    ASSERT_TRUE(made.is_ok()) << made.message();
    NeighborhoodStrategy& strategy = *made.value();
    auto& nns = dynamic_cast<NnsStrategy&>(strategy);
    EXPECT_EQ(strategy.replan_time_cap(), kCandidateReplanCap);
    const testing::ViewHolder holder(instance(), solution());
    Rng rng(3);
    std::vector<int> agents;
    ASSERT_TRUE(strategy.select(holder.view(), 8, rng, agents));
    EXPECT_EQ(runtime.calls, 1);
    const CandidateSet& candidates = nns.candidates();
    ASSERT_GT(candidates.size(), 1);
    EXPECT_LE(candidates.size(), 30);
    int best = 0;
    for (int k = 1; k < candidates.size(); ++k) {
        if (planted_score(candidates.agents(k)) > planted_score(candidates.agents(best))) best = k;
    }
    const std::span<const int> expected = candidates.agents(best);
    EXPECT_EQ(agents, std::vector<int>(expected.begin(), expected.end()));
    EXPECT_EQ(agents.size(), 6U);
    EXPECT_EQ(strategy.last_choice(), "random-walk-prob");
    EXPECT_FALSE(strategy.next_candidate(agents)) << "one candidate per iteration";

    strategy.observe({0, 6, 0});  // rejected or equal: no count
    for (const std::int64_t c : nns.diversity().counts()) EXPECT_EQ(c, 0);
    strategy.observe({3, 6, 0});
    std::int64_t total = 0;
    for (const std::int64_t c : nns.diversity().counts()) total += c;
    EXPECT_EQ(total, 6);
    for (const int a : expected) EXPECT_EQ(nns.diversity().counts()[static_cast<std::size_t>(a)], 1);
}

TEST_F(NnsStrategyTest, BelowWithNoCountsTakesTheFirstCandidateWhateverTheScores) {
    const FakeRuntime runtime;
    const std::string model = nns_test_model(instance().grid(), NnsSetting::kUnified, NnsDiversity::kBelow);
    auto made = make_strategy("nns", instance(), nns_options("nns", model), nullptr, &runtime);
    ASSERT_TRUE(made.is_ok()) << made.message();
    auto& nns = dynamic_cast<NnsStrategy&>(*made.value());
    const testing::ViewHolder holder(instance(), solution());
    Rng rng(4);
    std::vector<int> agents;
    ASSERT_TRUE(nns.select(holder.view(), 8, rng, agents));
    const std::span<const int> first = nns.candidates().agents(0);
    EXPECT_EQ(agents, std::vector<int>(first.begin(), first.end()));
}

TEST_F(NnsStrategyTest, OriNnsProposesYanAndWusCandidatesAndReplansLonger) {
    const FakeRuntime runtime;
    const std::string model = nns_test_model(instance().grid(), NnsSetting::kOri);
    auto made = make_strategy("ori-nns", instance(), nns_options("ori-nns", model, "10"), nullptr, &runtime);
    ASSERT_TRUE(made.is_ok()) << made.message();
    auto& nns = dynamic_cast<NnsStrategy&>(*made.value());
    EXPECT_EQ(nns.replan_time_cap(), kOriNnsReplanCap);
    EXPECT_EQ(find_strategy("ori-nns")->default_replanner, "pbs");
    EXPECT_TRUE(find_strategy("nns")->default_replanner.empty());
    const testing::ViewHolder holder(instance(), solution());
    Rng rng(5);
    std::vector<int> agents;
    ASSERT_TRUE(nns.select(holder.view(), 8, rng, agents));
    EXPECT_EQ(nns.last_choice(), "random-walk");  // "test" is no reference map: random-walk, 25
    EXPECT_GE(agents.size(), 20U);
    EXPECT_LE(agents.size(), 26U);
}

TEST_F(NnsStrategyTest, WithoutARuntimeOrWithTheWrongModelItIsRefusedWithTheReason) {
    const std::string unified = nns_test_model(instance().grid(), NnsSetting::kUnified);
    const std::string ori = nns_test_model(instance().grid(), NnsSetting::kOri);
    EXPECT_EQ(make_strategy("nns", instance(), nns_options("nns", unified)).message(),
              "nns needs the native lnslab's LibTorch runtime (a native build with LNSLAB_TORCH on); this build has none");
    EXPECT_EQ(make_strategy("ori-nns", instance(), nns_options("ori-nns", ori)).message().rfind("ori-nns needs the native", 0),
              0U);
    FakeRuntime runtime;
    EXPECT_EQ(make_strategy("nns", instance(), {}, nullptr, &runtime).message().rfind("nns needs a trained model", 0), 0U);
    EXPECT_EQ(make_strategy("nns", instance(), nns_options("nns", ori), nullptr, &runtime).message(),
              "model: it was trained in the \"ori\" setting, for --strategy ori-nns, not nns");
    EXPECT_EQ(make_strategy("ori-nns", instance(), nns_options("ori-nns", unified), nullptr, &runtime).message(),
              "model: it was trained in the \"unified\" setting, for --strategy nns, not ori-nns");
    const Grid other = open_grid(16, 16);
    EXPECT_EQ(make_strategy("nns", instance(), nns_options("nns", nns_test_model(other, NnsSetting::kUnified)), nullptr, &runtime)
                  .message(),
              "model: the model was trained on map 'test' (16x16), whose obstacles differ from this map's");
    EXPECT_EQ(make_strategy("nns", instance(), nns_options("nns", "{}"), nullptr, &runtime).message(),
              "model: not an lnslab NNS model (it has no \"format\": \"lnslab-nns-model\")");
    runtime.error = "weights file test.pt is missing";
    EXPECT_EQ(make_strategy("nns", instance(), nns_options("nns", unified), nullptr, &runtime).message(),
              "model: weights file test.pt is missing");
    for (const StrategyEntry& entry : strategy_registry()) {
        EXPECT_EQ(strategy_available(entry, nullptr), !entry.neural) << entry.name;
        EXPECT_TRUE(strategy_available(entry, &runtime)) << entry.name;
    }
}

// 40 iterations of nns with the test model and `runtime`.
LnsOptions nns_loop_options(const Grid& grid, const NeuralRuntime& runtime) {
    LnsOptions options;
    options.strategy = "nns";
    options.options = nns_options("nns", nns_test_model(grid, NnsSetting::kUnified));
    options.neural_runtime = &runtime;
    options.max_iterations = 40;
    options.seed = 6;
    return options;
}

TEST_F(NnsStrategyTest, TheLoopReplansOneCandidatePerIterationWithTheRuntimeOfItsOptions) {
    const FakeRuntime runtime;
    testing::SteppingClock clock(1e-6);
    Result<std::unique_ptr<Lns>> made = Lns::create(instance(), solution(), nns_loop_options(instance().grid(), runtime), clock);
    ASSERT_TRUE(made.is_ok()) << made.message();
    Lns& lns = *made.value();
    while (lns.iterate()) {
        const IterationRecord& r = lns.last_iteration();
        ASSERT_LE(r.tries, 1);
        ASSERT_GT(r.prediction_us, 0.0);
    }
    EXPECT_EQ(lns.iterations(), 40);
    EXPECT_EQ(runtime.calls, 40);
    EXPECT_LT(lns.delay(), lns.initial_delay());
}

TEST_F(NnsStrategyTest, AScorerThatFailsStopsTheSearchWithItsMessageAndKeepsTheSolutionSoFar) {
    FakeRuntime runtime;
    runtime.fail_from = 4;
    testing::SteppingClock clock(1e-6);
    Result<std::unique_ptr<Lns>> made = Lns::create(instance(), solution(), nns_loop_options(instance().grid(), runtime), clock);
    ASSERT_TRUE(made.is_ok()) << made.message();
    Lns& lns = *made.value();
    while (lns.iterate()) {
    }
    EXPECT_EQ(lns.stop_reason(), StopReason::kStrategyFailed);
    EXPECT_EQ(stop_reason_name(lns.stop_reason()), "strategy failed");
    EXPECT_EQ(lns.strategy_failure().message(), "the network failed: planted failure");
    EXPECT_EQ(lns.iterations(), 4) << "three scored iterations, then the failed one";
    EXPECT_EQ(runtime.calls, 4) << "no scoring after the failure";
    EXPECT_FALSE(lns.iterate());
    EXPECT_TRUE(validate_solution(instance(), lns.solution()).ok());
}

TEST_F(NnsStrategyTest, ASessionLoadsTheModelOnceForCheckingAndTheFirstSearchThenOnceASearch) {
    const FakeRuntime runtime;
    testing::SteppingClock clock(1e-6);
    Session session(clock);
    session.load(instance());
    SessionConfig config;
    config.lns.strategy = "nns";
    config.lns.options = nns_options("nns", nns_test_model(instance().grid(), NnsSetting::kUnified));
    config.lns.neural_runtime = &runtime;
    config.lns.max_iterations = 3;
    ASSERT_TRUE(session.configure(config).is_ok());
    EXPECT_EQ(runtime.loads, 1) << "configure() checks the model against the map";
    ASSERT_TRUE(session.start_from(solution()).is_ok());
    EXPECT_EQ(runtime.loads, 1) << "the first search takes the strategy configure() built";
    ASSERT_TRUE(session.step(1e9).is_ok());
    EXPECT_EQ(session.search()->iterations(), 3);
    ASSERT_TRUE(session.start_from(solution()).is_ok());
    EXPECT_EQ(runtime.loads, 2) << "a new search gets a new strategy";
}

}  // namespace
}  // namespace lnslab
