// The bandit strategies: Bandit-LNS's statistics and draws, UCB1 by hand, Uni-Bandit's uniform
// sizes, ADDRESS's and TACKLE's posteriors, the contextual bandit on a context-dependent stream
// and with TACKLE's pairs, its noise estimate, its prior carried from one run to the next.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "base/distributions.hpp"
#include "base/portable_math.hpp"
#include "lns_fixture.hpp"
#include "neighborhood/address.hpp"
#include "neighborhood/bandit.hpp"
#include "neighborhood/bandit_arms.hpp"
#include "neighborhood/contextual.hpp"
#include "neighborhood/contextual_prior.hpp"
#include "neighborhood/tackle.hpp"
#include "neighborhood/uni_bandit.hpp"

namespace lnslab {
namespace {

TEST(PortableMath, LogAndExpAgreeWithTheLibraryToAnUlpOrTwo) {
    for (double x = 1e-300; x < 1e300; x *= 7.77) {
        EXPECT_NEAR(portable_log(x), std::log(x), 4e-16 * std::max(1.0, std::fabs(std::log(x)))) << x;
    }
    for (double x = -700.0; x < 700.0; x += 3.17) {
        EXPECT_NEAR(portable_exp(x) / std::exp(x), 1.0, 4e-16) << x;
    }
    EXPECT_EQ(portable_log(1.0), 0.0);
    EXPECT_EQ(portable_exp(0.0), 1.0);
    EXPECT_TRUE(std::isinf(portable_log(0.0)));
}

TEST(Distributions, MomentsMatchTheirFormulas) {
    Rng rng(3);
    constexpr int kDraws = 200000;
    double normal_sum = 0.0, normal_squares = 0.0;
    for (int i = 0; i < kDraws; ++i) {
        const double x = sample_normal(rng);
        normal_sum += x;
        normal_squares += x * x;
    }
    EXPECT_NEAR(normal_sum / kDraws, 0.0, 0.01);
    EXPECT_NEAR(normal_squares / kDraws, 1.0, 0.01);
    for (const auto& [shape, scale] : {std::pair{0.4, 2.0}, std::pair{1.0, 1.0}, std::pair{5.5, 0.01}, std::pair{51.0, 0.02}}) {
        double sum = 0.0, squares = 0.0;
        for (int i = 0; i < kDraws; ++i) {
            const double x = sample_gamma(rng, shape, scale);
            ASSERT_GT(x, 0.0);
            sum += x;
            squares += x * x;
        }
        const double mean = sum / kDraws;
        EXPECT_NEAR(mean / (shape * scale), 1.0, 0.02) << shape;
        EXPECT_NEAR((squares / kDraws - mean * mean) / (shape * scale * scale), 1.0, 0.04) << shape;
    }
    for (const auto& [a, b] : {std::pair{1.0, 1.0}, std::pair{2.0, 5.0}, std::pair{30.0, 3.0}}) {
        double sum = 0.0;
        for (int i = 0; i < kDraws; ++i) sum += sample_beta(rng, a, b);
        EXPECT_NEAR(sum / kDraws, a / (a + b), 0.005) << a << "," << b;
    }
}

TEST(BanditArms, StatisticsAndNormalGammaPosteriorFollowTheFormulas) {
    BanditArms arms(2);
    for (const double r : {3.0, 0.0, 1.5}) arms.reward(0, r);
    EXPECT_DOUBLE_EQ(arms.sums()[0], 1.0 + 3.0 + 1.5);  // sums start at 1, as published
    EXPECT_DOUBLE_EQ(arms.squares()[0], 1.0 + 9.0 + 2.25);
    EXPECT_EQ(arms.counts()[0], 3);  // a failure counts as a pull
    const double n = 3.0;
    const double m = 5.5 / n;
    const double v = std::max(0.0, 12.25 / n - m * m);
    const BanditArms::Posterior p = arms.posterior(0);
    EXPECT_DOUBLE_EQ(p.lambda, 0.01 + n);
    EXPECT_DOUBLE_EQ(p.mu, n * m / (0.01 + n));
    EXPECT_DOUBLE_EQ(p.alpha, 1.0 + n / 2.0);
    EXPECT_DOUBLE_EQ(p.beta, 100.0 + 0.5 * (n * v + 0.01 * n * m * m / (0.01 + n)));
}

TEST(BanditArms, ThompsonDrawsAreTheFormulasDrawsAndUntriedArmsComeFirst) {
    for (const BanditAlgorithm algorithm : {BanditAlgorithm::kThompson, BanditAlgorithm::kUcb1}) {
        BanditArms arms(4);
        Rng rng(9);
        for (int expected = 0; expected < 4; ++expected) {
            EXPECT_EQ(arms.choose(algorithm, rng), expected);  // count 0: +infinity, lowest index first
            arms.reward(expected, expected == 2 ? 4.0 : 0.5);
        }
    }
    BanditArms arms(3);
    const double rewards[3][4] = {{1, 0, 2, 0}, {0, 0, 0, 3}, {5, 5, 0, 1}};
    for (int a = 0; a < 3; ++a) {
        for (const double r : rewards[a]) arms.reward(a, r);
    }
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
        Rng rng(seed);
        Rng replay(seed);
        int expected = -1;
        double best = -1e300;
        for (int a = 0; a < 3; ++a) {  // tau ~ Gamma(alpha1, 1/beta1), theta ~ N(mu1, 1/(lambda1 tau))
            const BanditArms::Posterior p = arms.posterior(a);
            const double tau = sample_gamma(replay, p.alpha, 1.0 / p.beta);
            const double theta = p.mu + sample_normal(replay) / std::sqrt(p.lambda * tau);
            if (theta > best) {
                best = theta;
                expected = a;
            }
        }
        EXPECT_EQ(arms.choose(BanditAlgorithm::kThompson, rng), expected) << seed;
    }
}

TEST(BanditArms, Ucb1ScoresByHand) {
    BanditArms arms(2);
    arms.reward(0, 2.0);
    arms.reward(1, 0.0);
    arms.reward(1, 0.0);
    // Published UCB1: mean + 100 * sqrt(2 ln(total pulls) / number of arms).
    const double bonus = 100.0 * std::sqrt(2.0 * std::log(3.0) / 2.0);
    EXPECT_NEAR(arms.ucb1_score(0), 3.0 / 1.0 + bonus, 1e-9);
    EXPECT_NEAR(arms.ucb1_score(1), 1.0 / 2.0 + bonus, 1e-9);
    Rng rng(1);
    EXPECT_EQ(arms.choose(BanditAlgorithm::kUcb1, rng), 0);
}

class BanditStrategyTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { fixture_ = new testing::SolvedInstance(testing::solved_random_instance(24, 15.0, 120, 3)); }
    static void TearDownTestSuite() { delete fixture_; }
    static const Instance& instance() { return fixture_->instance; }
    static const Solution& solution() { return fixture_->solution; }

