#include "lnslab/replan/replanner_registry.hpp"

#include "base/name_table.hpp"
#include "replan/eecbs_replanner.hpp"
#include "replan/pbs_replanner.hpp"
#include "replan/prioritized_replanner.hpp"
#include "io/text_lines.hpp"

namespace lnslab {
namespace {

Result<std::unique_ptr<Replanner>> make_prioritized(const ReplannerContext& context) {
    return std::unique_ptr<Replanner>(
        std::make_unique<PrioritizedReplanner>(context.instance, context.rng, context.options.real("pp-time-cap")));
}

Result<std::unique_ptr<Replanner>> make_pbs(const ReplannerContext& context) {
    return std::unique_ptr<Replanner>(
        std::make_unique<PbsReplanner>(context.instance, PbsOptions::read(context.options)));
}

Result<std::unique_ptr<Replanner>> make_eecbs(const ReplannerContext& context) {
    return std::unique_ptr<Replanner>(std::make_unique<EecbsReplanner>(context.instance, context.rng, context.options));
}

const ReplannerEntry kReplanners[] = {
    {"pp", "prioritized planning: the neighborhood in a fresh random order, one SIPP search per agent",
     PrioritizedReplanner::kOptions, make_prioritized},
    {"pbs", "Priority-Based Search over the neighborhood's priority orders", PbsOptions::kOptions, make_pbs},
    {"eecbs", "EECBS over the neighborhood against everyone else's paths, w = eecbs-replan-w",
     EecbsReplanner::kOptions, make_eecbs},
};

}  // namespace

std::span<const ReplannerEntry> replanner_registry() { return kReplanners; }

const ReplannerEntry* find_replanner(std::string_view name) { return find_named<ReplannerEntry>(kReplanners, name); }

Result<std::unique_ptr<Replanner>> make_replanner(std::string_view name, const Instance& instance, Rng& rng,
                                                  const OptionValues& values) {
    const ReplannerEntry* entry = find_replanner(name);
    if (entry == nullptr) return Status::error("unknown replan solver '" + text::printable_excerpt(name) + "'");
    const OptionReader reader(entry->options, values);
    return entry->make(ReplannerContext{instance, rng, reader});
}

}  // namespace lnslab
