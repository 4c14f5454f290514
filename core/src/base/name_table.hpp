#pragma once
// Lookups in a fixed table of (kind, command-line name) pairs, shared by every option enum.

#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace lnslab {

template <class Kind>
using NameTable = std::span<const std::pair<Kind, std::string_view>>;

/// The name of `kind` in `table` ("unknown" if absent).
template <class Kind>
std::string_view name_in(NameTable<Kind> table, Kind kind) {
    for (const auto& [k, name] : table) {
        if (k == kind) return name;
    }
    return "unknown";
}

/// The kind named `name` in `table`, if any.
template <class Kind>
std::optional<Kind> kind_named(NameTable<Kind> table, std::string_view name) {
    for (const auto& [k, n] : table) {
        if (n == name) return k;
    }
    return std::nullopt;
}

/// Every name in `table`, in table order.
template <class Kind>
std::vector<std::string_view> names_in(NameTable<Kind> table) {
    std::vector<std::string_view> names;
    for (const auto& entry : table) names.push_back(entry.second);
    return names;
}

/// The entry of `entries` (rows with a `name` member) named `name`, or null: how every registry
/// finds its rows.
template <class Entry>
const Entry* find_named(std::span<const Entry> entries, std::string_view name) {
    for (const Entry& entry : entries) {
        if (entry.name == name) return &entry;
    }
    return nullptr;
}

}  // namespace lnslab
