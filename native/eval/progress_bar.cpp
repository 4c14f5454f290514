#include "progress_bar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "timestamps.hpp"

namespace lnslab::native {
namespace {

constexpr double kRedrawInterval = 0.5;
constexpr int kBarWidth = 24;

// "delay 1234, 8123 iterations" from a done run's result JSON.
std::string result_summary(const AttemptOutcome& o) {
    const nlohmann::json j = nlohmann::json::parse(o.result, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return {};
    std::string text;
    if (j.contains("final") && j["final"].contains("delay")) text = "delay " + j["final"]["delay"].dump();
    if (j.contains("iterations")) text += ", " + j["iterations"].dump() + " iterations";
    return text;
}

}  // namespace

std::string format_duration(double seconds) {
    const long long s = std::llround(std::max(0.0, seconds));
    char text[32];
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
    return text;
}

ProgressBar::ProgressBar(int total, int done, int failed, bool terminal)
    : total_(total), done_(done), failed_(failed), terminal_(terminal), started_(monotonic_seconds()) {}

void ProgressBar::finished(const std::string& key, const AttemptOutcome& o, double estimate_s) {
    const bool ok = o.status == CellStatus::kDone;
    if (ok) {
        ++done_;
        finished_estimate_s_ += estimate_s;
        finished_wall_s_ += o.wall_s;
    }
    if (is_retryable_failure(o.status) || o.status == CellStatus::kUnsolved) ++failed_;
    if (terminal_ && (ok || o.status == CellStatus::kInterrupted)) return;
    clear_bar();
    char head[32];
    std::snprintf(head, sizeof head, "[%*d/%d]", static_cast<int>(std::to_string(total_).size()), done_, total_);
    const std::string detail = ok ? result_summary(o) : o.message;
    std::fprintf(stderr, "%s %-11s %s  %s (%.1f s)\n", head, std::string(status_name(o.status)).c_str(), key.c_str(),
                 detail.c_str(), o.wall_s);
    std::fflush(stderr);
    if (terminal_) draw(last_running_, last_remaining_s_, last_jobs_);
}

void ProgressBar::stalled(double seconds, int runs) {
    clear_bar();
    if (runs == 0) {
        std::fprintf(stderr, "the machine stalled for %.1f s; the runs in flight have been restarted too often and go on\n", seconds);
    } else {
        std::fprintf(stderr, "the machine stalled for %.1f s; the %d run%s in flight may have counted it and run%s again\n", seconds,
                     runs, runs == 1 ? "" : "s", runs == 1 ? "s" : "");
    }
    std::fflush(stderr);
    if (terminal_) draw(last_running_, last_remaining_s_, last_jobs_);
}

void ProgressBar::tick(int running, double remaining_s, int jobs) {
    last_running_ = running;
    last_remaining_s_ = remaining_s;
    last_jobs_ = jobs;
    if (!terminal_ || monotonic_seconds() - last_draw_ < kRedrawInterval) return;
    draw(running, remaining_s, jobs);
}

void ProgressBar::draw(int running, double remaining_s, int jobs) {
    last_draw_ = monotonic_seconds();
    const int filled = total_ > 0 ? kBarWidth * done_ / total_ : kBarWidth;
    const std::string bar = std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(kBarWidth - filled), '.');
    const double pace = finished_estimate_s_ > 0.0 ? std::clamp(finished_wall_s_ / finished_estimate_s_, 0.01, 10.0) : 1.0;
    std::fprintf(stderr, "\r[%s] %d/%d done, %d failed, %d running, %s elapsed, ETA %s \x1b[K", bar.c_str(), done_, total_,
                 failed_, running, format_duration(last_draw_ - started_).c_str(),
                 format_duration(pace * remaining_s / std::max(1, jobs)).c_str());
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::clear_bar() {
    if (!drawn_) return;
    std::fputs("\r\x1b[K", stderr);
    drawn_ = false;
}

void ProgressBar::finish() {
    if (terminal_ && drawn_) {
        draw(0, 0.0, 1);
        std::fputs("\n", stderr);
        drawn_ = false;
    }
}

}  // namespace lnslab::native
