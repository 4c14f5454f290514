#include "lnslab/learn/svm_model.hpp"

#include <cmath>
#include <cstdio>

#include "io/json_reader.hpp"
#include "lnslab/learn/svm_features.hpp"

namespace lnslab {

namespace {

constexpr std::string_view kFormat = "lnslab-svm-model";
constexpr std::string_view kNormalisation = "per-query min-max";

constexpr std::pair<SvmSetting, std::string_view> kSettings[] = {
    {SvmSetting::kUnified, "unified"},
    {SvmSetting::kOri, "ori"},
};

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

// Reads members of one JSON object, remembering the first problem as "<where>: ...".
class Reader {
public:
    Reader(const json::Value& object, std::string where) : object_(object), where_(std::move(where)) {}

    const json::Value* member(std::string_view key, json::Value::Kind kind, std::string_view what) {
        const json::Value* v = object_.find(key);
        if (v == nullptr) return fail("\"" + std::string(key) + "\" is missing");
        if (v->kind != kind) return fail("\"" + std::string(key) + "\" must be " + std::string(what));
        return v;
    }
    std::string text(std::string_view key) {
        const json::Value* v = member(key, json::Value::Kind::kString, "a string");
        return v != nullptr ? v->text : std::string();
    }
    double real(std::string_view key) {
        const json::Value* v = member(key, json::Value::Kind::kNumber, "a number");
        return v != nullptr ? v->number : 0.0;
    }
    std::int64_t integer(std::string_view key, double low, double high) {
        const json::Value* v = member(key, json::Value::Kind::kNumber, "a whole number");
        if (v == nullptr) return 0;
        if (!v->is_integer() || v->number < low || v->number > high) {
            fail("\"" + std::string(key) + "\" must be a whole number in [" + number_text(low) + ", " +
                 number_text(high) + "], got " + number_text(v->number));
            return 0;
        }
        return static_cast<std::int64_t>(v->number);
    }
    std::nullptr_t fail(std::string message) {
        if (error_.empty()) error_ = where_ + message;
        return nullptr;
    }
    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }

private:
    const json::Value& object_;
    std::string where_;
    std::string error_;
};

constexpr double kMaxWhole = 9007199254740992.0;

}  // namespace

std::string_view svm_setting_name(SvmSetting setting) {
    for (const auto& [s, name] : kSettings) {
        if (s == setting) return name;
    }
    return "";
}

CandidateSource ori_candidate_source() { return {{"random-walk", "intersection"}, 5, 16, 20}; }

MapIdentity MapIdentity::of(const Grid& grid, std::string name) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a
    for (const std::uint8_t cell : grid.passability()) {
        hash ^= cell;
        hash *= 0x100000001b3ULL;
    }
    return {std::move(name), grid.width(), grid.height(), grid.free_cell_count(), hash};
}