    static testing::SolvedInstance* fixture_;
};
testing::SolvedInstance* BanditStrategyTest::fixture_ = nullptr;

TEST_F(BanditStrategyTest, BanditRewardsBothLevelsWithTheGainPerAgent) {
    const testing::ViewHolder holder(instance(), solution());
    OptionValues values;
    const OptionReader reader(BanditStrategy::kOptions, values);
    BanditStrategy bandit(StrategyContext{instance(), reader});
    Rng rng(4);
    std::vector<int> agents;
    // The first pulls try heuristics in arm order, each with its first untried size.
    for (int h = 0; h < 3; ++h) {
        bandit.select(holder.view(), 8, rng, agents);
        EXPECT_EQ(bandit.arms().last, h * 5) << h;
        bandit.observe({h == 1 ? 12 : 0, 4, 0});
    }
    EXPECT_DOUBLE_EQ(bandit.heuristic_arms().sums()[1], 1.0 + 12.0 / 4.0);
    EXPECT_DOUBLE_EQ(bandit.size_arms(1).sums()[0], 1.0 + 12.0 / 4.0);
    EXPECT_EQ(bandit.heuristic_arms().counts()[0], 1);
    EXPECT_EQ(bandit.size_arms(0).counts()[0], 1);
    EXPECT_EQ(bandit.arms().names.size(), 15u);
    EXPECT_EQ(bandit.arms().names[7], "intersection/8");
}

