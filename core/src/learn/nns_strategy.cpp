#include "learn/nns_strategy.hpp"

namespace lnslab {

Result<std::unique_ptr<NeighborhoodStrategy>> NnsStrategy::make_unified(const StrategyContext& context) {
    return make(context, NnsSetting::kUnified);
}

Result<std::unique_ptr<NeighborhoodStrategy>> NnsStrategy::make_ori(const StrategyContext& context) {
    return make(context, NnsSetting::kOri);
}

Result<std::unique_ptr<NeighborhoodStrategy>> NnsStrategy::make(const StrategyContext& context, NnsSetting setting) {
    const std::string name = setting == NnsSetting::kOri ? "ori-nns" : "nns";
    if (context.neural == nullptr) {
        return Status::error(name + " needs the native lnslab's LibTorch runtime (a native build with LNSLAB_TORCH on); "
                             "this build has none");
    }
    const std::string_view text = context.options.text(kModelOption);
    if (text.empty()) {
        return Status::error(name + " needs a trained model: give --model F, the JSON sidecar beside its weights "
                             "(lnslab train nns makes one)");
    }
    Result<NnsModel> model = parse_nns_model(text);
    if (!model.is_ok()) return Status::error("model: " + model.message());
    const NnsModel& m = model.value();
    if (Status s = check_nns_model(m, setting, context.instance.grid()); !s.is_ok()) {
        return Status::error("model: " + s.message());
    }
    CandidateSource source =
        setting == NnsSetting::kOri ? ori_nns_candidate_source(m.training.map.name) : m.training.source;
    source.count = static_cast<int>(context.options.integer("nns-candidates"));
    Result<CandidateProposer> proposer =
        CandidateProposer::create(context.instance, std::move(source), candidate_walk_values(context.options));
    if (!proposer.is_ok()) return Status::error("model: " + proposer.message());
    Result<std::unique_ptr<NeuralScorer>> scorer = context.neural->load(m, context.instance);
    if (!scorer.is_ok()) return Status::error("model: " + scorer.message());
    // One replan per iteration, of the best candidate kept: the reference's argmax.
    const RankedLimits limits{1, setting == NnsSetting::kOri ? kOriNnsReplanCap : kCandidateReplanCap};
    return std::unique_ptr<NeighborhoodStrategy>(std::make_unique<NnsStrategy>(
        context.instance, m, std::move(scorer).value(), std::move(proposer).value(), context.clock, limits));
}

NnsStrategy::NnsStrategy(const Instance& instance, const NnsModel& model, std::unique_ptr<NeuralScorer> scorer,
                         CandidateProposer proposer, const Clock* clock, RankedLimits limits)
    : RankedStrategy(std::move(proposer), clock, limits),
      scorer_(std::move(scorer)),
      input_(instance, model.pooling),
      diversity_(instance.agent_count(), model.diversity) {}

Status NnsStrategy::score(const SearchView& view, const CandidateSet& candidates, Rng& rng, std::span<double> scores) {
    if (view.version != input_version_) {
        input_.set_state(view.solution);
        input_version_ = view.version;
    }
    if (Status s = scorer_->score(input_.input(), candidates, scores); !s.is_ok()) {
        return Status::error("the network failed: " + s.message());
    }
    diversity_.apply(candidates, rng, scores);
    return Status::ok();
}

void NnsStrategy::observe(const NeighborhoodOutcome& outcome) {
    if (outcome.improvement > 0) diversity_.accept(last_offered());
}

}  // namespace lnslab