Result<SvmModel> parse_svm_model(std::string_view text) {
    Result<json::Value> parsed = json::parse(text);
    if (!parsed.is_ok()) return Status::error("not JSON: " + parsed.message());
    const json::Value& root = parsed.value();
    const json::Value* format = root.kind == json::Value::Kind::kObject ? root.find("format") : nullptr;
    if (format == nullptr || format->kind != json::Value::Kind::kString || format->text != kFormat) {
        return Status::error("not an lnslab SVM model (it has no \"format\": \"" + std::string(kFormat) + "\")");
    }
    Reader top(root, "");
    const std::int64_t version = top.integer("version", 0, kMaxWhole);
    if (top.ok() && version != kSvmModelVersion) {
        return Status::error("model format version " + std::to_string(version) + " is not supported (this lnslab reads version " +
                             std::to_string(kSvmModelVersion) + ")");
    }
    SvmModel model;
    const std::string setting = top.text("setting");
    bool known_setting = false;
    for (const auto& [s, name] : kSettings) {
        if (name == setting) {
            model.setting = s;
            known_setting = true;
        }
    }
    if (top.ok() && !known_setting) top.fail("\"setting\" must be \"unified\" or \"ori\", got \"" + setting + "\"");
    const std::int64_t features = top.integer("features", 0, kMaxWhole);
    if (top.ok() && features != kNeighborhoodFeatureCount) {
        top.fail("the model has " + std::to_string(features) + " features; lnslab's SVM uses " +
                 std::to_string(kNeighborhoodFeatureCount));
    }
    const std::string normalisation = top.text("normalisation");
    if (top.ok() && normalisation != kNormalisation) {
        top.fail("\"normalisation\" must be \"" + std::string(kNormalisation) + "\", got \"" + normalisation + "\"");
    }
    const json::Value* weights = top.member("weights", json::Value::Kind::kArray, "an array of numbers");
    if (top.ok()) {
        if (static_cast<int>(weights->items.size()) != kNeighborhoodFeatureCount) {
            top.fail("\"weights\" must hold " + std::to_string(kNeighborhoodFeatureCount) + " numbers, got " +
                     std::to_string(weights->items.size()));
        }
        for (const json::Value& w : weights->items) {
            if (!top.ok()) break;
            if (w.kind != json::Value::Kind::kNumber) top.fail("\"weights\" must hold numbers only");
            model.weights.push_back(w.number);
        }
    }
    const json::Value* training = top.member("training", json::Value::Kind::kObject, "an object");
    if (!top.ok()) return Status::error(top.error());

    Reader t(*training, "training: ");
    SvmTraining& m = model.training;
    m.map.name = t.text("map");
    m.map.width = static_cast<int>(t.integer("map_width", 1, 1e9));
    m.map.height = static_cast<int>(t.integer("map_height", 1, 1e9));
    m.map.free_cells = static_cast<int>(t.integer("map_free_cells", 0, 1e18));
    const std::string hash = t.text("map_hash");
    if (t.ok()) {
        std::uint64_t h = 0;
        bool hex = hash.size() == 16;
        for (const char c : hash) {
            const bool digit = c >= '0' && c <= '9';
            const bool letter = c >= 'a' && c <= 'f';
            hex = hex && (digit || letter);
            h = h * 16 + static_cast<std::uint64_t>(digit ? c - '0' : c - 'a' + 10);
        }
        if (!hex) t.fail("\"map_hash\" must be 16 lower-case hex digits");
        m.map.hash = h;
    }
    m.agents = static_cast<int>(t.integer("agents", 1, 1e9));
    const json::Value* strategies = t.member("base_strategies", json::Value::Kind::kArray, "an array of strategy names");
    if (strategies != nullptr) {
        for (const json::Value& s : strategies->items) {
            if (s.kind != json::Value::Kind::kString) {
                t.fail("\"base_strategies\" must hold strategy names");
                break;
            }
            m.source.strategies.push_back(s.text);
        }
        if (t.ok() && m.source.strategies.empty()) t.fail("\"base_strategies\" is empty");
    }
    m.source.min_size = static_cast<int>(t.integer("min_size", 1, 1e6));
    m.source.max_size = static_cast<int>(t.integer("max_size", 1, 1e6));
    if (t.ok() && m.source.min_size > m.source.max_size) t.fail("\"min_size\" exceeds \"max_size\"");
    m.source.count = static_cast<int>(t.integer("candidates", 1, 1e6));
    m.runs = static_cast<int>(t.integer("runs", 1, 1e6));
    m.scenes = static_cast<int>(t.integer("scenes", 1, 1e6));
    m.validation_scenes = static_cast<int>(t.integer("validation_scenes", 0, 1e6));
    m.iterations = static_cast<int>(t.integer("iterations", 1, 1e9));
    m.best_iteration = static_cast<int>(t.integer("best_iteration", 1, 1e9));
    m.validation_rank = t.real("validation_rank");
    m.c = t.real("c");
    m.seed = static_cast<std::uint64_t>(t.integer("seed", 0, kMaxWhole));
    m.seconds = t.real("seconds");
    m.cpu_seconds = t.real("cpu_seconds");
    m.command = t.text("command");
    if (!t.ok()) return Status::error(t.error());
    if (model.setting == SvmSetting::kOri) {
        const CandidateSource ori = ori_candidate_source();
        if (m.source.strategies != ori.strategies || m.source.min_size != ori.min_size || m.source.max_size != ori.max_size) {
            return Status::error("an \"ori\" model's candidates must come from random-walk and intersection with sizes 5..16");
        }
    }
    return model;
}

