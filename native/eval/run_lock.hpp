#pragma once
// One writer per run folder: lnslab eval holds an flock on <run folder>/lock while it runs,
// collects or submits, so two runs of one plan never race on its database. The kernel drops
// the lock with the process, however it dies.

#include <string>

#include "lnslab/base/status.hpp"

namespace lnslab::native {

/// A held lock, released on destruction.
class RunLock {
public:
    /// Takes the lock of `run_dir` (created when missing), or fails when another process holds it.
    static Result<RunLock> acquire(const std::string& run_dir);
    RunLock(RunLock&& other) noexcept;
    RunLock& operator=(RunLock&&) = delete;
    RunLock(const RunLock&) = delete;
    ~RunLock();

private:
    explicit RunLock(int fd) : fd_(fd) {}
    int fd_ = -1;
};

}  // namespace lnslab::native
