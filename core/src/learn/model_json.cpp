#include "learn/model_json.hpp"

#include <cstdio>

namespace lnslab::model_json {

std::string number_text(double x) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    return buffer;
}

std::string hex64(std::uint64_t x) {
    char buffer[20];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(x));
    return buffer;
}

const json::Value* Reader::member(std::string_view key, json::Value::Kind kind, std::string_view what) {
    const json::Value* v = object_.find(key);
    if (v == nullptr) return fail("\"" + std::string(key) + "\" is missing");
    if (v->kind != kind) return fail("\"" + std::string(key) + "\" must be " + std::string(what));
    return v;
}

std::string Reader::text(std::string_view key) {
    const json::Value* v = member(key, json::Value::Kind::kString, "a string");
    return v != nullptr ? v->text : std::string();
}

double Reader::real(std::string_view key) {
    const json::Value* v = member(key, json::Value::Kind::kNumber, "a number");
    return v != nullptr ? v->number : 0.0;
}

std::int64_t Reader::integer(std::string_view key, double low, double high) {
    const json::Value* v = member(key, json::Value::Kind::kNumber, "a whole number");
    if (v == nullptr) return 0;
    if (!v->is_integer() || v->number < low || v->number > high) {
        fail("\"" + std::string(key) + "\" must be a whole number in [" + number_text(low) + ", " + number_text(high) +
             "], got " + number_text(v->number));
        return 0;
    }
    return static_cast<std::int64_t>(v->number);
}

std::nullptr_t Reader::fail(std::string message) {
    if (error_.empty()) error_ = where_ + message;
    return nullptr;
}

void read_map(Reader& reader, MapIdentity& map) {
    map.name = reader.text("map");
    map.width = static_cast<int>(reader.integer("map_width", 1, 1e9));
    map.height = static_cast<int>(reader.integer("map_height", 1, 1e9));
    map.free_cells = static_cast<int>(reader.integer("map_free_cells", 0, 1e9));
    const std::string hash = reader.text("map_hash");
    if (!reader.ok()) return;
    std::uint64_t h = 0;
    bool hex = hash.size() == 16;
    for (const char c : hash) {
        const bool digit = c >= '0' && c <= '9';
        const bool letter = c >= 'a' && c <= 'f';
        hex = hex && (digit || letter);
        h = h * 16 + static_cast<std::uint64_t>(digit ? c - '0' : c - 'a' + 10);
    }
    if (!hex) reader.fail("\"map_hash\" must be 16 lower-case hex digits");
    map.hash = h;
}

std::string write_map(const MapIdentity& map, std::string_view indent) {
    const std::string i(indent);
    std::string out;
    out += i + "\"map\": " + json::quote(map.name) + ",\n";
    out += i + "\"map_width\": " + std::to_string(map.width) + ",\n";
    out += i + "\"map_height\": " + std::to_string(map.height) + ",\n";
    out += i + "\"map_free_cells\": " + std::to_string(map.free_cells) + ",\n";
    out += i + "\"map_hash\": " + json::quote(hex64(map.hash)) + ",\n";
    return out;
}

void read_source(Reader& reader, CandidateSource& source) {
    const json::Value* strategies =
        reader.member("base_strategies", json::Value::Kind::kArray, "an array of strategy names");
    if (strategies != nullptr) {
        for (const json::Value& s : strategies->items) {
            if (s.kind != json::Value::Kind::kString) {
                reader.fail("\"base_strategies\" must hold strategy names");
                break;
            }
            source.strategies.push_back(s.text);
        }
        if (reader.ok() && source.strategies.empty()) reader.fail("\"base_strategies\" is empty");
    }
    source.min_size = static_cast<int>(reader.integer("min_size", 1, 1e6));
    source.max_size = static_cast<int>(reader.integer("max_size", 1, 1e6));
    if (reader.ok() && source.min_size > source.max_size) reader.fail("\"min_size\" exceeds \"max_size\"");
    source.count = static_cast<int>(reader.integer("candidates", 1, 1e6));
}

std::string write_source(const CandidateSource& source, std::string_view indent) {
    const std::string i(indent);
    std::string out = i + "\"base_strategies\": [";
    for (std::size_t k = 0; k < source.strategies.size(); ++k) out += (k == 0 ? "" : ", ") + json::quote(source.strategies[k]);
    out += "],\n";
    out += i + "\"min_size\": " + std::to_string(source.min_size) + ",\n";
    out += i + "\"max_size\": " + std::to_string(source.max_size) + ",\n";
    out += i + "\"candidates\": " + std::to_string(source.count) + ",\n";
    return out;
}

}  // namespace lnslab::model_json
