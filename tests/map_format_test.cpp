#include <gtest/gtest.h>

#include "lnslab/io/map_format.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

const char* const kSmall = "type octile\nheight 3\nwidth 4\nmap\n.@..\nGST.\n..OW\n";

std::string parse_error(const std::string& text) {
    Result<Grid> r = parse_map(text);
    EXPECT_FALSE(r.is_ok()) << "expected an error for:\n" << text;
    return r.message();
}

TEST(MapFormat, ParsesCellsAndNeighbours) {
    Result<Grid> r = parse_map(kSmall);
    ASSERT_TRUE(r.is_ok()) << r.message();
    const Grid& g = r.value();
    EXPECT_EQ(g.width(), 4);
    EXPECT_EQ(g.height(), 3);
    EXPECT_EQ(g.free_cell_count(), 8);  // 12 cells minus the blocked @ T O W
    EXPECT_TRUE(g.passable(g.vertex(0, 0)));
    EXPECT_FALSE(g.passable(g.vertex(0, 1)));
    EXPECT_TRUE(g.passable(g.vertex(1, 0)));   // G
    EXPECT_TRUE(g.passable(g.vertex(1, 1)));   // S
    EXPECT_FALSE(g.passable(g.vertex(1, 2)));  // T
    EXPECT_FALSE(g.passable(g.vertex(2, 2)));  // O
    EXPECT_FALSE(g.passable(g.vertex(2, 3)));  // W
    // (1,3) has up (0,3) free, left (1,2) blocked, down (2,3) blocked.
    const auto n = g.neighbors(g.vertex(1, 3));
    ASSERT_EQ(n.size(), 1u);
    EXPECT_EQ(n[0], g.vertex(0, 3));
    EXPECT_EQ(g.degree(g.vertex(1, 0)), 3);
}

TEST(MapFormat, HeaderInAnyOrderAndCrlfAndTrailingBlankLines) {
    const std::string reordered = "width 4\ntype octile\nheight 3\nmap\n.@..\nGST.\n..OW\n\n\n";
    std::string crlf;
    for (const char c : std::string(kSmall)) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    crlf += "\r\n";
    const Result<Grid> lf = parse_map(kSmall);
    for (const std::string& text : {reordered, crlf}) {
        Result<Grid> r = parse_map(text);
        ASSERT_TRUE(r.is_ok()) << r.message();
        EXPECT_EQ(r.value().passability(), lf.value().passability());
        EXPECT_EQ(r.value().width(), 4);
    }
    EXPECT_TRUE(parse_map("type octile\nheight 1\nwidth 2\nmap\n..").is_ok());  // no final newline
    // A UTF-8 byte order mark, as some editors write, is skipped.
    EXPECT_TRUE(parse_map("\xEF\xBB\xBFtype octile\nheight 1\nwidth 2\nmap\n..\n").is_ok());
}

TEST(MapFormat, MessagesEscapeControlBytes) {
    EXPECT_EQ(parse_error("type octile\nheight \x1b[2J\nwidth 2\nmap\n..\n"),
              "map line 2: height is not a number: '\\x1b[2J'");
    EXPECT_EQ(parse_error("\x1b]0;title\x07\nmap\n"),
              "map line 1: unexpected '\\x1b]0;title\\x07' in the header (expected type, height, width or map)");
}

TEST(MapFormat, HeaderErrorsNameTheLine) {
    EXPECT_EQ(parse_error("type octile\nwidth 4\nmap\n....\n"), "map line 3: missing 'height' in the header");
    EXPECT_EQ(parse_error("type octile\nheight 1\nmap\n....\n"), "map line 3: missing 'width' in the header");
    EXPECT_EQ(parse_error("height 1\nwidth 4\nmap\n....\n"), "map line 3: missing 'type' in the header");
    EXPECT_EQ(parse_error("type octile\nheight 1\nwidth 4\n"), "map line 3: missing 'map' line after the header");
    EXPECT_EQ(parse_error("type octile\nheight 1\nheight 1\nwidth 4\nmap\n....\n"),
              "map line 3: duplicate 'height' (first given on line 2)");
    EXPECT_EQ(parse_error("type octile\nheight x1\nwidth 4\nmap\n....\n"), "map line 2: height is not a number: 'x1'");
    EXPECT_EQ(parse_error("type octile\nheight 1\nwidth 0\nmap\n\n"), "map line 3: width must be positive, got 0");
    EXPECT_EQ(parse_error("type octile\nheight 8193\nwidth 4\nmap\n....\n"),
              "map line 2: height 8193 exceeds the limit of 8192");
    EXPECT_EQ(parse_error("type octile\nheight 99999999999\nwidth 4\nmap\n....\n"),
              "map line 2: height 99999999999 exceeds the limit of 8192");
    EXPECT_EQ(parse_error("type octile\nheight 1\nwidth 4\ncolour red\nmap\n....\n"),
              "map line 4: unexpected 'colour red' in the header (expected type, height, width or map)");
}

TEST(MapFormat, BodyErrorsNameTheLine) {
    EXPECT_EQ(parse_error("type octile\nheight 3\nwidth 2\nmap\n..\n..\n"),
              "map line 6: expected 3 rows of cells after 'map' (height 3, line 2), found 2");
    EXPECT_EQ(parse_error("type octile\nheight 1\nwidth 2\nmap\n..\n..\n"),
              "map line 6: expected 1 rows of cells after 'map' (height 1, line 2), found 2");
    EXPECT_EQ(parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"),
              "map line 6: row 1 has 2 cells, expected width 3");
    EXPECT_EQ(parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n"),
              "map line 6: unknown cell 'x' at column 1 (expected . G S passable or @ O T W blocked)");
}

TEST(MapFormat, WriteThenParseRoundTrips) {
    const Grid g = parse_map(kSmall).value();
    const Result<Grid> again = parse_map(write_map(g));
    ASSERT_TRUE(again.is_ok()) << again.message();
    EXPECT_EQ(again.value().passability(), g.passability());
}

TEST(MapFormat, BenchmarkMapsHaveTheirSizes) {
    struct Expected {
        const char* name;
        int width, height, free;
    };
    const Expected maps[] = {{"empty-32-32", 32, 32, 1024},           {"random-32-32-20", 32, 32, 819},
                             {"warehouse-10-20-10-2-1", 161, 63, 5699}, {"ost003d", 194, 194, 13214},
                             {"den520d", 256, 257, 28178},              {"Paris_1_256", 256, 256, 47240}};
    for (const Expected& m : maps) {
        const std::string file = std::string(m.name) + ".map";
        if (!testing::have_map_file(file)) GTEST_SKIP() << "benchmark maps not found in " << testing::maps_dir();
        Result<Grid> r = parse_map(testing::read_file(testing::maps_dir() + "/" + file));
        ASSERT_TRUE(r.is_ok()) << file << ": " << r.message();
        EXPECT_EQ(r.value().width(), m.width) << file;
        EXPECT_EQ(r.value().height(), m.height) << file;
        EXPECT_EQ(r.value().free_cell_count(), m.free) << file;
    }
}

}  // namespace
}  // namespace lnslab
