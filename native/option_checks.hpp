#pragma once
// CLI11 validators with short messages (CLI11's own PositiveNumber prints the full double range).

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace lnslab::native {

/// Accepts numbers greater than zero.
inline CLI::Validator positive() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            double value = 0.0;
            if (!CLI::detail::lexical_cast(text, value) || !(value > 0.0)) return "must be positive, got " + text;
            return {};
        },
        "POSITIVE");
}

/// Accepts exactly one of `names` (the core's option names).
inline CLI::Validator one_of(const std::vector<std::string_view>& names) {
    return CLI::IsMember(std::vector<std::string>(names.begin(), names.end()));
}

}  // namespace lnslab::native
