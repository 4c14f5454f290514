// SVM-LNS's parts in the core: the per-agent features on a hand-built instance, their
// aggregation over a neighborhood and its complement, per-query normalisation, relevance grades
// and ranks, the model file (round trip, refusals with their reasons) and the strategy's
// ranking of its candidates.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/json_reader.hpp"
#include "learn/ranked_strategy.hpp"
#include "lnslab/learn/ranking.hpp"
#include "lnslab/learn/svm_features.hpp"
#include "lnslab/learn/svm_model.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lns_fixture.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

// ....      degrees: 2 2 3 2
// .@..               2 - 3 3
// ....               2 2 3 2
const std::vector<std::string> kRows = {"....", ".@..", "...."};

struct HandBuilt {
    Instance instance;
    Solution solution;
};

HandBuilt hand_built() {
    // Agents as {start x, start y, goal x, goal y}; vertex = row * 4 + column.
    Result<Instance> instance = testing::instance_from_rows(kRows, {{0, 0, 0, 2}, {3, 0, 3, 2}, {1, 2, 2, 0}});
    EXPECT_TRUE(instance.is_ok()) << instance.message();
    // Agent 0 waits once at its start (delay 1); agents 1 and 2 take shortest paths.
    return {std::move(instance).value(), {{0, 0, 4, 8}, {3, 7, 11}, {9, 10, 6, 2}}};
}

std::vector<double> features_of(const AgentFeatures& f, int agent) {
    const std::span<const double> s = f.of(agent);
    return {s.begin(), s.end()};
}

TEST(SvmFeatures, PerAgentValuesOnAHandBuiltInstance) {
    const HandBuilt h = hand_built();
    AgentFeatures features(h.instance);
    features.compute(h.solution);
    // distance, start row/col, goal row/col, goal degree, delay, delay ratio, heat min/max/sum/mean,
    // steps on degree 1..4. Heat: vertex 0 has 2 visits (agent 0 waits), every other visited one 1.
    EXPECT_EQ(features_of(features, 0), (std::vector<double>{2, 0, 0, 2, 0, 2, 1, 1.5, 1, 2, 6, 1.5, 0, 4, 0, 0}));
    EXPECT_EQ(features_of(features, 1), (std::vector<double>{2, 0, 3, 2, 3, 2, 0, 1, 1, 1, 3, 1, 0, 2, 1, 0}));
    EXPECT_EQ(features_of(features, 2), (std::vector<double>{3, 2, 1, 0, 2, 3, 0, 1, 1, 1, 4, 1, 0, 1, 3, 0}));
    EXPECT_EQ(agent_feature_names().size(), static_cast<std::size_t>(kAgentFeatureCount));
}

TEST(SvmFeatures, AggregatesOverTheNeighborhoodAndTheOthers) {
    const HandBuilt h = hand_built();
    AgentFeatures features(h.instance);
    features.compute(h.solution);
    std::vector<double> out(kNeighborhoodFeatureCount, -1.0);
    const std::vector<int> neighborhood = {2, 0};
    features.aggregate(neighborhood, out);
    const auto at = [&out](int block, int stat, int feature) {
        return out[static_cast<std::size_t>(block * 64 + stat * 16 + feature)];
    };
    // Distance: agents 0 and 2 have 2 and 3, the other (agent 1) has 2.
    EXPECT_EQ(at(0, 0, 0), 2);
    EXPECT_EQ(at(0, 1, 0), 3);
    EXPECT_EQ(at(0, 2, 0), 5);
    EXPECT_EQ(at(0, 3, 0), 2.5);
    for (int stat = 0; stat < 4; ++stat) EXPECT_EQ(at(1, stat, 0), 2) << stat;
    // Delay: 1 and 0 inside, 0 outside; heat sum: 6 and 4 inside, 3 outside.
    EXPECT_EQ(at(0, 1, 6), 1);
    EXPECT_EQ(at(0, 3, 6), 0.5);
    EXPECT_EQ(at(1, 2, 6), 0);
    EXPECT_EQ(at(0, 0, 10), 4);
    EXPECT_EQ(at(0, 2, 10), 10);
    EXPECT_EQ(at(1, 1, 10), 3);
    // Every agent in the neighborhood: the others' block is 0.
    features.aggregate(std::vector<int>{0, 1, 2}, out);
    for (int i = 64; i < 128; ++i) EXPECT_EQ(out[static_cast<std::size_t>(i)], 0.0) << i;
    EXPECT_EQ(at(0, 2, 0), 7);
    // A neighborhood of one: min = max = sum = mean, and the others are the two remaining.
    features.aggregate(std::vector<int>{1}, out);
    for (int stat = 0; stat < 4; ++stat) EXPECT_EQ(at(0, stat, 4), 3) << stat;
    EXPECT_EQ(at(1, 0, 4), 0);
    EXPECT_EQ(at(1, 1, 4), 2);
    EXPECT_EQ(at(1, 3, 4), 1);
}

