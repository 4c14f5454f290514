// Candidate proposal and evaluation for the learned strategies, and how the LNS loop tries a
// ranked strategy's candidates: distinct sorted candidates within the try budget, evaluation that
// leaves the state bit for bit as it was, applying a measured candidate, and the time split.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "lnslab/check/validator.hpp"
#include "lnslab/learn/candidate_evaluation.hpp"
#include "lnslab/learn/candidates.hpp"
#include "lnslab/lns/lns.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lns_fixture.hpp"
#include "test_support.hpp"

namespace lnslab {
namespace {

CandidateProposer proposer(const Instance& instance, CandidateSource source) {
    Result<CandidateProposer> made = CandidateProposer::create(instance, std::move(source));
    EXPECT_TRUE(made.is_ok()) << made.message();
    return std::move(made).value();
}

TEST(CandidateProposer, RefusesSourcesThatCannotPropose) {
    const testing::SolvedInstance f = testing::solved_random_instance(12, 0.0, 10, 1);
    const auto refused = [&f](CandidateSource s) { return CandidateProposer::create(f.instance, std::move(s)).message(); };
    EXPECT_EQ(refused({{}, 8, 8, 20}), "candidates need at least one base strategy");
    EXPECT_EQ(refused({{"greedy"}, 8, 8, 20}), "base strategy: unknown strategy 'greedy'");
    EXPECT_EQ(refused({{"svm"}, 8, 8, 20}), "base strategy 'svm' is itself learned; candidates come from rule-based ones");
    EXPECT_EQ(refused({{"random"}, 9, 8, 20}), "candidate sizes must satisfy 1 <= min <= max <= 1000000, got 9..8");
    EXPECT_EQ(refused({{"random"}, 8, 8, 0}), "the number of candidates must be at least 1");
}

TEST(CandidateProposer, DropsDuplicatesAndStopsAfterThreeTriesPerCandidate) {
    // Three agents have three distinct pairs: twenty wanted, 60 tries, three found, each sorted.
    const testing::SolvedInstance f = testing::solved_random_instance(12, 0.0, 3, 2);
    const testing::ViewHolder holder(f.instance, f.solution);
    CandidateProposer p = proposer(f.instance, {{"random"}, 2, 2, 20});
    CandidateSet set;
    Rng rng(3);
    p.propose(holder.view(), rng, set);
    ASSERT_EQ(set.size(), 3);
    std::set<std::vector<int>> seen;
    for (int k = 0; k < set.size(); ++k) {
        const std::vector<int> agents(set.agents(k).begin(), set.agents(k).end());
        EXPECT_TRUE(std::is_sorted(agents.begin(), agents.end()));
        EXPECT_EQ(agents.size(), 2u);
        EXPECT_EQ(set.heuristic(k), "random");
        seen.insert(agents);
    }
    EXPECT_EQ(seen.size(), 3u);
    EXPECT_FALSE(set.add(set.agents(0), "random")) << "a duplicate is not added";
}

TEST(CandidateProposer, HandsItsOptionsToItsBaseStrategies) {
    // One strategy, one size, one candidate: propose() selects once with the rng as given, so its
    // candidate is what random-walk made with the same options selects.
    const testing::SolvedInstance f = testing::solved_random_instance(16, 10.0, 60, 4);
    const testing::ViewHolder holder(f.instance, f.solution);
    const StrategyEntry& walk = *find_strategy("random-walk");
    const auto spec = std::find_if(walk.options.begin(), walk.options.end(),
                                   [](const OptionSpec& o) { return o.name == "walk-conflicts"; });
    ASSERT_NE(spec, walk.options.end());
    OptionValues vertex_edge;
    ASSERT_TRUE(vertex_edge.set(*spec, "vertex-edge").is_ok());
    const auto first_candidate = [&](const OptionValues& values, std::uint64_t seed) {
        Result<CandidateProposer> made = CandidateProposer::create(f.instance, {{"random-walk"}, 8, 8, 1}, values);
        EXPECT_TRUE(made.is_ok()) << made.message();
        CandidateSet set;
        Rng rng(seed);
        made.value().propose(holder.view(), rng, set);
        return set.empty() ? std::vector<int>{} : std::vector<int>(set.agents(0).begin(), set.agents(0).end());
    };
    int differing = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        Result<std::unique_ptr<NeighborhoodStrategy>> direct = make_strategy("random-walk", f.instance, vertex_edge);
        ASSERT_TRUE(direct.is_ok());
        std::vector<int> agents;
        Rng rng(seed);
        if (!direct.value()->select(holder.view(), 8, rng, agents)) agents.clear();
        std::sort(agents.begin(), agents.end());
        const std::vector<int> proposed = first_candidate(vertex_edge, seed);
        EXPECT_EQ(proposed, agents) << seed;
        differing += proposed != first_candidate({}, seed);
    }
    EXPECT_GT(differing, 0) << "the option changes some walk, so the proposer read it";
}

TEST(CandidateProposer, HuangEtAlsSourceMixesTwoStrategiesAndSizesFiveToSixteen) {
    const testing::SolvedInstance f = testing::solved_random_instance(24, 15.0, 120, 3);
    const testing::ViewHolder holder(f.instance, f.solution);
    CandidateProposer p = proposer(f.instance, ori_candidate_source());
    CandidateSet set;
    Rng rng(5);
    std::set<std::string_view> heuristics;
    std::set<std::size_t> sizes;
    for (int round = 0; round < 5; ++round) {
        p.propose(holder.view(), rng, set);
        EXPECT_EQ(set.size(), 20);
        for (int k = 0; k < set.size(); ++k) {
            heuristics.insert(set.heuristic(k));
            sizes.insert(set.agents(k).size());
            EXPECT_LE(set.agents(k).size(), 17u);  // a walk may add one agent beyond the size
        }
    }
    EXPECT_EQ(heuristics, (std::set<std::string_view>{"intersection", "random-walk"}));
    EXPECT_GT(sizes.size(), 5u);
}

// Everything observable about a path table: occupants up to past the longest path, parking,
// last visits and entries.
std::vector<int> table_contents(const PathTable& table, int horizon) {
    std::vector<int> out;
    for (int v = 0; v < table.cell_count(); ++v) {
        for (int t = 0; t <= horizon; ++t) out.push_back(table.occupant(v, t));
        out.push_back(table.parked_from(v));
        out.push_back(table.parked_agent(v));
        out.push_back(table.last_visit(v));
        FreeSpan span{};
        out.push_back(table.next_free_span(v, 0, span) ? span.last : -2);
    }
    out.push_back(static_cast<int>(table.entry_count()));
    return out;
}

TEST(CandidateEvaluator, MeasuresEveryCandidateAndLeavesTheStateBitForBit) {
    const testing::SolvedInstance f = testing::solved_random_instance(20, 10.0, 90, 4);
    Result<SearchState> made = SearchState::create(f.instance, f.solution);
    ASSERT_TRUE(made.is_ok()) << made.message();
    SearchState state = std::move(made).value();
    int horizon = 0;
    for (const Path& p : state.solution()) horizon = std::max(horizon, static_cast<int>(p.size()) + 2);
    const std::uint64_t hash = solution_hash(state.solution());
    const std::vector<int> contents = table_contents(state.table(), horizon);
    const std::int64_t cost = state.sum_of_costs();

    ManualClock clock;
    Rng rng(8);
    CandidateProposer p = proposer(f.instance, {{"random-walk-prob"}, 8, 8, 20});
    CandidateEvaluator evaluator(f.instance, 3, 0.6, clock, rng);
    CandidateSet set;
    std::vector<double> improvements;
    p.propose(state.view(), rng, set);
    evaluator.evaluate(state, set, improvements);
    ASSERT_EQ(static_cast<int>(improvements.size()), set.size());
    EXPECT_EQ(solution_hash(state.solution()), hash);
    EXPECT_EQ(table_contents(state.table(), horizon), contents);
    EXPECT_EQ(state.sum_of_costs(), cost);

    int best = -1;
    for (int k = 0; k < set.size(); ++k) {
        // A mean over three runs of whole improvements.
        EXPECT_EQ(improvements[static_cast<std::size_t>(k)] * 3, std::round(improvements[static_cast<std::size_t>(k)] * 3));
        // The one-replan gain counts a worse run as 0: never below the mean improvement nor 0.
        const double gain = evaluator.gains()[static_cast<std::size_t>(k)];
        EXPECT_EQ(gain * 3, std::round(gain * 3));
        EXPECT_GE(gain, std::max(0.0, improvements[static_cast<std::size_t>(k)]));
        EXPECT_EQ(gain > 0.0, evaluator.improving(k));
        if (evaluator.improving(k) && (best < 0 || improvements[static_cast<std::size_t>(k)] > improvements[static_cast<std::size_t>(best)])) {
            best = k;
        }
    }
    ASSERT_GE(best, 0) << "some candidate of a PP solution improves";
    evaluator.apply(state, set, best);
    EXPECT_LT(state.sum_of_costs(), cost);
    EXPECT_GE(static_cast<double>(cost - state.sum_of_costs()), improvements[static_cast<std::size_t>(best)]);
    EXPECT_EQ(sum_of_costs(state.solution()), state.sum_of_costs());
    const Violation v = validate_solution(f.instance, state.solution());
    EXPECT_TRUE(v.ok()) << v.message;
    // The table holds the new solution exactly: rebuilding the state gives the same contents.
    const SearchState rebuilt = std::move(SearchState::create(f.instance, state.solution())).value();
    EXPECT_EQ(table_contents(state.table(), horizon), table_contents(rebuilt.table(), horizon));
}

TEST(CandidateEvaluator, ASingleDelayedAgentWithRoomImprovesByItsDelayInEveryRun) {
    // Agent 0 waits twice before walking its corridor; nobody is in its way.
    Result<Instance> instance = testing::instance_from_rows({"....."}, {{0, 0, 4, 0}});
    ASSERT_TRUE(instance.is_ok());
    SearchState state = std::move(SearchState::create(instance.value(), {{0, 0, 0, 1, 2, 3, 4}})).value();
    ManualClock clock;
    Rng rng(1);
    CandidateEvaluator evaluator(instance.value(), 4, 0.6, clock, rng);
    CandidateSet set;
    set.add(std::vector<int>{0}, "handmade");
    std::vector<double> improvements;
    evaluator.evaluate(state, set, improvements);
    EXPECT_EQ(improvements, std::vector<double>{2.0});
    EXPECT_EQ(std::vector<double>(evaluator.gains().begin(), evaluator.gains().end()), std::vector<double>{2.0});
    EXPECT_TRUE(evaluator.improving(0));
    evaluator.apply(state, set, 0);
    EXPECT_EQ(state.solution()[0], (Path{0, 1, 2, 3, 4}));
    EXPECT_EQ(state.delay(), 0);
}

TEST(CandidateEvaluator, PbsLabelsEachCandidateByOneRunAndLeavesTheStateAlone) {
    // Agent 0 waits twice before walking row 0; agent 1 sits at its goal on row 1.
    Result<Instance> instance = testing::instance_from_rows({".....", "....."}, {{0, 0, 4, 0}, {3, 1, 3, 1}});
    ASSERT_TRUE(instance.is_ok()) << instance.message();
    const Solution initial{{0, 0, 0, 1, 2, 3, 4}, {8}};
    SearchState state = std::move(SearchState::create(instance.value(), initial)).value();
    ManualClock clock;
    Rng rng(1);
    const std::uint64_t draws = Rng(1).next_u64();
    CandidateEvaluator evaluator(instance.value(), 4, 0.6, clock, rng, LabelReplanner::kPbs);
    CandidateSet set;
    set.add(std::vector<int>{0}, "handmade");
    set.add(std::vector<int>{0, 1}, "handmade");
    set.add(std::vector<int>{1}, "handmade");
    std::vector<double> improvements;
    evaluator.evaluate(state, set, improvements);
    // One run each (whole numbers, though 4 were asked): agent 0's delay, or 0 for agent 1 alone.
    EXPECT_EQ(improvements, (std::vector<double>{2.0, 2.0, 0.0}));
    EXPECT_TRUE(evaluator.improving(0));
    EXPECT_FALSE(evaluator.improving(2));
    EXPECT_EQ(state.solution(), initial);
    EXPECT_EQ(rng.next_u64(), draws) << "PBS draws nothing";
    evaluator.apply(state, set, 1);
    EXPECT_EQ(state.delay(), 0);
    EXPECT_TRUE(validate_solution(instance.value(), state.solution()).ok());
}

TEST(RankedStrategyInTheLoop, TriesCandidatesUntilOneIsAcceptedAndSplitsTheTime) {
    const testing::SolvedInstance f = testing::solved_random_instance(20, 10.0, 90, 4);
    testing::SteppingClock clock(1e-6);
    LnsOptions options;
    options.strategy = "svm";
    options.options = testing::strategy_options(*find_strategy("svm"), f.instance);
    options.acceptance = Acceptance::kStrict;
    options.max_iterations = 60;
    options.seed = 2;
    Result<std::unique_ptr<Lns>> made = Lns::create(f.instance, f.solution, options, clock);
    ASSERT_TRUE(made.is_ok()) << made.message();
    Lns& lns = *made.value();
    std::int64_t tries = 0;
    bool retried = false;
    while (lns.iterate()) {
        const IterationRecord& r = lns.last_iteration();
        ASSERT_GE(r.tries, 1);
        ASSERT_LE(r.tries, 20);
        // Only the last try can have been accepted; a rejected iteration tried every candidate.
        if (r.tries > 1) retried = true;
        if (r.accepted) {
            EXPECT_LT(r.new_sum_of_costs, r.old_sum_of_costs);
        } else {
            EXPECT_EQ(r.new_sum_of_costs, r.old_sum_of_costs);
        }
        EXPECT_GT(r.prediction_us, 0.0);
        EXPECT_LT(r.prediction_us, r.selection_us);
        EXPECT_EQ(r.neighborhood_size, static_cast<int>(lns.last_neighborhood().size()));
        tries += r.tries;
    }
    EXPECT_TRUE(retried) << "strict acceptance rejects some best-ranked candidates";
    EXPECT_EQ(lns.neighborhoods_tried(), tries);
    EXPECT_GT(lns.prediction_time(), 0.0);
    EXPECT_LT(lns.prediction_time(), lns.selection_time());
    EXPECT_NEAR(lns.selection_time() + lns.replan_time(), lns.core_time(), 1e-9);
    EXPECT_LT(lns.delay(), lns.initial_delay());
    EXPECT_TRUE(validate_solution(f.instance, lns.solution()).ok());
}

TEST(RankedStrategyInTheLoop, StopsTryingCandidatesWhenTheTimeLimitIsReached) {
    // Every clock reading advances 0.1 s: the one-second budget runs out during the first
    // iteration, which then tries no further candidate.
    const testing::SolvedInstance f = testing::solved_random_instance(20, 10.0, 90, 4);
    testing::SteppingClock clock(0.1);
    LnsOptions options;
    options.strategy = "svm";
    options.options = testing::strategy_options(*find_strategy("svm"), f.instance);
    options.acceptance = Acceptance::kStrict;
    options.time_limit = 1.0;
    Result<std::unique_ptr<Lns>> made = Lns::create(f.instance, f.solution, options, clock);
    ASSERT_TRUE(made.is_ok()) << made.message();
    Lns& lns = *made.value();
    while (lns.iterate()) {
    }
    EXPECT_EQ(lns.stop_reason(), StopReason::kTimeLimit);
    EXPECT_EQ(lns.iterations(), 1);
    EXPECT_LT(lns.last_iteration().tries, 20);
}

}  // namespace
}  // namespace lnslab
