#include "stop_signals.hpp"

#include <cerrno>
#include <csignal>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

namespace lnslab::native {
namespace {

// Signal handlers can only reach static storage.
volatile sig_atomic_t g_requested = 0;
int g_pipe[2] = {-1, -1};
struct sigaction g_previous[4];
constexpr int kSignals[4] = {SIGINT, SIGTERM, SIGHUP, SIGCHLD};

void wake() {
    const int saved = errno;
    const char byte = 0;
    (void)!write(g_pipe[1], &byte, 1);
    errno = saved;
}

void on_stop(int signal) {
    g_requested = signal;
    wake();
}

void on_child(int) { wake(); }

}  // namespace

StopSignals::StopSignals() {
    g_requested = 0;
    if (pipe2(g_pipe, O_NONBLOCK | O_CLOEXEC) != 0) g_pipe[0] = g_pipe[1] = -1;
    for (int i = 0; i < 4; ++i) {
        struct sigaction action {};
        action.sa_handler = kSignals[i] == SIGCHLD ? on_child : on_stop;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART | (kSignals[i] == SIGCHLD ? SA_NOCLDSTOP : 0);
        sigaction(kSignals[i], &action, &g_previous[i]);
    }
}

StopSignals::~StopSignals() {
    for (int i = 0; i < 4; ++i) sigaction(kSignals[i], &g_previous[i], nullptr);
    close(g_pipe[0]);
    close(g_pipe[1]);
    g_pipe[0] = g_pipe[1] = -1;
}

void StopSignals::wait(double timeout_s) const {
    pollfd fd{g_pipe[0], POLLIN, 0};
    const int timeout_ms = timeout_s <= 0.0 ? 0 : static_cast<int>(timeout_s * 1000.0) + 1;
    if (poll(&fd, 1, timeout_ms) > 0) {
        char buffer[64];
        while (read(g_pipe[0], buffer, sizeof buffer) > 0) {
        }
    }
}

int StopSignals::requested() const { return g_requested; }

}  // namespace lnslab::native
