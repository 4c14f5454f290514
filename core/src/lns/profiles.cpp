#include "lnslab/lns/profiles.hpp"

#include "base/name_table.hpp"

namespace lnslab {
namespace {

// The published semantics (README, "Profiles", says where each comes from).
constexpr ProfileSetting kPaper[] = {
    {"init", "lns2"},
    {"accept", "strict"},
    {"walk-conflicts", "vertex-edge"},
    {"random-walk-prob-start-joins", "no"},
    {"pp-time-cap", "0.6"},
    {"pbs-prune", "no"},
    {"pbs-node-limit", "none"},
    {"pbs-time-cap", "20"},
    {"eecbs-replan-time-cap", "0.6"},
};

constexpr Profile kProfiles[] = {
    {"lnslab", "lnslab's defaults", {}},
    {"paper", "the published codes' semantics, as the paper evaluated them", kPaper},
};

}  // namespace

std::span<const Profile> profiles() { return kProfiles; }

const Profile* find_profile(std::string_view name) { return find_named<Profile>(kProfiles, name); }

}  // namespace lnslab
