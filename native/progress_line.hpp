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
    /// True when a redraw is due at `now` (seconds): enabled and a few tenths of a second passed.
    bool due(double now) const { return enabled_ && now - last_ >= kInterval; }
    /// Redraws `text` at `now`; call when due(), so the text is only built when it is shown.
    void draw(double now, const std::string& text);
    /// Ends the line (if anything was drawn).
    void finish();
    /// Erases the line (if anything was drawn), so that other output can follow on it.
    void clear();

private:
    bool enabled_ = false;
    bool drawn_ = false;
    double last_ = -1e300;
    static constexpr double kInterval = 0.25;
};

/// `seconds` as "1h02m03s", for progress and summary lines.
std::string duration_text(double seconds);

}  // namespace lnslab::native
