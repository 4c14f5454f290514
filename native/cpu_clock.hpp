#pragma once
/// @file cpu_clock.hpp
/// The CPU time of this process as a Clock: a budget measured on it does not shrink when other
/// processes share the cores (training runs for hours at the lowest priority) or the process is
/// stopped.

#include <algorithm>
#include <ctime>
#include <limits>

#include "lnslab/base/clock.hpp"
#include "steady_clock.hpp"

namespace lnslab::native {

/// CLOCK_PROCESS_CPUTIME_ID as a Clock; steady time where the kernel cannot tell (a frozen clock
/// would never end a budget).
class ProcessCpuClock final : public Clock {
public:
    double now_seconds() const override {
        timespec t{};
        if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) != 0) return SteadyClock().now_seconds();
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }
};

/// ProcessCpuClock read at most once per kResampleS of steady time and carried forward by the
/// steady clock in between, cheap enough for `lnslab solve`'s core clock: a CPU-time read is a
/// system call (about 3 µs on this project's virtual machine, 50 ns for a steady read) and an
/// LNS iteration reads the core clock five times. Readings never decrease and, for a
/// single-threaded process, are off by at most kResampleS. Not thread-safe.
class SampledCpuClock final : public Clock {
public:
    static constexpr double kResampleS = 0.005;

    double now_seconds() const override {
        const double steady = steady_.now_seconds();
        if (steady - sampled_steady_ >= kResampleS) {
            sampled_cpu_ = cpu_.now_seconds();
            sampled_steady_ = steady;
        }
        last_ = std::max(last_, sampled_cpu_ + (steady - sampled_steady_));
        return last_;
    }

private:
    SteadyClock steady_;
    ProcessCpuClock cpu_;
    mutable double sampled_steady_ = -std::numeric_limits<double>::infinity();
    mutable double sampled_cpu_ = 0.0;
    mutable double last_ = 0.0;
};

}  // namespace lnslab::native
