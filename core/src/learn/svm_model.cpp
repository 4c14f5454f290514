#include "lnslab/learn/svm_model.hpp"

#include "learn/model_json.hpp"
#include "lnslab/learn/svm_features.hpp"

namespace lnslab {

namespace {

using model_json::kMaxWhole;
using model_json::number_text;
using model_json::Reader;

constexpr std::string_view kFormat = "lnslab-svm-model";
constexpr std::string_view kNormalisation = "per-query min-max";

constexpr std::pair<SvmSetting, std::string_view> kSettings[] = {
    {SvmSetting::kUnified, "unified"},
    {SvmSetting::kOri, "ori"},
};

}  // namespace

std::string_view svm_setting_name(SvmSetting setting) {
    for (const auto& [s, name] : kSettings) {
        if (s == setting) return name;
    }
    return "";
}

CandidateSource ori_candidate_source() { return {{"random-walk", "intersection"}, 5, 16, 20}; }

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
    model_json::read_training_data(t, m);
    m.iterations = static_cast<int>(t.integer("iterations", 1, 1e9));
    m.best_iteration = static_cast<int>(t.integer("best_iteration", 1, 1e9));
    m.validation_rank = t.real("validation_rank");
    m.c = t.real("c");
    model_json::read_training_run(t, m);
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
    out += model_json::write_training_data(m);
    out += "    \"iterations\": " + std::to_string(m.iterations) + ",\n";
    out += "    \"best_iteration\": " + std::to_string(m.best_iteration) + ",\n";
    out += "    \"validation_rank\": " + number_text(m.validation_rank) + ",\n";
    out += "    \"c\": " + number_text(m.c) + ",\n";
    out += model_json::write_training_run(m);
    out += "  }\n}\n";
    return out;
}

double svm_score(std::span<const double> weights, std::span<const double> features) {
    double score = 0.0;
    for (std::size_t i = 0; i < weights.size() && i < features.size(); ++i) score += weights[i] * features[i];
    return score;
}

}  // namespace lnslab
