#pragma once
/// @file metrics.hpp
/// The paper's evaluation criteria: the delay-versus-time curve of an anytime run and the area
/// under it (AUC), integrated over core time (or wall time, for runs budgeted in wall time).

#include <cstdint>
#include <span>

namespace lnslab {

/// A point where the delay changed: from `core_time` on, the solution has `delay`.
struct CurvePoint {
    double core_time = 0.0;      ///< seconds of core time since the LNS started
    double wall_time = 0.0;      ///< seconds of wall time since the LNS started
    std::int64_t iteration = 0;  ///< iterations done when the point was recorded
    std::int64_t delay = 0;
};

/// Which of a curve point's times an integral runs over.
enum class CurveTime { kCore, kWall };

/// Integral of the piecewise-constant delay over core (or wall) time [0, horizon]: each point's
/// delay holds until the next point; points at or after `horizon` are ignored. The first point
/// should be the initial solution at time 0.
double area_under_curve(std::span<const CurvePoint> curve, double horizon, CurveTime time = CurveTime::kCore);

}  // namespace lnslab
