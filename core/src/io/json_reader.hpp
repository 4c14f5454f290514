#pragma once
// A small strict JSON reader (RFC 8259) for the files the core reads as text, such as learned
// models. It builds a plain tree; errors name the line and column. No exceptions, no locale.

#include <string>
#include <string_view>
#include <vector>

#include "lnslab/base/status.hpp"

namespace lnslab::json {

struct Member;

/// One JSON value.
struct Value {
    enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };

    Kind kind = Kind::kNull;
    bool boolean = false;
    double number = 0.0;
    std::string text;                                  ///< a string's contents (UTF-8)
    std::vector<Value> items;                          ///< an array's elements
    std::vector<Member> members;                       ///< an object's members, in file order

    /// The member named `key` of an object (the last one if repeated), or null.
    const Value* find(std::string_view key) const;
    /// True for a number that is a whole number within ±2^53.
    bool is_integer() const;
};

/// One member of an object (a named struct, not std::pair: a pair cannot hold the incomplete Value).
struct Member {
    std::string key;
    Value value;
};

/// Parses `text` as one JSON value (surrounding whitespace allowed). Fails with "line L, column
/// C: what was expected" on malformed input, or when nesting is deeper than 64.
Result<Value> parse(std::string_view text);

/// `text` as a JSON string literal, quotes included, with the characters JSON requires escaped.
std::string quote(std::string_view text);

}  // namespace lnslab::json
