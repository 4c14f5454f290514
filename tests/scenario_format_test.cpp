#include <gtest/gtest.h>

#include "lnslab/io/scenario_format.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

// 4 x 3 map; (x=1, y=0) is blocked.
Grid small_grid() { return testing::grid_from_rows({".@..", "....", "...."}); }

std::string scen(const std::vector<std::string>& lines) {
    std::string out = "version 1\n";
    for (const std::string& l : lines) out += l + "\n";
    return out;
}

std::string select_error(const std::string& text, int count) {
    Result<std::vector<ScenarioEntry>> parsed = parse_scenario(text);
    if (!parsed.is_ok()) return parsed.message();
    Result<std::vector<Agent>> agents = select_agents(parsed.value(), small_grid(), count);
    EXPECT_FALSE(agents.is_ok());
    return agents.message();
}

TEST(ScenarioFormat, ReadsColumnsAsXColumnYRow) {
    const std::string text = scen({"0\tm.map\t4\t3\t3\t2\t0\t1\t4.0", "1 m.map 4 3 0 0 2 0 2.00000000"});
    Result<std::vector<ScenarioEntry>> parsed = parse_scenario(text);
    ASSERT_TRUE(parsed.is_ok()) << parsed.message();
    ASSERT_EQ(parsed.value().size(), 2u);
    EXPECT_EQ(parsed.value()[0].line, 2);
    EXPECT_EQ(parsed.value()[1].bucket, 1);
    EXPECT_DOUBLE_EQ(parsed.value()[0].optimal_length, 4.0);
    const Grid g = small_grid();
    Result<std::vector<Agent>> agents = select_agents(parsed.value(), g, 2);
    ASSERT_TRUE(agents.is_ok()) << agents.message();
    EXPECT_EQ(agents.value()[0].start, 2 * 4 + 3);  // y=2 (row), x=3 (column)
    EXPECT_EQ(agents.value()[0].goal, 1 * 4 + 0);
    EXPECT_EQ(agents.value()[1].source_line, 3);
    // Only the first k are taken.
    EXPECT_EQ(select_agents(parsed.value(), g, 1).value().size(), 1u);
}

TEST(ScenarioFormat, VersionLineIsOptionalAndCrlfIsFine) {
    Result<std::vector<ScenarioEntry>> parsed = parse_scenario("0 m.map 4 3 0 0 2 0 2\r\n\r\n");
    ASSERT_TRUE(parsed.is_ok()) << parsed.message();
    EXPECT_EQ(parsed.value().size(), 1u);
    // So is a UTF-8 byte order mark before the version line.
    EXPECT_EQ(parse_scenario("\xEF\xBB\xBFversion 1\n0 m.map 4 3 0 0 2 0 2\n").value().size(), 1u);
}

TEST(ScenarioFormat, SyntaxErrorsNameTheLine) {
    EXPECT_EQ(parse_scenario(scen({"0 m.map 4 3 0 0 2 0 2", "0 m.map 4 3 0 0 2 0"})).message(),
              "scenario line 3: expected 9 columns (bucket, map, width, height, start x, start y, goal x, goal y, "
              "optimal length), found 8");
    EXPECT_EQ(parse_scenario(scen({"0 m.map 4 3 a 0 2 0 2"})).message(),
              "scenario line 2: start x is not an integer: 'a'");
    EXPECT_EQ(parse_scenario(scen({"0 m.map 4 3 0 0 2 0 two"})).message(),
              "scenario line 2: optimal length is not a number: 'two'");
    EXPECT_EQ(parse_scenario(scen({"0 m.map 4 3 \x1b[2J 0 2 0 2"})).message(),
              "scenario line 2: start x is not an integer: '\\x1b[2J'");
}

