#pragma once
/// @file sampled_cpu_clock.hpp
/// This process's CPU time, cheap enough to time every LNS iteration: `lnslab solve`'s core
/// clock, so a budget on it does not shrink when other processes take the cores, the process is
/// stopped (SIGSTOP) or its machine stalls.

#include <algorithm>
#include <chrono>
#include <ctime>
#include <limits>

#include "lnslab/base/clock.hpp"

namespace lnslab::native {

/// Reads CLOCK_PROCESS_CPUTIME_ID at most once per kResampleS of steady time and carries it
/// forward with the steady clock in between: a CPU-time read is a system call (about 3 µs on
/// this project's virtual machine, 50 ns for a steady read) and an iteration reads the core
/// clock five times. Readings never decrease and, for a single-threaded process, are off by at
/// most kResampleS. Not thread-safe: one clock per search thread.
class SampledCpuClock final : public Clock {
public:
    static constexpr double kResampleS = 0.005;

    double now_seconds() const override {
        const double steady = steady_seconds();
        if (steady - sampled_steady_ >= kResampleS) {
            sampled_cpu_ = cpu_seconds();
            sampled_steady_ = steady;
        }
        last_ = std::max(last_, sampled_cpu_ + (steady - sampled_steady_));
        return last_;
    }

private:
    static double steady_seconds() {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    }
    // Falls back to steady time where the kernel cannot tell (a frozen clock would never end a run).
    static double cpu_seconds() {
        timespec t{};
        if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) != 0) return steady_seconds();
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }

    mutable double sampled_steady_ = -std::numeric_limits<double>::infinity();
    mutable double sampled_cpu_ = 0.0;
    mutable double last_ = 0.0;
};

}  // namespace lnslab::native
