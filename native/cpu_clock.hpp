#pragma once
/// @file cpu_clock.hpp
/// The CPU time of this process as a Clock: a budget measured on it does not shrink when other
/// processes share the cores (training runs for hours at the lowest priority).

#include <ctime>

#include "lnslab/base/clock.hpp"

namespace lnslab::native {

/// CLOCK_PROCESS_CPUTIME_ID as a Clock.
class ProcessCpuClock final : public Clock {
public:
    double now_seconds() const override {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }
};

}  // namespace lnslab::native
