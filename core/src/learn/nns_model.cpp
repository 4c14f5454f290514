#include "lnslab/learn/nns_model.hpp"

#include "base/name_table.hpp"
#include "learn/model_json.hpp"

namespace lnslab {

namespace {

using model_json::kMaxWhole;
using model_json::number_text;
using model_json::Reader;

constexpr std::string_view kFormat = "lnslab-nns-model";

constexpr std::pair<NnsSetting, std::string_view> kSettings[] = {
    {NnsSetting::kUnified, "unified"},
    {NnsSetting::kOri, "ori"},
};

constexpr std::pair<NnsDiversity, std::string_view> kDiversities[] = {
    {NnsDiversity::kAtMost, "at-most"},
    {NnsDiversity::kBelow, "below"},
    {NnsDiversity::kNone, "none"},
};

void read_pooling(Reader& top, NnsPooling& pooling) {
    const json::Value* object = top.member("pooling", json::Value::Kind::kObject, "an object");
    if (object == nullptr) return;
    Reader p(*object, "pooling: ");
    pooling.space = static_cast<int>(p.integer("space", 1, 1024));
    pooling.time = static_cast<int>(p.integer("time", 1, 1024));
    pooling.cutoff = static_cast<int>(p.integer("cutoff", 1, 1e6));
    if (!p.ok()) top.fail(p.error());
}

void read_widths(Reader& top, std::vector<int>& widths) {
    const json::Value* list = top.member("widths", json::Value::Kind::kArray, "an array of whole numbers");
    if (list == nullptr) return;
    widths.clear();
    for (const json::Value& w : list->items) {
        if (w.kind != json::Value::Kind::kNumber || !w.is_integer() || w.number < 1 || w.number > 65536) {
            top.fail("\"widths\" must hold whole numbers in [1, 65536]");
            return;
        }
        widths.push_back(static_cast<int>(w.number));
    }
    if (widths.size() < 2) {
        top.fail("\"widths\" must hold the embedding's width and at least one stage's");
    } else if (widths[0] % 2 != 0) {
        top.fail("\"widths\" must start with an even embedding width (half for the current paths, half for the shortest)");
    }
}

}  // namespace

std::string_view nns_setting_name(NnsSetting setting) { return name_in<NnsSetting>(kSettings, setting); }

CandidateSource ori_nns_candidate_source(std::string_view map_name) {
    if (map_name == "empty-32-32") return {{"random"}, 50, 50, kNnsCandidates};
    if (map_name == "ost003d") return {{"random-walk"}, 10, 10, kNnsCandidates};
    return {{"random-walk"}, 25, 25, kNnsCandidates};
}

Result<NnsModel> parse_nns_model(std::string_view text) {
    Result<json::Value> parsed = json::parse(text);
    if (!parsed.is_ok()) return Status::error("not JSON: " + parsed.message());
    const json::Value& root = parsed.value();
    const json::Value* format = root.kind == json::Value::Kind::kObject ? root.find("format") : nullptr;
    if (format == nullptr || format->kind != json::Value::Kind::kString || format->text != kFormat) {
        return Status::error("not an lnslab NNS model (it has no \"format\": \"" + std::string(kFormat) + "\")");
    }
    Reader top(root, "");
    const std::int64_t version = top.integer("version", 0, kMaxWhole);
    if (top.ok() && version != kNnsModelVersion) {
        return Status::error("model format version " + std::to_string(version) +
                             " is not supported (this lnslab reads version " + std::to_string(kNnsModelVersion) + ")");
    }
    NnsModel model;
    const std::string setting = top.text("setting");
    if (const auto named = kind_named<NnsSetting>(kSettings, setting)) {
        model.setting = *named;
    } else if (top.ok()) {
        top.fail("\"setting\" must be \"unified\" or \"ori\", got \"" + setting + "\"");
    }
    model.weights_file = top.text("weights_file");
    if (top.ok() && (model.weights_file.empty() || model.weights_file.find_first_of("/\\") != std::string::npos)) {
        top.fail("\"weights_file\" must name a file beside the sidecar (no folders), got \"" + model.weights_file + "\"");
    }
    read_pooling(top, model.pooling);
    read_widths(top, model.widths);
    model.heads = static_cast<int>(top.integer("heads", 1, 64));
    for (std::size_t i = 1; top.ok() && i < model.widths.size(); ++i) {
        if (model.widths[i] % model.heads != 0) {
            top.fail("\"widths\" after the first must be multiples of \"heads\" (" + std::to_string(model.heads) +
                     "), got " + std::to_string(model.widths[i]));
        }
    }
    model.subset_layers = static_cast<int>(top.integer("subset_layers", 1, 64));
    const std::string diversity = top.text("diversity");
    if (const auto named = kind_named<NnsDiversity>(kDiversities, diversity)) {
        model.diversity = *named;
    } else if (top.ok()) {
        top.fail("\"diversity\" must be \"at-most\", \"below\" or \"none\", got \"" + diversity + "\"");
    }
    const json::Value* training = top.member("training", json::Value::Kind::kObject, "an object");
    if (!top.ok()) return Status::error(top.error());

    Reader t(*training, "training: ");
    NnsTraining& m = model.training;
    model_json::read_training_data(t, m);
    m.samples = t.integer("samples", 0, kMaxWhole);
    m.steps = t.integer("steps", 0, kMaxWhole);
    m.best_step = t.integer("best_step", 0, kMaxWhole);
    if (t.ok() && m.best_step > m.steps) t.fail("\"best_step\" exceeds \"steps\"");
    m.validation_rank = t.real("validation_rank");
    model_json::read_training_run(t, m);
    if (!t.ok()) return Status::error(t.error());
    if (model.setting == NnsSetting::kOri) {
        const CandidateSource ori = ori_nns_candidate_source(m.map.name);
        if (m.source.strategies != ori.strategies || m.source.min_size != ori.min_size || m.source.max_size != ori.max_size) {
            return Status::error("an \"ori\" model of map '" + m.map.name + "' must be trained on candidates of " +
                                 ori.strategies.front() + " with size " + std::to_string(ori.min_size) +
                                 " (Yan & Wu's setting for it)");
        }
    }
    return model;
}

std::string write_nns_model(const NnsModel& model) {
    const NnsTraining& m = model.training;
    std::string out = "{\n";
    out += "  \"format\": " + json::quote(kFormat) + ",\n";
    out += "  \"version\": " + std::to_string(kNnsModelVersion) + ",\n";
    out += "  \"setting\": " + json::quote(nns_setting_name(model.setting)) + ",\n";
    out += "  \"weights_file\": " + json::quote(model.weights_file) + ",\n";
    out += "  \"pooling\": {\"space\": " + std::to_string(model.pooling.space) +
           ", \"time\": " + std::to_string(model.pooling.time) + ", \"cutoff\": " + std::to_string(model.pooling.cutoff) +
           "},\n";
    out += "  \"widths\": [";
    for (std::size_t i = 0; i < model.widths.size(); ++i) out += (i == 0 ? "" : ", ") + std::to_string(model.widths[i]);
    out += "],\n";
    out += "  \"heads\": " + std::to_string(model.heads) + ",\n";
    out += "  \"subset_layers\": " + std::to_string(model.subset_layers) + ",\n";
    out += "  \"diversity\": " + json::quote(name_in<NnsDiversity>(kDiversities, model.diversity)) + ",\n";
    out += "  \"training\": {\n";
    out += model_json::write_training_data(m);
    out += "    \"samples\": " + std::to_string(m.samples) + ",\n";
    out += "    \"steps\": " + std::to_string(m.steps) + ",\n";
    out += "    \"best_step\": " + std::to_string(m.best_step) + ",\n";
    out += "    \"validation_rank\": " + number_text(m.validation_rank) + ",\n";
    out += model_json::write_training_run(m);
    out += "  }\n}\n";
    return out;
}

Status check_nns_model(const NnsModel& model, NnsSetting setting, const Grid& grid) {
    if (model.setting != setting) {
        const auto strategy = [](NnsSetting s) { return std::string(s == NnsSetting::kOri ? "ori-nns" : "nns"); };
        return Status::error("it was trained in the \"" + std::string(nns_setting_name(model.setting)) +
                             "\" setting, for --strategy " + strategy(model.setting) + ", not " + strategy(setting));
    }
    return check_map_identity(model.training.map, grid);
}

}  // namespace lnslab
