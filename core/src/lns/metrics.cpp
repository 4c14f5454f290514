#include "lnslab/lns/metrics.hpp"

#include <algorithm>

namespace lnslab {

double area_under_curve(std::span<const CurvePoint> curve, double horizon, CurveTime time) {
    auto at = [time](const CurvePoint& p) { return time == CurveTime::kCore ? p.core_time : p.wall_time; };
    double area = 0.0;
    for (std::size_t i = 0; i < curve.size(); ++i) {
        const double begin = at(curve[i]);
        if (begin >= horizon) break;
        const double end = i + 1 < curve.size() ? std::min(at(curve[i + 1]), horizon) : horizon;
        area += static_cast<double>(curve[i].delay) * (end - begin);
    }
    return area;
}

}  // namespace lnslab