TEST_F(BanditStrategyTest, UniBanditSizesAreUniform) {
    const testing::ViewHolder holder(instance(), solution());
    OptionValues values;
    const OptionReader reader(UniBanditStrategy::kOptions, values);
    UniBanditStrategy strategy(StrategyContext{instance(), reader});
    Rng rng(21);
    std::map<int, int> counts;
    constexpr int kDraws = 3000;
    std::vector<int> agents;
    for (int i = 0; i < kDraws; ++i) {
        if (strategy.select(holder.view(), 8, rng, agents)) strategy.observe({i % 3, static_cast<int>(agents.size()), 0});
        ++counts[strategy.last_size()];
    }
    ASSERT_EQ(counts.size(), 5u);
    double chi_square = 0.0;
    const double expected = kDraws / 5.0;
    for (const auto& [size, count] : counts) chi_square += (count - expected) * (count - expected) / expected;
    EXPECT_LT(chi_square, 18.47);  // chi-square, 4 degrees of freedom, p = 0.001
}

TEST(TopDelayedAgents, AreTheMostDelayedInOrderTiesToTheLowerIdWithoutTheUndelayed) {
    Rng rng(5);
    for (const int k : {1, 3, 32, 500}) {
        std::vector<int> delays(300);
        for (int& d : delays) d = static_cast<int>(rng.below(6));  // many ties, many zeros
        std::vector<int> expected;
        for (int agent = 0; agent < static_cast<int>(delays.size()); ++agent) {
            if (delays[static_cast<std::size_t>(agent)] > 0) expected.push_back(agent);
        }
        std::stable_sort(expected.begin(), expected.end(), [&delays](int a, int b) {
            return delays[static_cast<std::size_t>(a)] > delays[static_cast<std::size_t>(b)];
        });
        if (static_cast<int>(expected.size()) > k) expected.resize(static_cast<std::size_t>(k));
        std::vector<int> top;
        top_delayed_agents(delays, k, top);
        EXPECT_EQ(top, expected) << "k = " << k;
    }
}

TEST_F(BanditStrategyTest, AddressLearnsPerStartAgentAmongTheMostDelayed) {
    const testing::ViewHolder holder(instance(), solution());
    OptionValues values;
    values.set(kTopKOption, "5");
    const OptionReader reader(AddressStrategy::kOptions, values);
    AddressStrategy address(StrategyContext{instance(), reader});
    std::vector<int> top;
    top_delayed_agents(holder.delays, 5, top);
    ASSERT_EQ(top.size(), 5u);
    for (std::size_t i = 1; i < top.size(); ++i) {
        EXPECT_GE(holder.delays[static_cast<std::size_t>(top[i - 1])], holder.delays[static_cast<std::size_t>(top[i])]);
    }
    Rng rng(2);
    std::vector<int> agents;
    for (int i = 0; i < 40; ++i) {
        address.select(holder.view(), 8, rng, agents);
        const int start = address.last_start();
        ASSERT_NE(std::find(top.begin(), top.end(), start), top.end());
        const double alpha = address.alpha(start);
        const double beta = address.beta(start);
        const bool success = start == top[3];
        address.observe({success ? 5 : 0, 8, 0});
        EXPECT_EQ(address.alpha(start), alpha + (success ? 1 : 0));
        EXPECT_EQ(address.beta(start), beta + (success ? 0 : 1));
    }
    // Only the fourth most delayed agent ever succeeds: Thompson sampling settles on it.
    EXPECT_GT(address.arms().choices[3], 20);
}

