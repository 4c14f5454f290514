#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "lnslab/base/rng.hpp"
#include "lnslab/search/sipp_open_list.hpp"

namespace lnslab {
namespace {

using Entry = std::tuple<int, int, int, int>;  // f, h, arrival, node: the pop order

// Pushes entries as a search does (f never below the f being popped, each node new), popping
// now and then; every pop must be the least entry stored.
TEST(SippOpenList, PopsInTheOrderOfFHArrivalAndNode) {
    Rng rng(7);
    SippOpenList open;
    std::set<Entry> stored;
    int node = 0;
    int popped_f = 20;
    open.reset(popped_f);
    for (int step = 0; step < 20000; ++step) {
        if (stored.empty() || rng.below(3) != 0) {
            const int f = popped_f + static_cast<int>(rng.below(4));
            const int h = static_cast<int>(rng.below(150));  // past one 64-bit word of buckets
            const int arrival = static_cast<int>(rng.below(10));
            open.push(f, h, arrival, node);
            stored.insert({f, h, arrival, node++});
        } else {
            int arrival = -1;
            int popped = -1;
            open.pop(arrival, popped);
            const Entry least = *stored.begin();
            stored.erase(stored.begin());
            ASSERT_EQ(arrival, std::get<2>(least)) << "step " << step;
            ASSERT_EQ(popped, std::get<3>(least)) << "step " << step;
            popped_f = std::get<0>(least);
        }
        ASSERT_EQ(open.empty(), stored.empty());
    }
}

TEST(SippOpenList, ResetDropsWhatAStoppedSearchLeft) {
    SippOpenList open;
    open.reset(5);
    open.push(5, 3, 2, 0);
    open.push(5, 1, 4, 1);
    open.push(5, 70, 1, 3);  // in the bitmap's second word
    open.push(9, 0, 9, 2);   // waits for f 9
    int arrival = -1;
    int node = -1;
    open.pop(arrival, node);
    EXPECT_EQ(node, 1);
    open.reset(7);
    EXPECT_TRUE(open.empty());
    // Leftovers of the same h and f would pop first (their keys are smaller): they must be gone.
    open.push(7, 3, 5, 4);
    open.push(7, 70, 6, 5);
    open.push(9, 0, 9, 6);
    open.pop(arrival, node);
    EXPECT_EQ(arrival, 5);
    EXPECT_EQ(node, 4);
    open.pop(arrival, node);
    EXPECT_EQ(node, 5);
    open.pop(arrival, node);
    EXPECT_EQ(node, 6);
    EXPECT_TRUE(open.empty());
}

}  // namespace
}  // namespace lnslab
