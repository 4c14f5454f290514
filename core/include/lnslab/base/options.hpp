#pragma once
/// @file options.hpp
/// Named options of the extension points (strategies, replan solvers, initial solvers). Each
/// registry row declares the options its part reads, with their defaults; front ends set values
/// by name from text (the command line's `--name value`, the page's settings), every value is
/// checked against its declaration when set, and a part reads what it was given, or the
/// declared default, when it is made.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lnslab/base/status.hpp"

namespace lnslab {

/// The kinds of option values.
enum class OptionType {
    kInteger,      ///< a whole number
    kReal,         ///< a finite real number
    kChoice,       ///< one name of a fixed list
    kIntegerList,  ///< comma-separated whole numbers, e.g. "2,4,8"
    kChoiceList,   ///< comma-separated names of a fixed list, e.g. "random-walk,random"
    kText,         ///< any text (e.g. a model file's contents, read by the front end)
};

/// Name of an option type for people and front ends: integer, real, choice, integer-list,
/// choice-list, text.
std::string_view option_type_name(OptionType type);

/// The declaration of one option.
struct OptionSpec {
    std::string_view name;           ///< command-line name without dashes, e.g. "adaptive-reaction"
    OptionType type = OptionType::kInteger;
    std::string_view default_value;  ///< as text, e.g. "0.01" or "2,4,8,16,32" ("none" when optional)
    std::string_view description;    ///< one line
    double min = 0.0;                ///< least value (of each item of a list)
    double max = 0.0;                ///< greatest value (of each item of a list)
    bool min_open = false;           ///< the value must exceed `min` rather than reach it
    bool optional = false;           ///< "none" is accepted, meaning no value (e.g. no limit)
    std::span<const std::string_view> choices = {};  ///< the allowed names of a kChoice(List) option
};

/// OK when `text` is a value `spec` accepts, else a message naming the option and what it takes,
/// e.g. "--adaptive-decay must be a number in [0, 1], got 'nan'".
Status check_option_value(const OptionSpec& spec, std::string_view text);

/// What an option takes, for help texts: "a number in [0, 1]", "one of pp, pbs", ...
std::string describe_option_range(const OptionSpec& spec);

/// Option values given by name, as text. Values are checked against their declaration when set,
/// so a part never sees a malformed one.
class OptionValues {
public:
    /// Sets option `spec.name` to `text` after check_option_value(); replaces an earlier value.
    Status set(const OptionSpec& spec, std::string_view text);
    /// The text given for `name`, or null when none was given.
    const std::string* find(std::string_view name) const;
    /// Every value given, in the order first set.
    const std::vector<std::pair<std::string, std::string>>& entries() const { return values_; }

private:
    std::vector<std::pair<std::string, std::string>> values_;
};

/// What a part reads when it is made: the value given in `values`, else the default of its
/// declaration in `specs`. Asking for an undeclared name is a programming error and yields 0 or
/// an empty value.
class OptionReader {
public:
    /// A reader over `specs` (a registry row's declarations) and `values` (both kept by reference).
    OptionReader(std::span<const OptionSpec> specs, const OptionValues& values) : specs_(specs), values_(values) {}

    /// The value of a kInteger option.
    std::int64_t integer(std::string_view name) const;
    /// The value of a kReal option; +infinity for "none" of an optional one.
    double real(std::string_view name) const;
    /// The value of a kChoice or kText option.
    std::string_view text(std::string_view name) const;
    /// The items of a kIntegerList option.
    std::vector<int> integers(std::string_view name) const;
    /// The items of a kChoiceList option.
    std::vector<std::string_view> names(std::string_view name) const;

private:
    std::string_view raw(std::string_view name) const;

    std::span<const OptionSpec> specs_;
    const OptionValues& values_;
};

}  // namespace lnslab
