#include <gtest/gtest.h>

#include "lnslab/lns/metrics.hpp"

namespace lnslab {
namespace {

TEST(Metrics, AreaUnderAPiecewiseConstantCurve) {
    // delay 100 on [0,2), 60 on [2,5), 10 on [5,T]
    const CurvePoint curve[] = {{0.0, 0.0, 0, 100}, {2.0, 2.1, 10, 60}, {5.0, 5.2, 40, 10}};
    EXPECT_DOUBLE_EQ(area_under_curve(curve, 10.0), 100 * 2 + 60 * 3 + 10 * 5);
    EXPECT_DOUBLE_EQ(area_under_curve(curve, 4.0), 100 * 2 + 60 * 2);  // cut inside a piece
    EXPECT_DOUBLE_EQ(area_under_curve(curve, 2.0), 100 * 2);            // later points ignored
    EXPECT_DOUBLE_EQ(area_under_curve(std::span<const CurvePoint>(curve, 1), 3.0), 300.0);
    EXPECT_DOUBLE_EQ(area_under_curve({}, 3.0), 0.0);
    // Over wall time the pieces are [0, 2.1), [2.1, 5.2), [5.2, T].
    EXPECT_DOUBLE_EQ(area_under_curve(curve, 10.0, CurveTime::kWall), 100 * 2.1 + 60 * 3.1 + 10 * 4.8);
}

}  // namespace
}  // namespace lnslab
