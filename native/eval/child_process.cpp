#include "child_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace lnslab::native {
namespace {

ChildExit exit_of(int status) {
    if (WIFSIGNALED(status)) return {true, WTERMSIG(status)};
    return {false, WEXITSTATUS(status)};
}

// In the child, before exec: only async-signal-safe calls.
[[noreturn]] void exec_child(char* const* argv, int log_fd, int null_fd, std::int64_t memory_cap_mib, pid_t parent) {
    setpgid(0, 0);
    // Die with lnslab eval (a runner killed by kill -9 leaves no orphans)...
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    // ...including when it died before the line above.
    if (getppid() != parent) _exit(127);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    if (memory_cap_mib > 0) {
        const rlim_t bytes = static_cast<rlim_t>(memory_cap_mib) * 1024 * 1024;
        const rlimit limit{bytes, bytes};
        setrlimit(RLIMIT_AS, &limit);
    }
    dup2(null_fd, STDIN_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    execv(argv[0], argv);
    const char* reason = strerror(errno);
    (void)!write(STDERR_FILENO, "lnslab eval: cannot run ", 24);
    (void)!write(STDERR_FILENO, argv[0], strlen(argv[0]));
    (void)!write(STDERR_FILENO, ": ", 2);
    (void)!write(STDERR_FILENO, reason, strlen(reason));
    (void)!write(STDERR_FILENO, "\n", 1);
    _exit(127);
}

}  // namespace

Result<pid_t> spawn_child(const std::vector<std::string>& argv, const std::string& log_path, std::int64_t memory_cap_mib) {
    const int log_fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0) return Status::error("cannot write '" + log_path + "': " + std::strerror(errno));
    const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid == 0) exec_child(args.data(), log_fd, null_fd, memory_cap_mib, parent);
    const int fork_errno = errno;
    close(log_fd);
    if (null_fd >= 0) close(null_fd);
    if (pid < 0) return Status::error(std::string("cannot start a process: ") + std::strerror(fork_errno));
    // Also from this side, so a kill right after spawn already finds the group.
    setpgid(pid, pid);
    return pid;
}

std::optional<ChildExit> poll_child(pid_t pid) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return exit_of(status);
    if (r < 0 && errno == ECHILD) return ChildExit{true, SIGKILL};
    return std::nullopt;
}

ChildExit wait_child(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) return {true, SIGKILL};
    }
    return exit_of(status);
}

void kill_child(pid_t pid) {
    // The child's own group: lnslab solve starts no processes, but a wrapper script might.
    if (kill(-pid, SIGKILL) != 0) kill(pid, SIGKILL);
}

}  // namespace lnslab::native