TEST_F(BanditStrategyTest, TackleResetsWhenTheTopKListChanges) {
    testing::ViewHolder holder(instance(), solution());
    OptionValues values;
    values.set(kTopKOption, "4");
    const OptionReader reader(TackleStrategy::kOptions, values);
    TackleStrategy tackle(StrategyContext{instance(), reader});
    Rng rng(5);
    std::vector<int> agents;
    tackle.select(holder.view(), 8, rng, agents);
    EXPECT_EQ(tackle.resets(), 1);  // the first list counts as a change
    const std::vector<int> top = tackle.top();
    int learned = 0;
    for (int i = 0; i < 30; ++i) {
        tackle.select(holder.view(), 8, rng, agents);
        tackle.observe({0, 8, 0});
    }
    EXPECT_EQ(tackle.resets(), 1);  // same delays, same list: the posteriors accumulate
    for (int r = 0; r < 4; ++r) {
        for (int s = 0; s < 4; ++s) learned += static_cast<int>(tackle.beta(r, s) - 1.0);
    }
    EXPECT_GT(learned, 0);
    // A new agent enters the top four: everything starts again from Beta(1, 1).
    std::vector<int> delays = holder.delays;
    int outsider = 0;
    while (std::find(top.begin(), top.end(), outsider) != top.end()) ++outsider;
    delays[static_cast<std::size_t>(outsider)] = 1000;
    const SearchView changed{instance(), solution(), holder.table, delays, 1};
    tackle.select(changed, 8, rng, agents);
    EXPECT_EQ(tackle.resets(), 2);
    EXPECT_EQ(tackle.top().front(), outsider);
    for (int r = 0; r < 4; ++r) {
        for (int s = 0; s < 4; ++s) {
            EXPECT_EQ(tackle.alpha(r, s), 1.0);
            EXPECT_EQ(tackle.beta(r, s), 1.0);
        }
    }
}

TEST_F(BanditStrategyTest, ContextualFindsTheBestArmOfEachContext) {
    // A synthetic stream: while the delay is high (the first context), arm 1 pays; once it is low,
    // arm 6 does. The bandit sees the context through the delays of the view it is given.
    testing::ViewHolder holder(instance(), solution());
    OptionValues values;
    const OptionReader reader(ContextualStrategy::kOptions, values);
    ContextualStrategy bandit(StrategyContext{instance(), reader});
    std::vector<int> high(holder.delays.size(), 10);
    std::vector<int> low(holder.delays.size(), 0);
    for (std::size_t i = 0; i < low.size(); i += 10) low[i] = 10;  // 10% of the delay, 10% delayed
    Rng rng(8);
    int right_late = 0;
    int late = 0;
    for (int round = 0; round < 4000; ++round) {
        const bool is_high = rng.chance(0.5);
        const SearchView view{instance(), solution(), holder.table, is_high ? high : low, is_high ? 1u : 2u};
        const int arm = bandit.choose_arm(view, rng);
        const int best = is_high ? 1 : 6;
        bandit.learn(arm == best ? 1.0 + 0.2 * rng.unit_real() : 0.2 * rng.unit_real());
        if (round >= 3000) {
            ++late;
            right_late += arm == best;
        }
    }
    EXPECT_GT(right_late, late * 9 / 10);
}

TEST_F(BanditStrategyTest, ContextualEvidenceFadesOnlyAfterTheSolutionImproved) {
    // One pair, memory 0.5: its evidence's weight in pulls is 0.5 w + 1 after a pull that fades.
    testing::ViewHolder holder(instance(), solution());
    const auto pulls_after = [&](const char* forgetting, const std::vector<int>& improvements) {
        OptionValues values;
        EXPECT_TRUE(values.set(ContextualStrategy::kOptions[0], "random-walk").is_ok());
        EXPECT_TRUE(values.set(ContextualStrategy::kOptions[1], "4").is_ok());
        EXPECT_TRUE(values.set(ContextualStrategy::kOptions[3], "0.5").is_ok());  // contextual-memory
        EXPECT_TRUE(values.set(ContextualStrategy::kOptions[7], forgetting).is_ok());  // contextual-forgetting
        const OptionReader reader(ContextualStrategy::kOptions, values);
        ContextualStrategy bandit(StrategyContext{instance(), reader});
        Rng rng(4);
        for (const int improvement : improvements) {
            bandit.choose_arm(holder.view(), rng);
            bandit.observe({improvement, 4, 100});
        }
        Result<ContextualPrior> state = parse_contextual_prior(bandit.learned_state());
        EXPECT_TRUE(state.is_ok());
        return state.value().arms[0].pulls;
    };
    const std::vector<int> ten_failures(10, 0);
    EXPECT_DOUBLE_EQ(pulls_after("improvement", ten_failures), 10.0);  // nothing improved: all kept
    EXPECT_NEAR(pulls_after("pull", ten_failures), 2.0 - std::pow(0.5, 9), 1e-12);
    std::vector<int> then_success = ten_failures;
    then_success.push_back(3);
    EXPECT_DOUBLE_EQ(pulls_after("improvement", then_success), 11.0);  // the improving pull itself adds
    then_success.push_back(0);
    EXPECT_DOUBLE_EQ(pulls_after("improvement", then_success), 6.5);  // the next pull fades: 0.5 * 11 + 1
}

