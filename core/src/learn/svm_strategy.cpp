#include "learn/svm_strategy.hpp"

namespace lnslab {

Result<std::unique_ptr<NeighborhoodStrategy>> SvmStrategy::make_unified(const StrategyContext& context) {
    return make(context, SvmSetting::kUnified);
}

Result<std::unique_ptr<NeighborhoodStrategy>> SvmStrategy::make_ori(const StrategyContext& context) {
    return make(context, SvmSetting::kOri);
}

Result<std::unique_ptr<NeighborhoodStrategy>> SvmStrategy::make(const StrategyContext& context, SvmSetting setting) {
    const std::string_view name = setting == SvmSetting::kOri ? "ori-svm" : "svm";
    const std::string_view text = context.options.text(kModelOption);
    if (text.empty()) {
        return Status::error(std::string(name) + " needs a trained model: give --model F (maps/models/ holds one per "
                             "benchmark map; lnslab train svm makes others)");
    }
    Result<SvmModel> model = parse_svm_model(text);
    if (!model.is_ok()) return Status::error("model: " + model.message());
    if (model.value().setting != setting) {
        const std::string_view other = setting == SvmSetting::kOri ? "svm" : "ori-svm";
        return Status::error("model: it was trained in the \"" + std::string(svm_setting_name(model.value().setting)) +
                             "\" setting, for --strategy " + std::string(other) + ", not " + std::string(name));
    }
    if (Status s = check_map_identity(model.value().training.map, context.instance.grid()); !s.is_ok()) {
        return Status::error("model: " + s.message());
    }
    CandidateSource source = model.value().training.source;
    source.count = static_cast<int>(context.options.integer("svm-candidates"));
    Result<CandidateProposer> proposer =
        CandidateProposer::create(context.instance, std::move(source), candidate_walk_values(context.options));
    if (!proposer.is_ok()) return Status::error("model: " + proposer.message());
    return std::unique_ptr<NeighborhoodStrategy>(std::make_unique<SvmStrategy>(
        context.instance, std::move(model).value(), std::move(proposer).value(), context.clock));
}

SvmStrategy::SvmStrategy(const Instance& instance, SvmModel model, CandidateProposer proposer, const Clock* clock)
    : RankedStrategy(std::move(proposer), clock), model_(std::move(model)), features_(instance) {}

Status SvmStrategy::score(const SearchView& view, const CandidateSet& candidates, Rng& rng, std::span<double> scores) {
    (void)rng;  // the ranking is a function of the state
    if (view.version != features_version_) {
        features_.compute(view.solution);
        features_version_ = view.version;
    }
    constexpr auto width = static_cast<std::size_t>(kNeighborhoodFeatureCount);
    rows_.resize(static_cast<std::size_t>(candidates.size()) * width);
    for (int k = 0; k < candidates.size(); ++k) {
        features_.aggregate(candidates.agents(k), std::span<double>(rows_).subspan(static_cast<std::size_t>(k) * width, width));
    }
    normalise_columns(rows_, kNeighborhoodFeatureCount);
    for (int k = 0; k < candidates.size(); ++k) {
        scores[static_cast<std::size_t>(k)] =
            svm_score(model_.weights, std::span<const double>(rows_).subspan(static_cast<std::size_t>(k) * width, width));
    }
    return Status::ok();
}

}  // namespace lnslab
