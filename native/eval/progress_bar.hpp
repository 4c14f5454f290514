#pragma once
// Progress of an evaluation on stderr: on a terminal one bar redrawn in place (runs done/total,
// failures, elapsed time, ETA) with failures printed above it; elsewhere one line per finished run.

#include <string>

#include "result_db.hpp"

namespace lnslab::native {

/// Reports finished runs and redraws the bar.
class ProgressBar {
public:
    /// `total` runs, `done` and `failed` of them already finished before this run; `terminal`
    /// chooses the bar over lines.
    ProgressBar(int total, int done, int failed, bool terminal);

    /// Reports that `key` ended with `outcome`; `estimate_s` is what the plan expected it to take.
    void finished(const std::string& key, const AttemptOutcome& outcome, double estimate_s);
    /// Reports that the machine stalled for `seconds` and `runs` of the runs in flight run again
    /// (0: all of them had been restarted too often).
    void stalled(double seconds, int runs);
    /// Redraws the bar (terminal only, at most a few times a second) with `running` runs in flight
    /// and `remaining_s` estimated seconds of work left across `jobs` processes. The ETA scales
    /// the estimate by how long finished runs took against theirs (iteration limits end early).
    void tick(int running, double remaining_s, int jobs);
    /// Ends the bar's line.
    void finish();

private:
    void draw(int running, double remaining_s, int jobs);
    void clear_bar();

    int total_;
    int done_;
    int failed_;
    bool terminal_;
    bool drawn_ = false;
    double started_;
    double last_draw_ = -1e300;
    int last_running_ = 0;
    double last_remaining_s_ = 0.0;
    int last_jobs_ = 1;
    double finished_estimate_s_ = 0.0;
    double finished_wall_s_ = 0.0;
};

/// `seconds` as "1:02:03" (hours may exceed 24).
std::string format_duration(double seconds);

}  // namespace lnslab::native