TEST_F(BanditStrategyTest, ContextualForgettingPerImprovementNeverRanksAPairBelowAGainOfZero) {
    // With contextual-forgetting improvement. Pair 0 gains 1 at the high delay and 0 at half of
    // it, so its linear fit predicts a negative gain at a tenth. Greedy (noise 0), it stays level
    // with pair 1, never tried (mean 0), and the tie goes to the first pair, rather than ranking
    // below it.
    testing::ViewHolder holder(instance(), solution());
    OptionValues values;
    ASSERT_TRUE(values.set(ContextualStrategy::kOptions[0], "random-walk").is_ok());
    ASSERT_TRUE(values.set(ContextualStrategy::kOptions[1], "4,8").is_ok());
    ASSERT_TRUE(values.set(ContextualStrategy::kOptions[2], "0").is_ok());      // contextual-exploration
    ASSERT_TRUE(values.set(ContextualStrategy::kOptions[6], "fixed").is_ok());  // contextual-noise
    ASSERT_TRUE(values.set(ContextualStrategy::kOptions[7], "improvement").is_ok());  // contextual-forgetting
    const OptionReader reader(ContextualStrategy::kOptions, values);
    ContextualStrategy bandit(StrategyContext{instance(), reader});
    std::vector<int> high(holder.delays.size(), 10);
    std::vector<int> half(holder.delays.size(), 0);
    std::vector<int> tenth(holder.delays.size(), 0);
    for (std::size_t i = 0; i < half.size(); i += 2) half[i] = 10;
    for (std::size_t i = 0; i < tenth.size(); i += 10) tenth[i] = 10;
    const SearchView high_view{instance(), solution(), holder.table, high, 1u};
    const SearchView half_view{instance(), solution(), holder.table, half, 2u};
    const SearchView tenth_view{instance(), solution(), holder.table, tenth, 3u};
    Rng rng(6);
    for (int round = 0; round < 200; ++round) {
        const bool is_high = round % 2 == 0;
        ASSERT_EQ(bandit.choose_arm(is_high ? high_view : half_view, rng), 0);
        bandit.learn(is_high ? 1.0 : 0.0);
    }
    EXPECT_EQ(bandit.choose_arm(tenth_view, rng), 0);
}