TEST(SvmFeatures, AggregatesEqualABruteForceComputation) {
    // Large neighborhoods too: one holding the 30 agents nearest their goals holds every agent of
    // the lowest distances that the features keep at hand.
    const testing::SolvedInstance f = testing::solved_random_instance(20, 10.0, 60, 9);
    AgentFeatures features(f.instance);
    features.compute(f.solution);
    const int n = f.instance.agent_count();
    std::vector<int> by_distance(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) by_distance[static_cast<std::size_t>(i)] = i;
    std::stable_sort(by_distance.begin(), by_distance.end(),
                     [&](int a, int b) { return f.instance.shortest_cost(a) < f.instance.shortest_cost(b); });
    std::vector<std::vector<int>> neighborhoods = {std::vector<int>(by_distance.begin(), by_distance.begin() + 30),
                                                   std::vector<int>(by_distance.begin(), by_distance.end() - 1)};
    Rng rng(3);
    for (int size : {1, 5, 17, 33}) {
        std::vector<int> all(by_distance);
        rng.shuffle(std::span<int>(all));
        neighborhoods.emplace_back(all.begin(), all.begin() + size);
    }
    std::vector<double> out(kNeighborhoodFeatureCount);
    for (const std::vector<int>& hood : neighborhoods) {
        features.aggregate(hood, out);
        std::vector<char> member(static_cast<std::size_t>(n), 0);
        for (const int a : hood) member[static_cast<std::size_t>(a)] = 1;
        for (int feature = 0; feature < kAgentFeatureCount; ++feature) {
            for (int block = 0; block < 2; ++block) {
                double low = std::numeric_limits<double>::infinity();
                double high = -low;
                double sum = 0.0;
                int count = 0;
                for (int a = 0; a < n; ++a) {
                    if (member[static_cast<std::size_t>(a)] != (block == 0 ? 1 : 0)) continue;
                    const double x = features.of(a)[static_cast<std::size_t>(feature)];
                    low = std::min(low, x);
                    high = std::max(high, x);
                    sum += x;
                    ++count;
                }
                const auto at = [&](int stat) { return out[static_cast<std::size_t>(block * 64 + stat * 16 + feature)]; };
                EXPECT_EQ(at(0), low) << hood.size() << " " << block << " " << feature;
                EXPECT_EQ(at(1), high) << hood.size() << " " << block << " " << feature;
                EXPECT_NEAR(at(2), sum, 1e-9 * std::max(1.0, std::fabs(sum)));
                EXPECT_NEAR(at(3), sum / count, 1e-9 * std::max(1.0, std::fabs(sum)));
            }
        }
    }
}

TEST(SvmFeatures, NormalisesEachColumnOverTheCandidates) {
    std::vector<double> rows = {1, 5, -2,   //
                                3, 5, -4,   //
                                2, 5, -3};
    normalise_columns(rows, 3);
    EXPECT_EQ(rows, (std::vector<double>{0, 0, 1, 1, 0, 0, 0.5, 0, 0.5}));
    std::vector<double> single = {7, 8};
    normalise_columns(single, 2);
    EXPECT_EQ(single, (std::vector<double>{0, 0}));
}

TEST(Ranking, GradesTheTopQuarterAndTheNextQuarterTiesUpward) {
    const std::vector<double> improvements = {5, 3, 3, 0, 0, -1, 2, 1};
    std::vector<int> grades(improvements.size());
    grade_improvements(improvements, grades);
    // Sorted: 5 3 3 2 1 0 0 -1; the values at 8/4 = 2 and 8/2 = 4 are 3 and 1.
    EXPECT_EQ(grades, (std::vector<int>{2, 2, 2, 0, 0, 0, 1, 1}));
    const std::vector<double> flat(20, 0.0);
    std::vector<int> flat_grades(20);
    grade_improvements(flat, flat_grades);
    EXPECT_TRUE(std::all_of(flat_grades.begin(), flat_grades.end(), [](int g) { return g == 2; }));
}

