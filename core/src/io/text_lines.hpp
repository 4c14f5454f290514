#pragma once
// Private helpers for the text formats: line splitting that tolerates CRLF, whitespace
// tokenising, and strict number parsing (whole token, no locale).

#include <string>
#include <string_view>
#include <vector>

namespace lnslab::text {

/// One line of input with its 1-based line number; the trailing '\r' is removed.
struct Line {
    int number;
    std::string_view content;
};

/// Splits `text` into lines. A final line without '\n' counts; an empty trailing piece does not.
/// A UTF-8 byte order mark at the start (as some editors write) is skipped.
std::vector<Line> split_lines(std::string_view text);

/// True when the line holds only spaces and tabs.
bool is_blank(std::string_view line);

/// Splits on runs of spaces and tabs.
std::vector<std::string_view> split_fields(std::string_view line);

/// Parses a whole token as a decimal int; false on junk or overflow.
bool parse_int(std::string_view token, int& out);

/// Parses a whole token as a finite real number; false on junk.
bool parse_real(std::string_view token, double& out);

/// `token` for an error message: shortened to at most 40 characters, and every byte that is not
/// printable ASCII written as \xNN, so a message that quotes input cannot send control codes to
/// a terminal. Every message that quotes input goes through this.
std::string printable_excerpt(std::string_view token);

}  // namespace lnslab::text
