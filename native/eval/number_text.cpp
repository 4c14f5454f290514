#include "number_text.hpp"

#include <cmath>
#include <cstdio>

namespace lnslab::native {

std::string format_number(double x) {
    if (std::floor(x) == x && std::fabs(x) < 1e15) return std::to_string(static_cast<long long>(x));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.15g", x);
    return buffer;
}

}  // namespace lnslab::native