TEST(Ranking, OrdersByScoreAndRanksByCompetition) {
    std::vector<int> order;
    order_by_score(std::vector<double>{1.0, 3.0, 1.0, 2.0}, order);
    EXPECT_EQ(order, (std::vector<int>{1, 3, 0, 2}));
    const std::vector<double> truth = {5, 3, 3, 0};
    EXPECT_EQ(competition_rank(truth, 0), 1);
    EXPECT_EQ(competition_rank(truth, 1), 2);
    EXPECT_EQ(competition_rank(truth, 2), 2);
    EXPECT_EQ(competition_rank(truth, 3), 4);
}

TEST(JsonReader, ReadsValuesAndReportsWhereItFails) {
    Result<json::Value> v = json::parse(" {\"a\": [1, -2.5e3, true, null], \"b\": \"x\\u00e9\\n\", \"a\": 2} ");
    ASSERT_TRUE(v.is_ok()) << v.message();
    EXPECT_EQ(v.value().find("a")->number, 2);  // the last of repeated members
    EXPECT_EQ(v.value().members[0].value.items[1].number, -2500);
    EXPECT_EQ(v.value().find("b")->text, "x\xc3\xa9\n");
    EXPECT_EQ(json::parse("{\"a\": 1,\n \"b\" 2}").message(), "line 2, column 6: expected ':' after a member name");
    EXPECT_EQ(json::parse("[1, 2").message(), "line 1, column 6: expected ',' or ']' in an array");
    EXPECT_EQ(json::parse("01").message(), "line 1, column 2: unexpected text after the JSON value");
    EXPECT_EQ(json::parse(std::string(100, '[')).message(), "line 1, column 66: nested deeper than 64 levels");
    EXPECT_EQ(json::parse(json::quote("a\"b\\c\x01")).value().text, "a\"b\\c\x01");
}

SvmModel model_with_weights(const Grid& grid) {
    Result<SvmModel> model = parse_svm_model(testing::svm_test_model(grid, SvmSetting::kUnified));
    EXPECT_TRUE(model.is_ok()) << model.message();
    SvmModel m = std::move(model).value();
    for (int i = 0; i < kNeighborhoodFeatureCount; ++i) m.weights[static_cast<std::size_t>(i)] = std::sin(i * 1.7) * std::pow(10.0, i % 7 - 3);
    m.weights[5] = -0.0;
    m.training.validation_rank = 6.25;
    m.training.seconds = 812.5;
    m.training.cpu_seconds = 640.25;
    m.training.seed = 9007199254740991ULL;
    m.training.command = "lnslab train svm --map \"my map\".map";
    return m;
}

TEST(SvmModel, WritesAndReadsBackExactly) {
    const HandBuilt h = hand_built();
    const SvmModel m = model_with_weights(h.instance.grid());
    Result<SvmModel> back = parse_svm_model(write_svm_model(m));
    ASSERT_TRUE(back.is_ok()) << back.message();
    EXPECT_EQ(back.value().weights, m.weights);
    EXPECT_EQ(back.value().setting, SvmSetting::kUnified);
    const SvmTraining& t = back.value().training;
    EXPECT_EQ(t.map.hash, m.training.map.hash);
    EXPECT_EQ(t.map.free_cells, 11);
    EXPECT_EQ(t.source.strategies, std::vector<std::string>{"random-walk-prob"});
    EXPECT_EQ(t.source.min_size, 6);
    EXPECT_EQ(t.validation_rank, 6.25);
    EXPECT_EQ(t.cpu_seconds, 640.25);
    EXPECT_EQ(t.seed, 9007199254740991ULL);
    EXPECT_EQ(t.command, m.training.command);
    EXPECT_TRUE(check_map_identity(back.value().training.map, h.instance.grid()).is_ok());
}

