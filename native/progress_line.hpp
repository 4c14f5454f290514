#pragma once
// A one-line progress display on stderr, redrawn at most a few times per second, only when
// stderr is a terminal (so logs and pipes stay clean).

#include <string>

namespace lnslab::native {

/// Throttled carriage-return progress output.
class ProgressLine {
public:
    /// Enabled only when stderr is a terminal.
    ProgressLine();
    /// Redraws `text` if at least `interval` seconds passed since the last draw (`now` in seconds).
    void update(double now, const std::string& text);
    /// Ends the line (if anything was drawn).
    void finish();

private:
    bool enabled_ = false;
    bool drawn_ = false;
    double last_ = -1e300;
    static constexpr double kInterval = 0.25;
};

}  // namespace lnslab::native
