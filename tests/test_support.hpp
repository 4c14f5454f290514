#pragma once
// Shared helpers for the tests: the benchmark folder, files, and tiny instances drawn as text.

#include <string>
#include <vector>

#include "lnslab/base/clock.hpp"
#include "lnslab/base/options.hpp"
#include "lnslab/learn/svm_model.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/search/instance.hpp"

namespace lnslab::testing {

/// A clock that moves forward by `step` seconds every time it is read: budgets run out after a
/// predictable number of readings.
class SteppingClock final : public Clock {
public:
    explicit SteppingClock(double step = 0.001) : step_(step) {}
    double now_seconds() const override { return now_ += step_; }

private:
    double step_;
    mutable double now_ = 0.0;
};

/// Folder of the MovingAI benchmark: $LNSLAB_MAPS, else the build's default (../shared/maps).
std::string maps_dir();

/// True when `maps_dir()` holds `file`.
bool have_map_file(const std::string& file);

/// Contents of a file (empty string if unreadable).
std::string read_file(const std::string& path);

/// A grid from rows of '.' (free) and '@' (blocked).
Grid grid_from_rows(const std::vector<std::string>& rows);

/// An instance on `rows` with agents given as {start x, start y, goal x, goal y}; aborts the test
/// (via a fatal assertion in the caller's scope) when invalid, so check is_ok().
Result<Instance> instance_from_rows(const std::vector<std::string>& rows, const std::vector<std::vector<int>>& agents);

/// The first `agents` agents of `<map>-random-<scenario>.scen` from the benchmark folder.
Result<Instance> benchmark_instance(const std::string& map, int scenario, int agents);

/// A model file's text for `grid`'s map in `setting`: candidates of random-walk-prob with 6
/// agents (unified) or Huang et al.'s (ori), preferring neighborhoods whose agents are delayed
/// most in total (the only non-zero weight).
std::string svm_test_model(const Grid& grid, SvmSetting setting);

/// The options `entry` needs to be made for `instance`: a test model for an SVM strategy (for
/// its setting), none otherwise (neural rows cannot be made without a runtime: see
/// strategy_available()).
OptionValues strategy_options(const StrategyEntry& entry, const Instance& instance);

}  // namespace lnslab::testing