TEST_F(BanditStrategyTest, ContextualPairsTackleWithItsSizes) {
    // TACKLE's pairs are named after the option, not after the walk TACKLE ends in, and TACKLE
    // hears the outcomes of the iterations it chose.
    testing::ViewHolder holder(instance(), solution());
    OptionValues values;
    ASSERT_TRUE(values.set(ContextualStrategy::kOptions[0], "random-walk-prob,tackle").is_ok());
    ASSERT_TRUE(values.set(ContextualStrategy::kOptions[1], "3,5").is_ok());
    ASSERT_TRUE(values.set(kTopKOption, "4").is_ok());
    const OptionReader reader(ContextualStrategy::kOptions, values);
    ContextualStrategy bandit(StrategyContext{instance(), reader});
    const ArmReport arms = bandit.arms();
    ASSERT_EQ(arms.names.size(), 4u);
    EXPECT_EQ(arms.names[2], "tackle/3");
    EXPECT_EQ(arms.names[3], "tackle/5");
    Rng rng(12);
    std::vector<int> agents;
    int tackle_choices = 0;
    for (int i = 0; i < 200; ++i) {
        const bool selected = bandit.select(holder.view(), 8, rng, agents);
        const bool tackle = bandit.last_choice() == "tackle";
        tackle_choices += tackle;
        if (!selected) continue;
        if (tackle) {
            EXPECT_LE(agents.size(), 6u);  // the pair's size (a walk may end one over), not select()'s 8
        }
        bandit.observe({i % 4 == 0 ? 1 : 0, static_cast<int>(agents.size()), 10});
    }
    EXPECT_GT(tackle_choices, 0);
    EXPECT_EQ(bandit.arms().choices[2] + bandit.arms().choices[3], tackle_choices);
    const auto& tackle = dynamic_cast<const TackleStrategy&>(bandit.heuristic(1));
    double evidence = 0.0;  // beyond the Beta(1, 1) priors
    for (int r = 0; r < 4; ++r) {
        for (int s = 0; s < 4; ++s) evidence += tackle.alpha(r, s) + tackle.beta(r, s) - 2.0;
    }
    EXPECT_GT(evidence, 0.0);
}

