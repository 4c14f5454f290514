// lnslab solve's core clock counts this process's CPU time: sleeping (as when the process is
// stopped or the cores are busy elsewhere) does not move it, working does, and its readings
// never go back.

#include <chrono>
#include <gtest/gtest.h>
#include <thread>

#include "cpu_clock.hpp"

namespace lnslab::native {
namespace {

// Keeps the CPU busy for `seconds` of steady time; returns the last reading of `clock`.
double spin(const SampledCpuClock& clock, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    double reading = clock.now_seconds();
    while (std::chrono::steady_clock::now() < end) {
        const double next = clock.now_seconds();
        EXPECT_GE(next, reading);
        reading = next;
    }
    return reading;
}

TEST(SampledCpuClock, CountsWorkButNotSleep) {
    const SampledCpuClock clock;
    const double start = clock.now_seconds();
    const double worked = spin(clock, 0.2);
    // Even on a loaded machine the spinning process gets a good share of a core.
    EXPECT_GT(worked - start, 0.02);
    EXPECT_LT(worked - start, 0.2 + 2 * SampledCpuClock::kResampleS);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const double after_sleep = clock.now_seconds();
    EXPECT_GE(after_sleep, worked);
    EXPECT_LT(after_sleep - worked, 0.05) << "300 ms of sleep counted as work";
}

}  // namespace
}  // namespace lnslab::native
