#include "lnslab/io/map_format.hpp"

#include <cstdint>
#include <vector>

#include "io/text_lines.hpp"

namespace lnslab {
namespace {

Status line_error(int line, const std::string& what) {
    return Status::error("map line " + std::to_string(line) + ": " + what);
}

// Parses the value of a `height` or `width` header line.
Status parse_side(const text::Line& line, std::string_view key, std::string_view value, int& out) {
    const std::string name(key);
    if (!text::parse_int(value, out)) {
        if (!value.empty() && value.find_first_not_of("+0123456789") == std::string_view::npos) {
            return line_error(line.number, name + " " + text::printable_excerpt(value) + " exceeds the limit of " +
                                               std::to_string(kMaxMapSide));
        }
        return line_error(line.number, name + " is not a number: '" + text::printable_excerpt(value) + "'");
    }
    if (out <= 0) return line_error(line.number, name + " must be positive, got " + std::to_string(out));
    if (out > kMaxMapSide) {
        return line_error(line.number, name + " " + std::to_string(out) + " exceeds the limit of " +
                                           std::to_string(kMaxMapSide));
    }
    return Status::ok();
}

// Maps a MovingAI cell character to passable (1), blocked (0) or unknown (-1).
int cell_kind(char c) {
    switch (c) {
        case '.': case 'G': case 'S': return 1;
        case '@': case 'O': case 'T': case 'W': return 0;
        default: return -1;
    }
}

}  // namespace

Result<Grid> parse_map(std::string_view text) {
    const std::vector<text::Line> lines = text::split_lines(text);
    int height = 0;
    int width = 0;
    int height_line = 0;
    int width_line = 0;
    int type_line = 0;
    std::size_t index = 0;
    bool saw_map = false;
    for (; index < lines.size(); ++index) {
        const text::Line& line = lines[index];
        const std::vector<std::string_view> fields = text::split_fields(line.content);
        if (fields.empty()) continue;  // blank lines in the header are harmless
        const std::string_view key = fields[0];
        if (key == "map") {
            if (fields.size() != 1) return line_error(line.number, "unexpected text after 'map'");
            saw_map = true;
            ++index;
            break;
        }
        int* seen = key == "type" ? &type_line : key == "height" ? &height_line : key == "width" ? &width_line : nullptr;
        if (seen == nullptr) {
            return line_error(line.number, "unexpected '" + text::printable_excerpt(line.content) +
                                               "' in the header (expected type, height, width or map)");
        }
        if (*seen != 0) {
            return line_error(line.number, "duplicate '" + std::string(key) + "' (first given on line " +
                                               std::to_string(*seen) + ")");
        }
        *seen = line.number;
        if (fields.size() != 2) {
            return line_error(line.number, "'" + std::string(key) + "' needs exactly one value");
        }
        if (key == "height") {
            if (Status s = parse_side(line, key, fields[1], height); !s.is_ok()) return s;
        } else if (key == "width") {
            if (Status s = parse_side(line, key, fields[1], width); !s.is_ok()) return s;
        }
    }
    const int header_end = lines.empty() ? 1 : lines.back().number;
    if (!saw_map) return line_error(header_end, "missing 'map' line after the header");
    const int map_line = lines[index - 1].number;
    if (type_line == 0) return line_error(map_line, "missing 'type' in the header");
    if (height_line == 0) return line_error(map_line, "missing 'height' in the header");
    if (width_line == 0) return line_error(map_line, "missing 'width' in the header");

    // Trailing blank lines are tolerated; anything else must be exactly `height` rows.
    std::size_t end = lines.size();
    while (end > index && text::is_blank(lines[end - 1].content)) --end;
    const std::size_t rows = end - index;
    if (rows != static_cast<std::size_t>(height)) {
        const int where = rows < static_cast<std::size_t>(height) ? (end > index ? lines[end - 1].number : map_line)
                                                                 : lines[index + static_cast<std::size_t>(height)].number;
        return line_error(where, "expected " + std::to_string(height) + " rows of cells after 'map' (height " +
                                     std::to_string(height) + ", line " + std::to_string(height_line) +
                                     "), found " + std::to_string(rows));
    }
    std::vector<std::uint8_t> passable(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (int r = 0; r < height; ++r) {
        const text::Line& line = lines[index + static_cast<std::size_t>(r)];
        if (line.content.size() != static_cast<std::size_t>(width)) {
            return line_error(line.number, "row " + std::to_string(r) + " has " + std::to_string(line.content.size()) +
                                               " cells, expected width " + std::to_string(width));
        }
        for (int c = 0; c < width; ++c) {
            const char ch = line.content[static_cast<std::size_t>(c)];
            const int kind = cell_kind(ch);
            if (kind < 0) {
                const std::string shown = (ch >= 32 && ch < 127) ? std::string("'") + ch + "'"
                                                                 : "byte " + std::to_string(static_cast<unsigned char>(ch));
                return line_error(line.number, "unknown cell " + shown + " at column " + std::to_string(c) +
                                                   " (expected . G S passable or @ O T W blocked)");
            }
            passable[static_cast<std::size_t>(r) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)] =
                static_cast<std::uint8_t>(kind);
        }
    }
    return Grid(width, height, std::move(passable));
}

std::string write_map(const Grid& grid) {
    std::string out = "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " +
                      std::to_string(grid.width()) + "\nmap\n";
    out.reserve(out.size() + static_cast<std::size_t>(grid.cell_count() + grid.height()));
    for (int r = 0; r < grid.height(); ++r) {
        for (int c = 0; c < grid.width(); ++c) out.push_back(grid.passable(grid.vertex(r, c)) ? '.' : '@');
        out.push_back('\n');
    }
    return out;
}

}  // namespace lnslab
