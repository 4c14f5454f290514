#include "neighborhood/contextual_prior.hpp"

#include <algorithm>
#include <cmath>

#include "learn/model_json.hpp"

namespace lnslab {
namespace {

constexpr std::string_view kFormat = "lnslab-contextual-prior";
constexpr int kVersion = 1;

// The first way `arm`'s evidence cannot be a sum of weighted x xᵀ over contexts whose first
// feature is 1 (so that its first entry is its weight, `pulls`), or "" when it can be: it is
// symmetric, its diagonal is not negative, and no entry exceeds the geometric mean of its
// diagonal entries.
std::string evidence_problem(const ContextualArmPrior& arm) {
    constexpr int kF = kContextFeatures;
    const auto& e = arm.evidence;
    const double tolerance = 1e-9 * std::max(1.0, arm.pulls);
    if (std::fabs(e[0] - arm.pulls) > tolerance) return "its evidence's first entry must equal \"pulls\"";
    for (int i = 0; i < kF; ++i) {
        if (e[static_cast<std::size_t>(i * kF + i)] < 0.0) return "its evidence has a negative diagonal entry";
        for (int j = 0; j < i; ++j) {
            const double ij = e[static_cast<std::size_t>(i * kF + j)];
            if (std::fabs(ij - e[static_cast<std::size_t>(j * kF + i)]) > tolerance) return "its evidence is not symmetric";
            const double bound = std::sqrt(e[static_cast<std::size_t>(i * kF + i)] * e[static_cast<std::size_t>(j * kF + j)]);
            if (std::fabs(ij) > bound + tolerance) return "its evidence is not positive semidefinite";
        }
    }
    return "";
}

// Reads the array member `key` of the reader's object into `out`: exactly N finite numbers.
template <std::size_t N>
void read_numbers(model_json::Reader& reader, std::string_view key, std::array<double, N>& out) {
    const json::Value* array = reader.member(key, json::Value::Kind::kArray, "an array of numbers");
    if (array == nullptr) return;
    if (array->items.size() != N) {
        reader.fail("\"" + std::string(key) + "\" must hold " + std::to_string(N) + " numbers");
        return;
    }
    for (std::size_t i = 0; i < N; ++i) {
        const json::Value& v = array->items[i];
        if (v.kind != json::Value::Kind::kNumber || !std::isfinite(v.number)) {
            reader.fail("\"" + std::string(key) + "\" must hold finite numbers");
            return;
        }
        out[i] = v.number;
    }
}

template <std::size_t N>
std::string numbers_text(const std::array<double, N>& values) {
    std::string out = "[";
    for (std::size_t i = 0; i < N; ++i) out += (i ? ", " : "") + model_json::number_text(values[i]);
    return out + "]";
}

}  // namespace

Result<ContextualPrior> parse_contextual_prior(std::string_view text) {
    Result<json::Value> root = json::parse(text);
    if (!root.is_ok()) return Status::error(root.message());
    if (root.value().kind != json::Value::Kind::kObject) return Status::error("a contextual prior is a JSON object");
    model_json::Reader top(root.value(), "");
    if (top.text("format") != kFormat && top.ok()) {
        return Status::error("\"format\" must be \"" + std::string(kFormat) + "\" (a file of lnslab solve --save-learned)");
    }
    if (top.ok() && top.integer("version", kVersion, kVersion) != kVersion) return Status::error(top.error());
    if (top.ok() && top.integer("features", kContextFeatures, kContextFeatures) != kContextFeatures) {
        return Status::error(top.error());
    }
    ContextualPrior prior;
    model_json::read_map(top, prior.map);
    const json::Value* arms = top.member("arms", json::Value::Kind::kArray, "an array of objects");
    if (!top.ok()) return Status::error(top.error());
    for (std::size_t i = 0; i < arms->items.size(); ++i) {
        const json::Value& item = arms->items[i];
        const std::string where = "arms[" + std::to_string(i) + "]: ";
        if (item.kind != json::Value::Kind::kObject) return Status::error(where + "must be an object");
        model_json::Reader reader(item, where);
        ContextualArmPrior arm;
        arm.name = reader.text("name");
        arm.pulls = reader.real("pulls");
        arm.relative_work = reader.real("relative_work");
        read_numbers(reader, "evidence", arm.evidence);
        read_numbers(reader, "gain", arm.gain);
        if (const json::Value* squares = item.find("gain_squares"); squares != nullptr && reader.ok()) {
            if (squares->kind != json::Value::Kind::kNumber || !(squares->number >= 0.0 && std::isfinite(squares->number))) {
                reader.fail("\"gain_squares\" must be a finite number >= 0");
            } else {
                arm.gain_squares = squares->number;
            }
        }
        if (reader.ok() && !(arm.pulls >= 0.0 && std::isfinite(arm.pulls))) reader.fail("\"pulls\" must be a finite number >= 0");
        if (reader.ok() && !(arm.relative_work >= 0.0 && std::isfinite(arm.relative_work))) {
            reader.fail("\"relative_work\" must be a finite number >= 0");
        }
        if (reader.ok()) {
            if (const std::string problem = evidence_problem(arm); !problem.empty()) reader.fail(problem);
        }
        for (const ContextualArmPrior& earlier : prior.arms) {
            if (reader.ok() && earlier.name == arm.name) reader.fail("pair '" + arm.name + "' is listed twice");
        }
        if (!reader.ok()) return Status::error(reader.error());
        prior.arms.push_back(std::move(arm));
    }
    return prior;
}

std::string write_contextual_prior(const ContextualPrior& prior) {
    std::string out = "{\n";
    out += "  \"format\": \"" + std::string(kFormat) + "\",\n";
    out += "  \"version\": " + std::to_string(kVersion) + ",\n";
    out += "  \"features\": " + std::to_string(kContextFeatures) + ",\n";
    out += model_json::write_map(prior.map, "  ");
    out += "  \"arms\": [";
    for (std::size_t i = 0; i < prior.arms.size(); ++i) {
        const ContextualArmPrior& arm = prior.arms[i];
        out += std::string(i ? "," : "") + "\n    {\"name\": " + json::quote(arm.name) +
               ", \"pulls\": " + model_json::number_text(arm.pulls) +
               ", \"relative_work\": " + model_json::number_text(arm.relative_work) +
               ",\n     \"evidence\": " + numbers_text(arm.evidence) + ",\n     \"gain\": " + numbers_text(arm.gain) +
               (arm.gain_squares ? ", \"gain_squares\": " + model_json::number_text(*arm.gain_squares) : std::string()) + "}";
    }
    out += "\n  ]\n}\n";
    return out;
}

}  // namespace lnslab
