#include "io/text_lines.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace lnslab::text {

std::vector<Line> split_lines(std::string_view text) {
    std::vector<Line> lines;
    int number = 1;
    constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
    std::size_t begin = text.substr(0, kByteOrderMark.size()) == kByteOrderMark ? kByteOrderMark.size() : 0;
    while (begin < text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string_view::npos) end = text.size();
        std::string_view content = text.substr(begin, end - begin);
        if (!content.empty() && content.back() == '\r') content.remove_suffix(1);
        lines.push_back({number++, content});
        begin = end + 1;
    }
    return lines;
}

bool is_blank(std::string_view line) {
    return line.find_first_not_of(" \t") == std::string_view::npos;
}

std::vector<std::string_view> split_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) fields.push_back(line.substr(start, i - start));
    }
    return fields;
}

bool parse_int(std::string_view token, int& out) {
    if (token.empty()) return false;
    const char* first = token.data();
    if (*first == '+') ++first;
    const auto [end, error] = std::from_chars(first, token.data() + token.size(), out);
    return error == std::errc() && end == token.data() + token.size();
}

bool parse_real(std::string_view token, double& out) {
    // strtod needs a terminated buffer; tokens are short. The core never sets a locale, so "C".
    if (token.empty() || token.size() > 63) return false;
    char buffer[64];
    token.copy(buffer, token.size());
    buffer[token.size()] = '\0';
    char* end = nullptr;
    out = std::strtod(buffer, &end);
    return end == buffer + token.size() && std::isfinite(out);
}

std::string printable_excerpt(std::string_view token) {
    static constexpr char kHex[] = "0123456789abcdef";
    const bool shortened = token.size() > 40;
    if (shortened) token = token.substr(0, 37);
    std::string out;
    for (const char c : token) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte < 0x7f) {
            out += c;
        } else {
            out += "\\x";
            out += kHex[byte >> 4];
            out += kHex[byte & 15];
        }
    }
    if (shortened) out += "...";
    return out;
}

}  // namespace lnslab::text