std::string write_svm_model(const SvmModel& model) {
    const SvmTraining& m = model.training;
    std::string out = "{\n";
    out += "  \"format\": " + json::quote(kFormat) + ",\n";
    out += "  \"version\": " + std::to_string(kSvmModelVersion) + ",\n";
    out += "  \"setting\": " + json::quote(svm_setting_name(model.setting)) + ",\n";
    out += "  \"features\": " + std::to_string(model.weights.size()) + ",\n";
    out += "  \"normalisation\": " + json::quote(kNormalisation) + ",\n";
    out += "  \"weights\": [";
    for (std::size_t i = 0; i < model.weights.size(); ++i) {
        out += (i == 0 ? "" : i % 4 == 0 ? ",\n    " : ", ") + number_text(model.weights[i]);
    }
    out += "],\n";
    out += "  \"training\": {\n";
    out += "    \"map\": " + json::quote(m.map.name) + ",\n";
    out += "    \"map_width\": " + std::to_string(m.map.width) + ",\n";
    out += "    \"map_height\": " + std::to_string(m.map.height) + ",\n";
    out += "    \"map_free_cells\": " + std::to_string(m.map.free_cells) + ",\n";
    out += "    \"map_hash\": " + json::quote(hex64(m.map.hash)) + ",\n";
    out += "    \"agents\": " + std::to_string(m.agents) + ",\n";
    out += "    \"base_strategies\": [";
    for (std::size_t i = 0; i < m.source.strategies.size(); ++i) out += (i == 0 ? "" : ", ") + json::quote(m.source.strategies[i]);
    out += "],\n";
    out += "    \"min_size\": " + std::to_string(m.source.min_size) + ",\n";
    out += "    \"max_size\": " + std::to_string(m.source.max_size) + ",\n";
    out += "    \"candidates\": " + std::to_string(m.source.count) + ",\n";
    out += "    \"runs\": " + std::to_string(m.runs) + ",\n";
    out += "    \"scenes\": " + std::to_string(m.scenes) + ",\n";
    out += "    \"validation_scenes\": " + std::to_string(m.validation_scenes) + ",\n";
    out += "    \"iterations\": " + std::to_string(m.iterations) + ",\n";
    out += "    \"best_iteration\": " + std::to_string(m.best_iteration) + ",\n";
    out += "    \"validation_rank\": " + number_text(m.validation_rank) + ",\n";
    out += "    \"c\": " + number_text(m.c) + ",\n";
    out += "    \"seed\": " + std::to_string(m.seed) + ",\n";
    out += "    \"seconds\": " + number_text(m.seconds) + ",\n";
    out += "    \"cpu_seconds\": " + number_text(m.cpu_seconds) + ",\n";
    out += "    \"command\": " + json::quote(m.command) + "\n";
    out += "  }\n}\n";
    return out;
}

Status check_model_map(const SvmModel& model, const Grid& grid) {
    const MapIdentity& trained = model.training.map;
    const MapIdentity here = MapIdentity::of(grid, "");
    const std::string size = std::to_string(trained.width) + "x" + std::to_string(trained.height);
    if (trained.width != here.width || trained.height != here.height) {
        return Status::error("the model was trained on map '" + trained.name + "' (" + size + "), not on this " +
                             std::to_string(here.width) + "x" + std::to_string(here.height) + " map");
    }
    if (trained.free_cells != here.free_cells || trained.hash != here.hash) {
        return Status::error("the model was trained on map '" + trained.name + "' (" + size +
                             "), whose obstacles differ from this map's");
    }
    return Status::ok();
}

double svm_score(std::span<const double> weights, std::span<const double> features) {
    double score = 0.0;
    for (std::size_t i = 0; i < weights.size() && i < features.size(); ++i) score += weights[i] * features[i];
    return score;
}

}  // namespace lnslab
