#pragma once
// What the model files (SVM-LNS, Neural-LNS) share: reading members of a JSON object with the
// first problem named, numbers written so that they read back exactly, and the training map's
// members.

#include <cstdint>
#include <string>
#include <string_view>

#include "io/json_reader.hpp"
#include "lnslab/learn/candidates.hpp"
#include "lnslab/learn/map_identity.hpp"

namespace lnslab::model_json {

/// The largest whole number a JSON double holds exactly (2^53).
inline constexpr double kMaxWhole = 9007199254740992.0;

/// `x` in 17 significant digits (reads back bit for bit).
std::string number_text(double x);

/// `x` as 16 lower-case hex digits.
std::string hex64(std::uint64_t x);

/// Reads members of one JSON object, remembering the first problem as "<where>\"key\" ...".
/// Accessors of a missing or malformed member return a zero value once a problem is recorded.
class Reader {
public:
    /// A reader of `object` (kept by reference); `where` prefixes its messages, e.g. "training: ".
    Reader(const json::Value& object, std::string where) : object_(object), where_(std::move(where)) {}

    /// The member `key` of kind `kind`, or null (and a problem naming it as `what`).
    const json::Value* member(std::string_view key, json::Value::Kind kind, std::string_view what);
    /// The string member `key`.
    std::string text(std::string_view key);
    /// The number member `key`.
    double real(std::string_view key);
    /// The whole number member `key`, within [low, high].
    std::int64_t integer(std::string_view key, double low, double high);
    /// Records `message` (with the prefix) unless a problem is recorded already; returns null.
    std::nullptr_t fail(std::string message);
    /// True while no problem is recorded.
    bool ok() const { return error_.empty(); }
    /// The first problem.
    const std::string& error() const { return error_; }

private:
    const json::Value& object_;
    std::string where_;
    std::string error_;
};

/// Reads the members map, map_width, map_height, map_free_cells and map_hash into `map`.
void read_map(Reader& reader, MapIdentity& map);

/// The members read_map() reads, one a line with `indent`, each followed by ",\n".
std::string write_map(const MapIdentity& map, std::string_view indent);

/// Reads the members base_strategies, min_size, max_size and candidates into `source`.
void read_source(Reader& reader, CandidateSource& source);

/// The members read_source() reads, as write_map() writes its members.
std::string write_source(const CandidateSource& source, std::string_view indent);

// The "training" members both model kinds have (their structs name them alike): first what the
// data was (map, agents, candidate source, runs, scenes, validation_scenes), last how the run went
// (seed, seconds, cpu_seconds, command: the object's last member).

/// Reads the leading training members into `m`.
template <class Training>
void read_training_data(Reader& t, Training& m) {
    read_map(t, m.map);
    m.agents = static_cast<int>(t.integer("agents", 1, 1e9));
    read_source(t, m.source);
    m.runs = static_cast<int>(t.integer("runs", 1, 1e6));
    m.scenes = static_cast<int>(t.integer("scenes", 1, 1e6));
    m.validation_scenes = static_cast<int>(t.integer("validation_scenes", 0, 1e6));
}

/// The members read_training_data() reads, indented for the "training" object.
template <class Training>
std::string write_training_data(const Training& m) {
    std::string out = write_map(m.map, "    ");
    out += "    \"agents\": " + std::to_string(m.agents) + ",\n";
    out += write_source(m.source, "    ");
    out += "    \"runs\": " + std::to_string(m.runs) + ",\n";
    out += "    \"scenes\": " + std::to_string(m.scenes) + ",\n";
    out += "    \"validation_scenes\": " + std::to_string(m.validation_scenes) + ",\n";
    return out;
}

/// Reads the trailing training members into `m`.
template <class Training>
void read_training_run(Reader& t, Training& m) {
    m.seed = static_cast<std::uint64_t>(t.integer("seed", 0, kMaxWhole));
    m.seconds = t.real("seconds");
    m.cpu_seconds = t.real("cpu_seconds");
    m.command = t.text("command");
}

/// The members read_training_run() reads, the last without a comma.
template <class Training>
std::string write_training_run(const Training& m) {
    std::string out = "    \"seed\": " + std::to_string(m.seed) + ",\n";
    out += "    \"seconds\": " + number_text(m.seconds) + ",\n";
    out += "    \"cpu_seconds\": " + number_text(m.cpu_seconds) + ",\n";
    out += "    \"command\": " + json::quote(m.command) + "\n";
    return out;
}

}  // namespace lnslab::model_json
