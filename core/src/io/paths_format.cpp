#include "lnslab/io/paths_format.hpp"

#include "io/text_lines.hpp"

namespace lnslab {

std::string write_paths(const Grid& grid, const Solution& solution) {
    std::string out;
    for (std::size_t i = 0; i < solution.size(); ++i) {
        out += "Agent " + std::to_string(i) + ":";
        const char* separator = " ";
        for (const std::int32_t v : solution[i]) {
            out += separator;
            out += "(" + std::to_string(grid.column(v)) + "," + std::to_string(grid.row(v)) + ")";
            separator = "->";
        }
        out += '\n';
    }
    return out;
}

namespace {

// A cursor over one line of a paths file, for strict parsing with column numbers.
class LineReader {
public:
    explicit LineReader(std::string_view line) : line_(line) {}

    void skip_blanks() {
        while (at_ < line_.size() && (line_[at_] == ' ' || line_[at_] == '\t')) ++at_;
    }
    bool done() const { return at_ == line_.size(); }
    // Consumes `token` if the line continues with it.
    bool take(std::string_view token) {
        if (line_.substr(at_, token.size()) != token) return false;
        at_ += token.size();
        return true;
    }
    // Consumes a decimal integer (optional sign); false, consuming nothing, if there is none.
    bool take_int(int& out) {
        std::size_t end = at_;
        if (end < line_.size() && (line_[end] == '-' || line_[end] == '+')) ++end;
        while (end < line_.size() && line_[end] >= '0' && line_[end] <= '9') ++end;
        if (!text::parse_int(line_.substr(at_, end - at_), out)) return false;
        at_ = end;
        return true;
    }
    // 1-based column of the cursor.
    int column() const { return static_cast<int>(at_) + 1; }
    // What follows the cursor, for messages.
    std::string rest() const { return done() ? "the end of the line" : "'" + text::printable_excerpt(line_.substr(at_)) + "'"; }

private:
    std::string_view line_;
    std::size_t at_ = 0;
};

}  // namespace

Result<Solution> parse_paths(std::string_view text, const Grid& grid) {
    Solution solution;
    for (const text::Line& line : text::split_lines(text)) {
        if (text::is_blank(line.content)) continue;
        LineReader in(line.content);
        auto fail_at = [&](int column, const std::string& what) {
            return Status::error("paths line " + std::to_string(line.number) + ", column " + std::to_string(column) +
                                 ": " + what);
        };
        auto fail = [&](const std::string& what) { return fail_at(in.column(), what); };
        const std::string expected = "Agent " + std::to_string(solution.size()) + ":";
        if (!in.take(expected)) return fail("expected '" + expected + "'");
        Path path;
        for (;;) {
            in.skip_blanks();
            if (in.done() && !path.empty()) break;  // after a trailing "->"
            int x = 0;
            int y = 0;
            const int opened_at = in.column();
            if (!in.take("(")) return fail("expected '(' to start a coordinate, found " + in.rest());
            in.skip_blanks();
            if (!in.take_int(x)) return fail("expected the x coordinate, found " + in.rest());
            in.skip_blanks();
            if (!in.take(",")) return fail("expected ',' after x, found " + in.rest());
            in.skip_blanks();
            if (!in.take_int(y)) return fail("expected the y coordinate, found " + in.rest());
            in.skip_blanks();
            if (!in.take(")")) return fail("expected ')' after y, found " + in.rest());
            if (!grid.contains(y, x)) {
                return fail_at(opened_at, "(" + std::to_string(x) + "," + std::to_string(y) + ") is outside the map");
            }
            path.push_back(grid.vertex(y, x));
            in.skip_blanks();
            if (in.done()) break;
            if (!in.take("->")) return fail("expected '->' or the end of the line, found " + in.rest());
        }
        solution.push_back(std::move(path));
    }
    return solution;
}

}  // namespace lnslab
