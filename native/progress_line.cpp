#include "progress_line.hpp"

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace lnslab::native {

ProgressLine::ProgressLine() : enabled_(isatty(STDERR_FILENO) != 0) {}

void ProgressLine::draw(double now, const std::string& text) {
    last_ = now;
    std::fprintf(stderr, "\r%-78s", text.c_str());
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressLine::clear() {
    if (drawn_) std::fprintf(stderr, "\r%78s\r", "");
    std::fflush(stderr);
    drawn_ = false;
}

void ProgressLine::finish() {
    if (drawn_) std::fputs("\n", stderr);
    drawn_ = false;
}

std::string duration_text(double seconds) {
    char text[32];
    const long s = std::lround(seconds);
    std::snprintf(text, sizeof text, "%ldh%02ldm%02lds", s / 3600, s / 60 % 60, s % 60);
    return text;
}

}  // namespace lnslab::native