// The model text of the hand-built map with `from` replaced by `to` (once).
std::string edited_model(const std::string& from, const std::string& to) {
    std::string text = testing::svm_test_model(hand_built().instance.grid(), SvmSetting::kUnified);
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

TEST(SvmModel, RefusesMalformedFilesWithTheirReason) {
    EXPECT_EQ(parse_svm_model("{\"format\": ").message(), "not JSON: line 1, column 12: expected a JSON value");
    EXPECT_EQ(parse_svm_model("[1, 2]").message(), "not an lnslab SVM model (it has no \"format\": \"lnslab-svm-model\")");
    EXPECT_EQ(parse_svm_model("{\"format\": \"torch\"}").message(),
              "not an lnslab SVM model (it has no \"format\": \"lnslab-svm-model\")");
    EXPECT_EQ(parse_svm_model(edited_model("\"version\": 1", "\"version\": 2")).message(),
              "model format version 2 is not supported (this lnslab reads version 1)");
    EXPECT_EQ(parse_svm_model(edited_model("\"features\": 128", "\"features\": 64")).message(),
              "the model has 64 features; lnslab's SVM uses 128");
    EXPECT_EQ(parse_svm_model(edited_model("\"weights\": [0, ", "\"weights\": [")).message(),
              "\"weights\" must hold 128 numbers, got 127");
    EXPECT_EQ(parse_svm_model(edited_model("\"weights\": [0, ", "\"weights\": [\"0\", ")).message(),
              "\"weights\" must hold numbers only");
    EXPECT_EQ(parse_svm_model(edited_model("\"setting\": \"unified\"", "\"setting\": \"best\"")).message(),
              "\"setting\" must be \"unified\" or \"ori\", got \"best\"");
    EXPECT_EQ(parse_svm_model(edited_model("\"map\": \"test\",", "")).message(), "training: \"map\" is missing");
    EXPECT_EQ(parse_svm_model(edited_model("\"min_size\": 6", "\"min_size\": 0")).message(),
              "training: \"min_size\" must be a whole number in [1, 1000000], got 0");
    EXPECT_EQ(parse_svm_model(edited_model("\"max_size\": 6", "\"max_size\": 5")).message(),
              "training: \"min_size\" exceeds \"max_size\"");
    EXPECT_EQ(parse_svm_model(edited_model("\"map_hash\": \"", "\"map_hash\": \"x")).message(),
              "training: \"map_hash\" must be 16 lower-case hex digits");
    EXPECT_EQ(parse_svm_model(edited_model("\"setting\": \"unified\"", "\"setting\": \"ori\"")).message(),
              "an \"ori\" model's candidates must come from random-walk and intersection with sizes 5..16");
}

TEST(SvmModel, RefusesAModelOfAnotherMapOrSetting) {
    const HandBuilt h = hand_built();
    const SvmModel m = model_with_weights(h.instance.grid());
    const Grid wider = testing::grid_from_rows({".....", ".@...", "....."});
    EXPECT_EQ(check_map_identity(m.training.map, wider).message(), "the model was trained on map 'test' (4x3), not on this 5x3 map");
    const Grid moved = testing::grid_from_rows({"....", "..@.", "...."});
    EXPECT_EQ(check_map_identity(m.training.map, moved).message(),
              "the model was trained on map 'test' (4x3), whose obstacles differ from this map's");

    const StrategyEntry& svm = *find_strategy("svm");
    const StrategyEntry& ori = *find_strategy("ori-svm");
    EXPECT_TRUE(svm.learned && ori.learned && svm.chooses_size);
    const auto made = [&h](std::string_view name, const std::string& model) {
        OptionValues values;
        for (const OptionSpec& spec : find_strategy(name)->options) {
            if (spec.name == kModelOption && !model.empty()) values.set(spec, model);
        }
        return make_strategy(name, h.instance, values);
    };
    EXPECT_EQ(made("svm", "").message(),
              "svm needs a trained model: give --model F (maps/models/ holds one per benchmark map; lnslab train svm "
              "makes others)");
    const std::string ori_model = testing::svm_test_model(h.instance.grid(), SvmSetting::kOri);
    EXPECT_EQ(made("svm", ori_model).message(),
              "model: it was trained in the \"ori\" setting, for --strategy ori-svm, not svm");
    EXPECT_EQ(made("ori-svm", write_svm_model(m)).message(),
              "model: it was trained in the \"unified\" setting, for --strategy svm, not ori-svm");
    EXPECT_EQ(made("svm", testing::svm_test_model(moved, SvmSetting::kUnified)).message(),
              "model: the model was trained on map 'test' (4x3), whose obstacles differ from this map's");
    EXPECT_EQ(made("svm", "{}").message(), "model: not an lnslab SVM model (it has no \"format\": \"lnslab-svm-model\")");
    EXPECT_TRUE(made("ori-svm", ori_model).is_ok());
    EXPECT_TRUE(made("svm", write_svm_model(m)).is_ok());
}

TEST(SvmStrategy, HandsItsWalkOptionsAndNoOthersToItsBaseStrategy) {
    const testing::SolvedInstance fixture = testing::solved_random_instance(20, 10.0, 80, 6);
    const testing::ViewHolder holder(fixture.instance, fixture.solution);
    const StrategyEntry& svm = *find_strategy("svm");
    OptionValues walks = testing::strategy_options(svm, fixture.instance);
    for (const OptionSpec& spec : svm.options) {
        if (spec.name == "walk-conflicts") {
            ASSERT_TRUE(walks.set(spec, "vertex-edge").is_ok());
        } else if (spec.name == "random-walk-prob-start-joins") {
            ASSERT_TRUE(walks.set(spec, "no").is_ok());
        }
    }
    const auto first_offer = [&](const OptionValues& values, std::uint64_t seed) {
        Result<std::unique_ptr<NeighborhoodStrategy>> made = make_strategy("svm", fixture.instance, values);
        EXPECT_TRUE(made.is_ok()) << made.message();
        Rng rng(seed);
        std::vector<int> agents;
        if (!made.value()->select(holder.view(), 8, rng, agents)) agents.clear();
        return agents;
    };
    int differing = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        differing += first_offer(walks, seed) != first_offer(testing::strategy_options(svm, fixture.instance), seed);
    }
    EXPECT_GT(differing, 0) << "the walk options reach the base strategy's walks";

    // Its model is its own: a base that reads a model (contextual: a prior) does not get it.
    std::string model = testing::svm_test_model(fixture.instance.grid(), SvmSetting::kUnified);
    const std::size_t at = model.find("\"random-walk-prob\"");
    ASSERT_NE(at, std::string::npos);
    model.replace(at, std::string("\"random-walk-prob\"").size(), "\"contextual\"");
    OptionValues contextual_base;
    for (const OptionSpec& spec : svm.options) {
        if (spec.name == kModelOption) {
            ASSERT_TRUE(contextual_base.set(spec, model).is_ok());
        }
    }
    Result<std::unique_ptr<NeighborhoodStrategy>> made = make_strategy("svm", fixture.instance, contextual_base);
    EXPECT_TRUE(made.is_ok()) << made.message();
}

