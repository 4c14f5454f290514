#include <gtest/gtest.h>

#include "lnslab/io/paths_format.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

TEST(PathsFormat, WritesXColumnYRowAndReadsBack) {
    const Grid g = testing::grid_from_rows({"....", "...."});
    const Solution s = {{0, 1, 5}, {7}};
    const std::string text = write_paths(g, s);
    EXPECT_EQ(text, "Agent 0: (0,0)->(1,0)->(1,1)\nAgent 1: (3,1)\n");
    Result<Solution> back = parse_paths(text, g);
    ASSERT_TRUE(back.is_ok()) << back.message();
    EXPECT_EQ(back.value(), s);
    // A trailing arrow, as some tools write, is accepted too.
    EXPECT_EQ(parse_paths("Agent 0: (0,0)->(1,0)->\n", g).value()[0], (Path{0, 1}));
}

TEST(PathsFormat, ErrorsNameTheLine) {
    const Grid g = testing::grid_from_rows({"...."});
    EXPECT_EQ(parse_paths("Agent 0: (0,0)\nAgent 2: (1,0)\n", g).message(), "paths line 2, column 1: expected 'Agent 1:'");
    EXPECT_EQ(parse_paths("Agent 0: (9,0)\n", g).message(), "paths line 1, column 10: (9,0) is outside the map");
    EXPECT_EQ(parse_paths("Agent 0: (a,0)\n", g).message(), "paths line 1, column 11: expected the x coordinate, found 'a,0)'");
    EXPECT_EQ(parse_paths("Agent 0:\n", g).message(), "paths line 1, column 9: expected '(' to start a coordinate, found the end of the line");
    // Strict: junk around coordinates and a missing arrow are refused, with the column.
    EXPECT_EQ(parse_paths("Agent 0: hello (0,0) world (1,0)\n", g).message(),
              "paths line 1, column 10: expected '(' to start a coordinate, found 'hello (0,0) world (1,0)'");
    EXPECT_EQ(parse_paths("Agent 0: (0,0) world\n", g).message(),
              "paths line 1, column 16: expected '->' or the end of the line, found 'world'");
    EXPECT_EQ(parse_paths("Agent 0: (0,0)(1,0)\n", g).message(),
              "paths line 1, column 15: expected '->' or the end of the line, found '(1,0)'");
    EXPECT_EQ(parse_paths("Agent 0: (0,0)->\x1b[2J\n", g).message(),
              "paths line 1, column 17: expected '(' to start a coordinate, found '\\x1b[2J'");
    // The published codes' trailing arrow, spaces between parts and a byte order mark are fine.
    const Result<Solution> loose = parse_paths("\xEF\xBB\xBF" "Agent 0: ( 0 , 0 ) -> (1,0)->\n", g);
    ASSERT_TRUE(loose.is_ok()) << loose.message();
    EXPECT_EQ(loose.value()[0], (Path{0, 1}));
}

}  // namespace
}  // namespace lnslab
