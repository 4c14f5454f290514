#pragma once
// SIGINT, SIGTERM and SIGHUP ask lnslab eval to stop; SIGCHLD says a child ended. While a
// StopSignals lives, both wake a poll() on its file descriptor (the self-pipe trick), so the
// runner sleeps until a child ends, a guard expires or it is told to stop.

namespace lnslab::native {

/// Installs the handlers; the previous ones come back on destruction. One at a time.
class StopSignals {
public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    /// Sleeps until a signal arrives or `timeout_s` passes.
    void wait(double timeout_s) const;
    /// The stop signal received (0: none).
    int requested() const;
};

}  // namespace lnslab::native