TEST(ScenarioFormat, ChecksAgainstTheMap) {
    EXPECT_EQ(select_error(scen({"0 m.map 5 3 0 0 2 0 2"}), 1),
              "scenario line 2: map size 5x3 does not match the map's 4x3");
    EXPECT_EQ(select_error(scen({"0 m.map 4 3 4 0 2 0 2"}), 1),
              "scenario line 2: start (x=4, y=0) is outside the 4x3 map");
    EXPECT_EQ(select_error(scen({"0 m.map 4 3 0 0 2 3 2"}), 1),
              "scenario line 2: goal (x=2, y=3) is outside the 4x3 map");
    EXPECT_EQ(select_error(scen({"0 m.map 4 3 1 0 2 0 2"}), 1), "scenario line 2: start (x=1, y=0) is on a blocked cell");
    EXPECT_EQ(select_error(scen({"0 m.map 4 3 0 0 1 0 2"}), 1), "scenario line 2: goal (x=1, y=0) is on a blocked cell");
    EXPECT_EQ(select_error(scen({"0 m.map 4 3 0 0 2 0 2", "0 m.map 4 3 0 0 3 0 3"}), 2),
              "scenario line 3: start (x=0, y=0) is also the start on line 2");
    EXPECT_EQ(select_error(scen({"0 m.map 4 3 0 0 2 0 2", "0 m.map 4 3 0 1 2 0 3"}), 2),
              "scenario line 3: goal (x=2, y=0) is also the goal on line 2");
    EXPECT_EQ(select_error(scen({"0 m.map 4 3 0 0 2 0 2"}), 3), "the scenario has 1 agents, 3 requested");
    EXPECT_EQ(select_error(scen({"0 m.map 4 3 0 0 2 0 2"}), 0), "the number of agents must be at least 1, got 0");
}

TEST(ScenarioFormat, DuplicatesBeyondTheFirstKDoNotMatter) {
    const std::string text = scen({"0 m.map 4 3 0 0 2 0 2", "0 m.map 4 3 0 0 3 0 3"});
    EXPECT_TRUE(select_agents(parse_scenario(text).value(), small_grid(), 1).is_ok());
}

TEST(ScenarioFormat, WriteThenParseRoundTrips) {
    std::vector<ScenarioEntry> entries = parse_scenario(scen({"3 m.map 4 3 3 2 0 1 4.5"})).value();
    const std::string written = write_scenario(entries);
    EXPECT_EQ(written, "version 1\n3\tm.map\t4\t3\t3\t2\t0\t1\t4.50000000\n");
    EXPECT_EQ(parse_scenario(written).value()[0].goal_y, 1);
}

TEST(ScenarioFormat, BenchmarkScenariosLoad) {
    if (!testing::have_map_file("den520d-random-1.scen")) GTEST_SKIP() << "benchmark maps not found";
    Result<Instance> r = testing::benchmark_instance("den520d", 1, 900);
    ASSERT_TRUE(r.is_ok()) << r.message();
    EXPECT_EQ(r.value().agent_count(), 900);
    // First line of den520d-random-1.scen, checked by hand: x = column, y = row.
    const auto first = parse_scenario(testing::read_file(testing::maps_dir() + "/den520d-random-1.scen")).value()[0];
    EXPECT_EQ(r.value().agent(0).start, first.start_y * 256 + first.start_x);
    // At most 2 bytes per free cell per agent, rows made as they are read: den520d with 900 agents
    // needs about 51 MB once every row has been read, plus the open lists of unfinished searches.
    EXPECT_TRUE(r.value().distance_table().dense());
    for (int i = 0; i < 900; ++i) EXPECT_EQ(r.value().distances_to_goal(i)[r.value().agent(i).start], r.value().shortest_cost(i));
    EXPECT_GE(r.value().distance_memory_bytes(), 900u * (28178u + 1u) * 2u);
    EXPECT_LE(r.value().distance_memory_bytes(), 900u * (28178u + 1u) * 2u * 3u / 2u);  // and open lists
}

}  // namespace
}  // namespace lnslab