TEST_F(BanditStrategyTest, ContextualPriorCarriesEvidenceToALaterRun) {
    // A first run learns the stream of the test above without forgetting; a second run started
    // from its learned state chooses the best arm of each context from its first iteration on,
    // greedily, where one without a prior starts at arm 0.
    testing::ViewHolder holder(instance(), solution());
    OptionValues first_values;
    ASSERT_TRUE(first_values.set(ContextualStrategy::kOptions[3], "1").is_ok());  // contextual-memory
    const OptionReader first_reader(ContextualStrategy::kOptions, first_values);
    ContextualStrategy first(StrategyContext{instance(), first_reader});
    std::vector<int> high(holder.delays.size(), 10);
    std::vector<int> low(holder.delays.size(), 0);
    for (std::size_t i = 0; i < low.size(); i += 10) low[i] = 10;
    const SearchView high_view{instance(), solution(), holder.table, high, 1u};
    const SearchView low_view{instance(), solution(), holder.table, low, 2u};
    Rng rng(8);
    for (int round = 0; round < 2000; ++round) {
        // Each run starts from the high delay (its initial delay, which the context is relative to).
        const bool is_high = round == 0 || rng.chance(0.5);
        const int arm = first.choose_arm(is_high ? high_view : low_view, rng);
        first.learn(arm == (is_high ? 1 : 6) ? 1.0 : 0.0);
    }
    const std::string learned = first.learned_state();
    Result<ContextualPrior> saved = parse_contextual_prior(learned);
    ASSERT_TRUE(saved.is_ok()) << saved.message();
    ASSERT_EQ(saved.value().arms.size(), first.arms().names.size());
    EXPECT_EQ(saved.value().arms[1].name, "random-walk/16");
    EXPECT_GT(saved.value().arms[1].pulls, 100.0);

    const auto make = [&](const std::string& model, const char* weight) {
        OptionValues values;
        EXPECT_TRUE(values.set(ContextualStrategy::kOptions[2], "0").is_ok());  // with fixed noise: greedy
        EXPECT_TRUE(values.set(ContextualStrategy::kOptions[6], "fixed").is_ok());  // contextual-noise
        EXPECT_TRUE(values.set(kModelOptionSpec, model).is_ok());
        EXPECT_TRUE(values.set(ContextualStrategy::kOptions[5], weight).is_ok());  // contextual-prior-weight
        return make_strategy("contextual", instance(), values);
    };
    Result<std::unique_ptr<NeighborhoodStrategy>> second = make(learned, "1e15");
    ASSERT_TRUE(second.is_ok()) << second.message();
    auto& bandit = dynamic_cast<ContextualStrategy&>(*second.value());
    // With an unlimited weight it keeps the evidence as it was.
    Result<ContextualPrior> kept = parse_contextual_prior(bandit.learned_state());
    ASSERT_TRUE(kept.is_ok());
    for (std::size_t arm = 0; arm < kept.value().arms.size(); ++arm) {
        EXPECT_EQ(kept.value().arms[arm].pulls, saved.value().arms[arm].pulls);
        for (std::size_t i = 0; i < saved.value().arms[arm].evidence.size(); ++i) {
            EXPECT_NEAR(kept.value().arms[arm].evidence[i], saved.value().arms[arm].evidence[i], 1e-9);
        }
    }
    EXPECT_EQ(bandit.choose_arm(high_view, rng), 1);
    EXPECT_EQ(bandit.choose_arm(low_view, rng), 6);
    // A weight of 10 scales each pair down to at most 10 pulls.
    Result<std::unique_ptr<NeighborhoodStrategy>> light = make(learned, "10");
    ASSERT_TRUE(light.is_ok());
    Result<ContextualPrior> capped = parse_contextual_prior(light.value()->learned_state());
    ASSERT_TRUE(capped.is_ok());
    EXPECT_NEAR(capped.value().arms[1].pulls, 10.0, 1e-12);
    EXPECT_NEAR(capped.value().arms[1].evidence[0], 10.0, 1e-9);  // the bias feature's weight

    // Refused: malformed text, another map's prior, a pair this run does not have.
    EXPECT_EQ(make("{", "100").message().rfind("model: line 1", 0), 0u) << make("{", "100").message();
    ContextualPrior other = saved.value();
    other.map.hash ^= 1;
    EXPECT_NE(make(write_contextual_prior(other), "100").message().find("obstacles differ"), std::string::npos);
    ContextualPrior renamed = saved.value();
    renamed.arms[0].name = "random-walk/5";
    EXPECT_EQ(make(write_contextual_prior(renamed), "100").message(),
              "model: the prior's pair 'random-walk/5' is not one of this run's (contextual-heuristics x contextual-sizes)");
    ContextualPrior twice = saved.value();
    twice.arms[1].name = twice.arms[0].name;
    EXPECT_EQ(make(write_contextual_prior(twice), "100").message(), "model: arms[1]: pair 'random-walk/8' is listed twice");
    ContextualPrior unweighted = saved.value();
    unweighted.arms[1].pulls = 0.0;  // would escape the weight cap
    EXPECT_EQ(make(write_contextual_prior(unweighted), "100").message(),
              "model: arms[1]: its evidence's first entry must equal \"pulls\"");
    ContextualPrior lopsided = saved.value();
    lopsided.arms[1].evidence[1] += 1.0;
    EXPECT_EQ(make(write_contextual_prior(lopsided), "100").message(), "model: arms[1]: its evidence is not symmetric");
    ContextualPrior negative = saved.value();
    negative.arms[1].evidence[4] = -1.0;
    EXPECT_EQ(make(write_contextual_prior(negative), "100").message(), "model: arms[1]: its evidence has a negative diagonal entry");
    ContextualPrior unbounded = saved.value();
    unbounded.arms[1].evidence[1] = unbounded.arms[1].evidence[3] = 1e9;  // above the diagonal's geometric mean
    EXPECT_EQ(make(write_contextual_prior(unbounded), "100").message(),
              "model: arms[1]: its evidence is not positive semidefinite");

    // A weight of 0 checks a prior but starts the pairs as without one.
    EXPECT_FALSE(make(write_contextual_prior(renamed), "0").is_ok());
    Result<std::unique_ptr<NeighborhoodStrategy>> unused = make(learned, "0");
    ASSERT_TRUE(unused.is_ok());
    Result<ContextualPrior> fresh = parse_contextual_prior(unused.value()->learned_state());
    ASSERT_TRUE(fresh.is_ok());
    for (const ContextualArmPrior& arm : fresh.value().arms) {
        EXPECT_EQ(arm.pulls, 0.0);
        EXPECT_EQ(arm.relative_work, 0.0);
    }
}

