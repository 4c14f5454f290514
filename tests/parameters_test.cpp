#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/lns/parameters.hpp"
#include "lnslab/lns/profiles.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/replan/replanner_registry.hpp"

namespace lnslab {
namespace {

TEST(Parameters, NamesAreUniqueAndEveryDefaultIsAcceptedByItsOwnDeclaration) {
    std::set<std::string_view> names;
    for (const Parameter& p : session_parameters()) {
        EXPECT_TRUE(names.insert(p.name).second) << "two settings named " << p.name;
        EXPECT_TRUE(check_option_value(p.spec(), p.default_value).is_ok()) << p.name << " = " << p.default_value;
        EXPECT_FALSE(p.description.empty()) << p.name;
        if (!p.part.empty()) {
            EXPECT_FALSE(p.used_by.empty()) << p.name;
        }
    }
}

TEST(Parameters, DefaultsComeFromTheDefaultConfiguration) {
    const SessionConfig defaults;
    for (const Parameter& p : session_parameters()) EXPECT_EQ(parameter_value(defaults, p.name), p.default_value);
    EXPECT_EQ(parameter_value(defaults, "strategy"), "random-walk-prob");
    EXPECT_EQ(parameter_value(defaults, "time-limit"), "60");
    EXPECT_EQ(parameter_value(defaults, "max-iterations"), "none");
    EXPECT_EQ(parameter_value(defaults, "adaptive-reaction"), "0.01");
}

TEST(Parameters, ChoicesListEveryRegistryRowInOrder) {
    const std::vector<Parameter> parameters = session_parameters();
    const auto choices = [&](std::string_view name) { return find_parameter(parameters, name)->choices; };
    std::vector<std::string_view> strategies;
    for (const StrategyEntry& e : strategy_registry()) strategies.push_back(e.name);
    EXPECT_EQ(choices("strategy"), strategies);
    std::vector<std::string_view> replanners;
    for (const ReplannerEntry& e : replanner_registry()) replanners.push_back(e.name);
    EXPECT_EQ(choices("replan"), replanners);
    std::vector<std::string_view> initial;
    for (const InitialSolverEntry& e : initial_solver_registry()) initial.push_back(e.name);
    EXPECT_EQ(choices("init"), initial);
}

TEST(Parameters, SetChecksValuesAndNamesTheSetting) {
    SessionConfig config;
    EXPECT_TRUE(set_parameter(config, "strategy", "adaptive").is_ok());
    EXPECT_EQ(config.lns.strategy, "adaptive");
    EXPECT_TRUE(set_parameter(config, "neighborhood-size", "16").is_ok());
    EXPECT_EQ(config.lns.neighborhood_size, 16);
    EXPECT_TRUE(set_parameter(config, "max-iterations", "none").is_ok());
    EXPECT_EQ(config.lns.max_iterations, -1);
    EXPECT_TRUE(set_parameter(config, "time-limit", "none").is_ok());
    EXPECT_TRUE(std::isinf(config.lns.time_limit));
    EXPECT_TRUE(set_parameter(config, "adaptive-decay", "0.5").is_ok());
    EXPECT_EQ(parameter_value(config, "adaptive-decay"), "0.5");

    EXPECT_EQ(set_parameter(config, "strategy", "bogus").message(),
              "strategy must be " + describe_option_range(find_parameter(session_parameters(), "strategy")->spec()) +
                  ", got 'bogus'");
    EXPECT_EQ(set_parameter(config, "adaptive-decay", "nan").message(),
              "adaptive-decay must be a number in [0, 1], got 'nan'");
    EXPECT_EQ(set_parameter(config, "neighborhood-size", "0").message(),
              "neighborhood-size must be a whole number in [1, 1000000000], got '0'");
    EXPECT_EQ(set_parameter(config, "init-time-limit", "0").message(),
              "init-time-limit must be a number in (0, 1000000000], got '0'");
    EXPECT_EQ(set_parameter(config, "seed", "-1").message(),
              "seed must be a whole number in [0, 9007199254740992], got '-1'");
    EXPECT_EQ(set_parameter(config, "seed", "\x1b[2J").message(),
              "seed must be a whole number in [0, 9007199254740992], got '\\x1b[2J'");
    EXPECT_EQ(set_parameter(config, "no-such", "1").message(), "unknown setting 'no-such'");
    EXPECT_FALSE(set_parameter(config, "time-limit", "inf").is_ok());
    EXPECT_FALSE(set_parameter(config, "max-iterations", "9223372036854775808").is_ok());
}

TEST(Profiles, EverySettingOfEveryProfileIsAcceptedAndLaterSettingsOverrideIt) {
    for (const Profile& profile : profiles()) {
        for (const ProfileSetting& s : profile.settings) {
            SessionConfig config;
            EXPECT_TRUE(set_parameter(config, s.name, s.value).is_ok()) << profile.name << ": " << s.name;
        }
    }
    SessionConfig config;
    ASSERT_TRUE(set_parameter(config, "profile", "paper").is_ok());
    EXPECT_EQ(config.profile, "paper");
    EXPECT_EQ(config.lns.acceptance, Acceptance::kStrict);
    EXPECT_EQ(parameter_value(config, "pp-time-cap"), "0.6");
    EXPECT_EQ(parameter_value(config, "walk-conflicts"), "vertex-edge");
    ASSERT_TRUE(set_parameter(config, "accept", "non-worsening").is_ok());
    EXPECT_EQ(config.lns.acceptance, Acceptance::kNonWorsening);
    EXPECT_EQ(session_parameters().front().name, "profile");  // applied first by every front end
}

TEST(Registries, UnknownNamesAreRefusedNotReplacedByADefault) {
    LnsOptions options;
    options.replanner = "cbs";
    EXPECT_EQ(check_lns_options(options).message(), "unknown replan solver 'cbs'");
    options.replanner = "pp";
    options.strategy = "bandit-typo";
    EXPECT_EQ(check_lns_options(options).message(), "unknown strategy 'bandit-typo'");
    SessionConfig config;
    config.initial_solver = "cbs";
    EXPECT_EQ(check_session_config(config).message(), "unknown initial solver 'cbs'");
    EXPECT_EQ(find_replanner("cbs"), nullptr);
    EXPECT_EQ(find_initial_solver("cbs"), nullptr);
}

}  // namespace
}  // namespace lnslab
