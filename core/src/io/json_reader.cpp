#include "io/json_reader.hpp"

#include <cmath>
#include <cstdint>
#include <utility>

#include "io/text_lines.hpp"

namespace lnslab::json {
namespace {

constexpr int kMaxDepth = 64;

class Parser {
public:
    explicit Parser(std::string_view text) : text_(text) {}

    Result<Value> parse_document() {
        Value value;
        skip_space();
        if (!parse_value(value, 0)) return failure();
        skip_space();
        if (pos_ != text_.size()) {
            fail("unexpected text after the JSON value");
            return failure();
        }
        return value;
    }

private:
    bool at_end() const { return pos_ >= text_.size(); }
    char peek() const { return at_end() ? '\0' : text_[pos_]; }

    void skip_space() {
        while (!at_end() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) ++pos_;
    }

    bool fail(std::string what) {
        if (error_.empty()) {
            error_ = std::move(what);
            error_pos_ = pos_;
        }
        return false;
    }

    Status failure() const {
        int line = 1;
        int column = 1;
        for (std::size_t i = 0; i < error_pos_ && i < text_.size(); ++i) {
            if (text_[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        return Status::error("line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + error_);
    }

    bool literal(std::string_view word) {
        if (text_.substr(pos_, word.size()) != word) return fail("expected a JSON value");
        pos_ += word.size();
        return true;
    }

    bool parse_value(Value& out, int depth) {
        if (depth > kMaxDepth) return fail("nested deeper than 64 levels");
        switch (peek()) {
            case '{': return parse_object(out, depth);
            case '[': return parse_array(out, depth);
            case '"': out.kind = Value::Kind::kString; return parse_string(out.text);
            case 't': out.kind = Value::Kind::kBool; out.boolean = true; return literal("true");
            case 'f': out.kind = Value::Kind::kBool; out.boolean = false; return literal("false");
            case 'n': out.kind = Value::Kind::kNull; return literal("null");
            default: return parse_number(out);
        }
    }

    bool parse_object(Value& out, int depth) {
        out.kind = Value::Kind::kObject;
        ++pos_;  // '{'
        skip_space();
        if (peek() == '}') {
            ++pos_;
            return true;
        }
        for (;;) {
            skip_space();
            if (peek() != '"') return fail("expected a member name in double quotes");
            std::string key;
            if (!parse_string(key)) return false;
            skip_space();
            if (peek() != ':') return fail("expected ':' after a member name");
            ++pos_;
            skip_space();
            Value value;
            if (!parse_value(value, depth + 1)) return false;
            out.members.push_back({std::move(key), std::move(value)});
            skip_space();
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            if (peek() == '}') {
                ++pos_;
                return true;
            }
            return fail("expected ',' or '}' in an object");
        }
    }

    bool parse_array(Value& out, int depth) {
        out.kind = Value::Kind::kArray;
        ++pos_;  // '['
        skip_space();
        if (peek() == ']') {
            ++pos_;
            return true;
        }
        for (;;) {
            skip_space();
            Value value;
            if (!parse_value(value, depth + 1)) return false;
            out.items.push_back(std::move(value));
            skip_space();
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            if (peek() == ']') {
                ++pos_;
                return true;
            }
            return fail("expected ',' or ']' in an array");
        }
    }

    static void append_utf8(std::string& out, std::uint32_t code) {
        if (code < 0x80) {
            out += static_cast<char>(code);
        } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
        } else if (code < 0x10000) {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (code >> 18));
            out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
        }
    }

    bool parse_hex4(std::uint32_t& out) {
        out = 0;
        for (int i = 0; i < 4; ++i) {
            const char c = peek();
            std::uint32_t digit;
            if (c >= '0' && c <= '9') {
                digit = static_cast<std::uint32_t>(c - '0');
            } else if (c >= 'a' && c <= 'f') {
                digit = static_cast<std::uint32_t>(c - 'a' + 10);
            } else if (c >= 'A' && c <= 'F') {
                digit = static_cast<std::uint32_t>(c - 'A' + 10);
            } else {
                return fail("expected four hex digits after \\u");
            }
            out = out * 16 + digit;
            ++pos_;
        }
        return true;
    }

    bool parse_string(std::string& out) {
        ++pos_;  // opening quote
        for (;;) {
            if (at_end()) return fail("unterminated string");
            const char c = text_[pos_];
            if (c == '"') {
                ++pos_;
                return true;
            }
            if (static_cast<unsigned char>(c) < 0x20) return fail("control character in a string");
            if (c != '\\') {
                out += c;
                ++pos_;
                continue;
            }
            ++pos_;
            const char e = peek();
            ++pos_;
            switch (e) {
                case '"': out += '"'; break;
                case '\\': out += '\\'; break;
                case '/': out += '/'; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'n': out += '\n'; break;
                case 'r': out += '\r'; break;
                case 't': out += '\t'; break;
                case 'u': {
                    std::uint32_t code;
                    if (!parse_hex4(code)) return false;
                    if (code >= 0xD800 && code < 0xDC00) {  // a surrogate pair
                        std::uint32_t low;
                        if (text_.substr(pos_, 2) != "\\u") return fail("lone high surrogate in \\u escape");
                        pos_ += 2;
                        if (!parse_hex4(low)) return false;
                        if (low < 0xDC00 || low >= 0xE000) return fail("bad low surrogate in \\u escape");
                        code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
                    } else if (code >= 0xDC00 && code < 0xE000) {
                        return fail("lone low surrogate in \\u escape");
                    }
                    append_utf8(out, code);
                    break;
                }
                default: --pos_; return fail("unknown escape in a string");
            }
        }
    }

    bool parse_number(Value& out) {
        const std::size_t start = pos_;
        auto digits = [this] {
            const std::size_t first = pos_;
            while (!at_end() && peek() >= '0' && peek() <= '9') ++pos_;
            return pos_ > first;
        };
        if (peek() == '-') ++pos_;
        if (peek() == '0') {
            ++pos_;
        } else if (!digits()) {
            pos_ = start;
            return fail("expected a JSON value");
        }
        if (peek() == '.') {
            ++pos_;
            if (!digits()) return fail("expected digits after '.'");
        }
        if (peek() == 'e' || peek() == 'E') {
            ++pos_;
            if (peek() == '+' || peek() == '-') ++pos_;
            if (!digits()) return fail("expected digits in the exponent");
        }
        out.kind = Value::Kind::kNumber;
        if (!text::parse_real(text_.substr(start, pos_ - start), out.number)) {
            pos_ = start;
            return fail("number too long or out of range");
        }
        return true;
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::string error_;
    std::size_t error_pos_ = 0;
};

}  // namespace

const Value* Value::find(std::string_view key) const {
    const Value* found = nullptr;
    for (const auto& [name, value] : members) {
        if (name == key) found = &value;
    }
    return found;
}

bool Value::is_integer() const {
    return kind == Kind::kNumber && std::floor(number) == number && std::fabs(number) <= 9007199254740992.0;
}

Result<Value> parse(std::string_view text) { return Parser(text).parse_document(); }

std::string quote(std::string_view text) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out = "\"";
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"') {
            out += "\\\"";
        } else if (c == '\\') {
            out += "\\\\";
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (byte < 0x20) {
            out += "\\u00";
            out += kHex[byte >> 4];
            out += kHex[byte & 15];
        } else {
            out += c;
        }
    }
    return out + "\"";
}

}  // namespace lnslab::json
