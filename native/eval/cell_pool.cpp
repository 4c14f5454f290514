#include "cell_pool.hpp"

#include <algorithm>
#include <csignal>
#include <string>
#include <unordered_map>
#include <vector>

#include "timestamps.hpp"

namespace lnslab::native {
namespace {

constexpr double kTickS = 0.25;
// A run restarted this often by stalls keeps its next attempt whatever happens: the stalls do not
// pass (a gang-scheduled Slurm node, a runner suspended again and again).
constexpr int kMaxStallRestarts = 3;

double remaining_estimate(const std::deque<Cell>& queue, const std::vector<StartedCell>& running, double now) {
    double seconds = 0.0;
    for (const Cell& c : queue) seconds += c.estimate_s;
    for (const StartedCell& r : running) seconds += std::max(0.0, r.cell.estimate_s - (now - r.started));
    return seconds;
}

}  // namespace

Status run_pool(const Plan& plan, std::deque<Cell>& queue, int jobs, const std::string& lnslab, const StopSignals& signals,
                const PoolHooks& hooks, ProgressBar& progress) {
    std::vector<StartedCell> running;
    std::unordered_map<std::string, int> stall_restarts;
    Status failure = Status::ok();
    // Ends run `i` (already exited, or killed for `cause`) and reports it.
    auto end_run = [&](std::size_t i, const ChildExit& exit, EndCause cause) {
        StartedCell run = std::move(running[i]);
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
        // A child that ended on its own just before the kill keeps its own outcome, unless the
        // machine stalled: then its clocks counted the stall whenever it ended.
        if (cause != EndCause::kExited && cause != EndCause::kStalled && !(exit.signaled && exit.code == SIGKILL)) {
            cause = EndCause::kExited;
        }
        const AttemptOutcome outcome = finish_cell(run, exit, cause, monotonic_seconds());
        progress.finished(run.cell.key, outcome, run.cell.estimate_s);
        bool again = false;
        if (Status s = hooks.finished(run.cell, outcome, again); !s.is_ok()) {
            if (failure.is_ok()) failure = s;
        } else if (cause == EndCause::kStalled) {
            queue.push_front(run.cell);
        } else if (again) {
            queue.push_back(run.cell);
        }
    };
    auto stopping = [&]() { return signals.requested() != 0 || !failure.is_ok(); };

    while ((!queue.empty() && !stopping()) || !running.empty()) {
        while (!stopping() && !queue.empty() && static_cast<int>(running.size()) < jobs) {
            const Cell cell = queue.front();
            queue.pop_front();
            Result<StartedCell> run = start_cell(plan, cell, lnslab);
            if (!run.is_ok()) {
                failure = run.status();
                break;
            }
            if (Status s = hooks.started(run.value()); !s.is_ok()) failure = s;
            running.push_back(std::move(run).value());
        }
        if (stopping()) {
            for (const StartedCell& r : running) kill_child(r.pid);
            while (!running.empty()) end_run(0, wait_child(running[0].pid), EndCause::kInterrupted);
            break;
        }
        double now = monotonic_seconds();
        double wait_s = kTickS;
        for (const StartedCell& r : running) wait_s = std::min(wait_s, r.started + r.cell.guard_s - now);
        progress.tick(static_cast<int>(running.size()), remaining_estimate(queue, running, now), jobs);
        wait_s = std::max(0.0, wait_s);
        const double asked_at = monotonic_seconds();
        signals.wait(wait_s);
        now = monotonic_seconds();
        // Woken far later than asked: the whole machine stalled (a paused virtual machine, a
        // suspended runner), and a run's clocks may have counted the stall as its own time.
        const double stall_s = now - asked_at - wait_s;
        if (plan.stall_limit_s > 0.0 && stall_s > plan.stall_limit_s && !running.empty()) {
            auto restartable = [&](const StartedCell& r) { return stall_restarts[r.cell.key] < kMaxStallRestarts; };
            progress.stalled(stall_s, static_cast<int>(std::count_if(running.begin(), running.end(), restartable)));
            for (std::size_t i = 0; i < running.size();) {
                if (!restartable(running[i])) {
                    ++i;
                    continue;
                }
                ++stall_restarts[running[i].cell.key];
                kill_child(running[i].pid);
                end_run(i, wait_child(running[i].pid), EndCause::kStalled);
            }
            continue;
        }
        for (std::size_t i = 0; i < running.size();) {
            if (const std::optional<ChildExit> exit = poll_child(running[i].pid)) {
                end_run(i, *exit, EndCause::kExited);
            } else if (now >= running[i].started + running[i].cell.guard_s) {
                kill_child(running[i].pid);
                end_run(i, wait_child(running[i].pid), EndCause::kGuard);
            } else {
                ++i;
            }
        }
    }
    return failure;
}

}  // namespace lnslab::native