TEST_F(BanditStrategyTest, ContextualEstimatesEachPairsNoiseFromItsResiduals) {
    // One pair, one context x, never forgetting: A = n x x^T + I and b = (sum g) x, so the
    // regression explains b . theta = (sum g)^2 |x|^2 / (1 + n |x|^2) (Sherman-Morrison) of
    // sum g^2, and v^2 = (2 * 0.1^2 + the rest) / (2 + n).
    testing::ViewHolder holder(instance(), solution());
    OptionValues values;
    ASSERT_TRUE(values.set(ContextualStrategy::kOptions[0], "random-walk").is_ok());
    ASSERT_TRUE(values.set(ContextualStrategy::kOptions[1], "4").is_ok());
    ASSERT_TRUE(values.set(ContextualStrategy::kOptions[3], "1").is_ok());  // contextual-memory
    const OptionReader reader(ContextualStrategy::kOptions, values);
    ContextualStrategy bandit(StrategyContext{instance(), reader});
    const SearchView view{instance(), solution(), holder.table, holder.delays, 1u};
    Rng rng(3);
    EXPECT_DOUBLE_EQ(bandit.noise_scale(0), 0.1);  // no evidence: the prior's scale
    const auto expected = [&](double n, double sum, double squares) {
        double xx = 0.0;
        for (const double x : bandit.last_context()) xx += x * x;
        return std::sqrt((2.0 * 0.01 + squares - sum * sum * xx / (1.0 + n * xx)) / (2.0 + n));
    };
    // Gains 0 and 2 in turn: residuals of about 1.
    for (int pull = 0; pull < 100; ++pull) {
        ASSERT_EQ(bandit.choose_arm(view, rng), 0);
        bandit.learn(pull % 2 == 0 ? 0.0 : 2.0);
    }
    EXPECT_NEAR(bandit.noise_scale(0), expected(100.0, 100.0, 200.0), 1e-9);
    EXPECT_NEAR(bandit.noise_scale(0), 1.0, 0.02);
    // A pair whose gain never varies: v falls well below the fixed 0.1.
    ContextualStrategy steady(StrategyContext{instance(), reader});
    for (int pull = 0; pull < 100; ++pull) {
        steady.choose_arm(view, rng);
        steady.learn(0.5);
    }
    EXPECT_NEAR(steady.noise_scale(0), expected(100.0, 50.0, 25.0), 1e-9);
    EXPECT_LT(steady.noise_scale(0), 0.05);  // the ridge's shrinkage leaves a little
    // The evidence travels in a prior with its gain squares; a prior saved before they were kept
    // counts as of the fixed scale, 0.1.
    Result<ContextualPrior> saved = parse_contextual_prior(bandit.learned_state());
    ASSERT_TRUE(saved.is_ok()) << saved.message();
    ASSERT_TRUE(saved.value().arms[0].gain_squares.has_value());
    EXPECT_DOUBLE_EQ(*saved.value().arms[0].gain_squares, 200.0);
    const auto from = [&](const ContextualPrior& prior) {
        OptionValues with = values;
        EXPECT_TRUE(with.set(kModelOptionSpec, write_contextual_prior(prior)).is_ok());
        return make_strategy("contextual", instance(), with);
    };
    Result<std::unique_ptr<NeighborhoodStrategy>> carried = from(saved.value());
    ASSERT_TRUE(carried.is_ok()) << carried.message();
    EXPECT_NEAR(dynamic_cast<ContextualStrategy&>(*carried.value()).noise_scale(0), bandit.noise_scale(0), 1e-12);
    ContextualPrior older = saved.value();
    older.arms[0].gain_squares.reset();
    Result<std::unique_ptr<NeighborhoodStrategy>> old = from(older);
    ASSERT_TRUE(old.is_ok()) << old.message();
    EXPECT_NEAR(dynamic_cast<ContextualStrategy&>(*old.value()).noise_scale(0), 0.1, 1e-12);
    ContextualPrior negative = saved.value();
    negative.arms[0].gain_squares = -1.0;
    EXPECT_EQ(from(negative).message(), "model: arms[0]: \"gain_squares\" must be a finite number >= 0");
}

}  // namespace
}  // namespace lnslab
