#include <gtest/gtest.h>

#include "lnslab/initial_solver.hpp"
#include "lnslab/lns.hpp"
#include "lnslab/neighborhood/strategy.hpp"

namespace lnslab {
namespace {

// Every listed name parses back to a kind whose name it is: front ends fill their menus from
// these lists and hand the choice straight back to the parsers.
TEST(OptionNamesTest, EveryListedNameRoundTrips) {
    for (const std::string_view name : initial_solver_names()) {
        ASSERT_TRUE(parse_initial_solver(name)) << name;
        EXPECT_EQ(initial_solver_name(*parse_initial_solver(name)), name);
    }
    for (const std::string_view name : strategy_names()) {
        ASSERT_TRUE(parse_strategy(name)) << name;
        EXPECT_EQ(strategy_name(*parse_strategy(name)), name);
    }
    for (const std::string_view name : replanner_names()) {
        ASSERT_TRUE(parse_replanner(name)) << name;
        EXPECT_EQ(replanner_name(*parse_replanner(name)), name);
    }
    for (const std::string_view name : acceptance_names()) {
        ASSERT_TRUE(parse_acceptance(name)) << name;
        EXPECT_EQ(acceptance_name(*parse_acceptance(name)), name);
    }
}

TEST(OptionNamesTest, ListsHoldTheDefaultsFirst) {
    EXPECT_EQ(initial_solver_names().front(), "pp");
    EXPECT_EQ(strategy_names().size(), 5u);
    EXPECT_EQ(replanner_names(), (std::vector<std::string_view>{"pp", "pbs"}));
    EXPECT_EQ(acceptance_names(), (std::vector<std::string_view>{"strict", "non-worsening"}));
    EXPECT_FALSE(parse_replanner("cbs"));
    EXPECT_FALSE(parse_acceptance("greedy"));
}

}  // namespace
}  // namespace lnslab
