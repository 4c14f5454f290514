#pragma once
// One `lnslab solve` run as a child process: its own process group (a terminal's Ctrl-C reaches
// only lnslab eval, which then ends its children), killed when lnslab eval dies, its address
// space capped (RLIMIT_AS), stdout and stderr into a log file.

#include <cstdint>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

#include "lnslab/base/status.hpp"

namespace lnslab::native {

/// How a child ended.
struct ChildExit {
    bool signaled = false;   ///< ended by a signal
    int code = 0;            ///< the exit code, or the signal number when signaled
};

/// Starts `argv` (argv[0] the program path) with stdout and stderr appended to `log_path` and
/// its address space capped at `memory_cap_mib` MiB (0: no cap). Returns the child's pid.
Result<pid_t> spawn_child(const std::vector<std::string>& argv, const std::string& log_path, std::int64_t memory_cap_mib);

/// Reaps `pid` if it has ended.
std::optional<ChildExit> poll_child(pid_t pid);

/// Waits for `pid` to end and reaps it.
ChildExit wait_child(pid_t pid);

/// Kills `pid` (SIGKILL); reap it with poll_child or wait_child.
void kill_child(pid_t pid);

}  // namespace lnslab::native