TEST(SvmStrategy, OffersItsCandidatesBestScoredFirst) {
    const testing::SolvedInstance fixture = testing::solved_random_instance(20, 10.0, 80, 6);
    const testing::ViewHolder holder(fixture.instance, fixture.solution);
    Result<std::unique_ptr<NeighborhoodStrategy>> made =
        make_strategy("svm", fixture.instance, testing::strategy_options(*find_strategy("svm"), fixture.instance));
    ASSERT_TRUE(made.is_ok()) << made.message();
    auto& strategy = dynamic_cast<RankedStrategy&>(*made.value());
    Rng rng(4);
    std::vector<int> agents;
    ASSERT_TRUE(strategy.select(holder.view(), 99, rng, agents));
    const CandidateSet& candidates = strategy.candidates();
    ASSERT_GT(candidates.size(), 5);
    EXPECT_LE(candidates.size(), 20);
    // The test model scores the sum of the neighborhood's delays, normalised per query: the
    // candidates come best first, ties in proposal order, each offered once.
    const auto delay_sum = [&](int k) {
        int sum = 0;
        for (const int a : candidates.agents(k)) sum += holder.delays[static_cast<std::size_t>(a)];
        return sum;
    };
    std::vector<int> offered;
    do {
        int found = -1;
        for (int k = 0; k < candidates.size(); ++k) {
            const auto c = candidates.agents(k);
            if (std::equal(c.begin(), c.end(), agents.begin(), agents.end())) found = k;
        }
        ASSERT_GE(found, 0);
        EXPECT_EQ(strategy.last_choice(), "random-walk-prob");
        offered.push_back(found);
    } while (strategy.next_candidate(agents));
    ASSERT_EQ(static_cast<int>(offered.size()), candidates.size());
    for (std::size_t i = 1; i < offered.size(); ++i) {
        const int a = delay_sum(offered[i - 1]);
        const int b = delay_sum(offered[i]);
        EXPECT_TRUE(a > b || (a == b && offered[i - 1] < offered[i])) << i;
    }
    EXPECT_EQ(strategy.replan_time_cap(), 0.6);
}

}  // namespace
}  // namespace lnslab
