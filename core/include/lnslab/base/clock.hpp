#pragma once
/// @file clock.hpp
/// Time is injected: the core never reads a system clock. Front ends pass a Clock (steady clock
/// natively, performance.now() in the browser, a manual clock in tests).

#include <limits>

namespace lnslab {

/// A monotonic source of seconds. Only differences between readings are meaningful.
class Clock {
public:
    virtual ~Clock() = default;
    /// Current reading in seconds.
    virtual double now_seconds() const = 0;
};

/// A clock that only moves when told to; for tests and for replaying runs.
class ManualClock final : public Clock {
public:
    double now_seconds() const override { return now_; }
    /// Moves the clock forward by `seconds`.
    void advance(double seconds) { now_ += seconds; }

private:
    double now_ = 0.0;
};

/// The two clocks of a search: `core` times its work (neighborhood selection, replanning, the
/// initial solver), `wall` the time that passes. A front end may pass a CPU-time clock as `core`
/// so that a budget does not shrink when other processes take the cores; one clock can be both.
struct RunClocks {
    /// One clock for both (implicit: wherever a Clock was enough, it still is).
    RunClocks(const Clock& clock) : core(&clock), wall(&clock) {}  // NOLINT(google-explicit-constructor)
    /// Work on `core_clock`, elapsed time on `wall_clock`.
    RunClocks(const Clock& core_clock, const Clock& wall_clock) : core(&core_clock), wall(&wall_clock) {}
    const Clock* core;  ///< times the work
    const Clock* wall;  ///< times what passes
};

/// A point in time after which work should stop. An infinite budget never expires.
class Deadline {
public:
    /// Expires `budget_seconds` after now on `clock` (infinity: never).
    Deadline(const Clock& clock, double budget_seconds)
        : clock_(&clock), end_(clock.now_seconds() + budget_seconds) {}

    /// A deadline that never expires (still needs a clock for elapsed-time readings).
    static Deadline never(const Clock& clock) {
        return Deadline(clock, std::numeric_limits<double>::infinity());
    }

    /// True once the budget is used up.
    bool expired() const { return clock_->now_seconds() >= end_; }
    /// Seconds left (negative once expired, infinity for never).
    double remaining() const { return end_ - clock_->now_seconds(); }
    /// The clock this deadline reads.
    const Clock& clock() const { return *clock_; }

private:
    const Clock* clock_;
    double end_;
};

}  // namespace lnslab
