#include "collect_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cpu_clock.hpp"
#include "exit_codes.hpp"
#include "file_io.hpp"
#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/io/generators.hpp"
#include "lnslab/io/map_format.hpp"
#include "lnslab/io/scenario_format.hpp"
#include "lnslab/learn/candidate_evaluation.hpp"
#include "lnslab/learn/neural_runtime.hpp"
#include "lnslab/learn/nns_input.hpp"
#include "lnslab/learn/nns_model.hpp"
#include "lnslab/learn/ranking.hpp"
#include "nns/nns_dataset.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "steady_clock.hpp"
#include "torch_plugin.hpp"

namespace lnslab::native {
namespace {

constexpr int kDefaultPpRuns = 6;

int fail_collect(const std::string& message) {
    std::fprintf(stderr, "lnslab: error: %s (see 'lnslab collect --help')\n", printable(message).c_str());
    return kExitUsage;
}

// The unified setting's candidates on the paper's maps: the rule-based strategy and size that did
// best in lnslab's 60 s runs, as scripts/train-svm-models.sh trains `svm` with; elsewhere
// random-walk-prob with 8 agents (`train svm`'s default).
CandidateSource unified_source(const std::string& map_name) {
    struct Row {
        const char* map;
        const char* strategy;
        int size;
    };
    static constexpr Row kRows[] = {{"random-32-32-20", "random-walk", 8}, {"warehouse-10-20-10-2-1", "random-walk", 16}};
    for (const Row& row : kRows) {
        if (map_name == row.map) return {{row.strategy}, row.size, row.size, kNnsCandidates};
    }
    return {{"random-walk-prob"}, 8, 8, kNnsCandidates};
}

// Over the states seen, sums of the rank (1 = the best label) and of the one-replan gain
// (CandidateEvaluator::gains) of the model's pick, of the first candidate and of a uniformly drawn
// one: the rank is what training optimises, the gain what an LNS iteration gets.
struct PickRanks {
    struct Sums {
        double rank = 0.0;
        double gain = 0.0;
    };
    Sums model;
    Sums first;
    Sums uniform;
    std::int64_t states = 0;

    void add(std::span<const double> labels, std::span<const double> gains, int pick) {
        model.rank += competition_rank(labels, pick);
        model.gain += gains[static_cast<std::size_t>(pick)];
        first.rank += competition_rank(labels, 0);
        first.gain += gains[0];
        const double n = static_cast<double>(labels.size());
        for (int k = 0; k < static_cast<int>(labels.size()); ++k) {
            uniform.rank += competition_rank(labels, k) / n;
            uniform.gain += gains[static_cast<std::size_t>(k)] / n;
        }
        ++states;
    }

    std::string text() const {
        const double n = static_cast<double>(std::max<std::int64_t>(states, 1));
        char line[240];
        std::snprintf(line, sizeof line,
                      "model's pick: mean rank %.2f, one-replan gain %.2f (first candidate %.2f, %.2f; uniform %.2f, %.2f) "
                      "over %lld states",
                      model.rank / n, model.gain / n, first.rank / n, first.gain / n, uniform.rank / n, uniform.gain / n,
                      static_cast<long long>(states));
        return line;
    }
};

// The model of --model, checked against what collect proposes.
Result<NnsModel> read_ranked_model(const std::string& path, const NnsDatasetHeader& header, const Grid& grid) {
    Result<std::string> text = read_text_file(path);
    if (!text.is_ok()) return Status::error(text.message());
    Result<NnsModel> model = parse_nns_model(text.value());
    if (!model.is_ok()) return Status::error(path + ": " + model.message());
    const NnsModel& m = model.value();
    if (Status s = check_nns_model(m, header.setting, grid); !s.is_ok()) return Status::error(path + ": " + s.message());
    const CandidateSource& trained = m.training.source;
    if (trained.strategies != header.source.strategies || trained.min_size != header.source.min_size ||
        trained.max_size != header.source.max_size) {
        return Status::error(path + ": the model ranks candidates of " + trained.strategies.front() + " M " +
                             std::to_string(trained.min_size) + ", collect proposes " + header.source.strategies.front() +
                             " M " + std::to_string(header.source.min_size) + " (give --strategy and --neighborhood-size)");
    }
    return model;
}

}  // namespace

CLI::App& add_collect_command(CLI::App& app, CollectOptions& o) {
    CLI::App& cmd = *app.add_subcommand(
        "collect", "Collect Neural-LNS training data: labelled candidate neighborhoods along LNS runs on generated scenes");
    cmd.add_option("--map", o.map_path, "MovingAI .map file")->required();
    cmd.add_option("--agents", o.agents, "Agents per scene")->required()->check(positive());
    cmd.add_option("--scenes", o.scenes, "Scenes to collect (the file's total with --resume)")->check(positive())->capture_default_str();
    cmd.add_option("--first-seed", o.first_seed,
                   "Scene i is `lnslab gen scen --seed <first-seed + i>` (use other seeds for validation data; the "
                   "benchmark's random-1..25 scenarios are never used)")
        ->capture_default_str();
    cmd.add_option("--iterations", o.iterations, "LNS iterations (samples) per scene")->check(positive())->capture_default_str();
    cmd.add_option("--init", o.init, "Initial solver of every scene")->capture_default_str();
    cmd.add_option("--init-time-limit", o.init_time_limit, "CPU seconds for each scene's initial solution")
        ->check(positive())
        ->capture_default_str();
    cmd.add_option("--strategy", o.strategy,
                   "Base strategy proposing the candidates (default: the map's best rule-based one, as for `svm`: "
                   "random-walk on random-32-32-20 and warehouse-10-20-10-2-1, else random-walk-prob)");
    cmd.add_option("--neighborhood-size", o.size,
                   "Agents per candidate (default: 16 on warehouse-10-20-10-2-1, else 8)")
        ->check(positive());
    cmd.add_flag("--ori", o.ori,
                 "Yan & Wu's setting (for `ori-nns`): random with 50 agents on empty-32-32, random-walk with 10 on ost003d, "
                 "with 25 elsewhere; labels by one PBS replan");
    cmd.add_option("--candidates", o.candidates, "Candidates proposed per state")->check(CLI::Range(2, 65535))->capture_default_str();
    cmd.add_option("--runs", o.runs,
                   "PP replans per candidate, averaged into its label (default 6, as `train svm` and the reference's "
                   "collection; 1 with --ori)")
        ->check(CLI::Range(1, 1000));
    cmd.add_option("--run-time-cap", o.run_time_cap, "CPU seconds each labelling replan may take (as --pp-time-cap, --pbs-time-cap)")
        ->check(positive())
        ->capture_default_str();
    cmd.add_option("--out", o.out_path, "Dataset file to write")->required();
    cmd.add_option("--seed", o.seed, "Seed of the initial solutions, the candidates and the PP orders")->capture_default_str();
    cmd.add_flag("--resume", o.resume,
                 "Continue --out, collected with the same options: keep its complete scenes, collect again a scene cut "
                 "short, go on up to --scenes");
    cmd.add_option("--model", o.model_path,
                   "A Neural-LNS model (JSON sidecar) to measure: at every state its pick (the best-scored candidate, "
                   "without the diversity mask) is ranked among the labels, 1 = the best; the mean rank is printed per "
                   "scene and in all, beside the first candidate's and a uniform draw's (needs LibTorch)");
    cmd.add_option("--advance", o.advance_model,
                   "Which candidate the state advances with: oracle (the best improving one, as the paper) or model "
                   "(--model's pick when one of its runs improves: the states the model itself visits)")
        ->transform(CLI::CheckedTransformer(std::map<std::string, bool>{{"oracle", false}, {"model", true}}))
        ->default_str("oracle");
    return cmd;
}

int run_collect(const CollectOptions& o) {
    SteadyClock clock;
    ProcessCpuClock cpu_clock;
    const double began = clock.now_seconds();
    if (find_initial_solver(o.init) == nullptr) return fail_collect("unknown initial solver '" + o.init + "'");
    if (o.ori && (!o.strategy.empty() || o.size != 0)) return fail_collect("--ori fixes the strategy and size; give neither");
    if (o.ori && o.runs > 1) return fail_collect("--ori labels by one PBS replan, which is deterministic: --runs must be 1");
    current_activity() = "reading the map";
    Result<std::string> map_text = read_text_file(o.map_path);
    if (!map_text.is_ok()) return fail_input(map_text.message());
    Result<Grid> parsed = parse_map(map_text.value());
    if (!parsed.is_ok()) return fail_input(o.map_path + ": " + parsed.message());
    const Grid& grid = parsed.value();
    const std::string map_name = std::filesystem::path(o.map_path).stem().string();
    const std::string map_file = std::filesystem::path(o.map_path).filename().string();

    const NnsPooling pooling = default_nns_pooling(grid, map_name);
    NnsDatasetHeader header = make_nns_dataset_header(grid, map_name, o.agents, pooling);
    header.setting = o.ori ? NnsSetting::kOri : NnsSetting::kUnified;
    header.source = o.ori ? ori_nns_candidate_source(map_name) : unified_source(map_name);
    if (!o.strategy.empty()) header.source.strategies = {o.strategy};
    if (o.size > 0) header.source.min_size = header.source.max_size = o.size;
    header.source.count = o.candidates;
    header.replanner = o.ori ? "pbs" : "pp";
    header.runs = o.ori ? 1 : (o.runs > 0 ? o.runs : kDefaultPpRuns);
    header.run_time_cap = o.run_time_cap;

    if (o.advance_model && o.model_path.empty()) return fail_collect("--advance model needs --model");
    std::optional<NnsModel> ranked_model;
    std::unique_ptr<NeuralRuntime> runtime;
    if (!o.model_path.empty()) {
        Result<std::unique_ptr<NeuralRuntime>> loaded = torch_runtime_for(o.model_path);
        if (!loaded.is_ok()) return fail_collect("--model needs LibTorch: " + loaded.message());
        runtime = std::move(loaded).value();
        Result<NnsModel> model = read_ranked_model(o.model_path, header, grid);
        if (!model.is_ok()) return fail_input(model.message());
        ranked_model = std::move(model).value();
    }

    std::optional<NnsDatasetWriter> writer;
    std::uint64_t next_seed = o.first_seed;
    std::int64_t samples = 0;
    if (o.resume && std::filesystem::exists(o.out_path)) {
        Result<NnsDataset> old = read_nns_dataset(o.out_path);
        if (!old.is_ok()) return fail_input(old.message());
        if (Status s = check_map_identity(old.value().header.map, grid); !s.is_ok()) {
            return fail_input(o.out_path + ": " + s.message());
        }
        if (Status s = check_same_collection(old.value().header, header); !s.is_ok()) {
            return fail_input(o.out_path + ": " + s.message() + " (resume with the options it was collected with)");
        }
        if (!old.value().warning.empty()) std::fprintf(stderr, "lnslab: warning: %s\n", old.value().warning.c_str());
        const int kept = old.value().complete_scenes;
        if (kept > 0) next_seed = old.value().scenes[static_cast<std::size_t>(kept - 1)].seed + 1;
        for (const NnsSample& s : old.value().samples) samples += s.scene < kept ? 1 : 0;
        Result<NnsDatasetWriter> resumed = NnsDatasetWriter::resume(o.out_path, old.value());
        if (!resumed.is_ok()) return fail_input(resumed.message());
        writer.emplace(std::move(resumed).value());
        std::printf("%s: %d complete scenes (%lld samples) kept\n", o.out_path.c_str(), kept, static_cast<long long>(samples));
    } else {
        Result<NnsDatasetWriter> created = NnsDatasetWriter::create(o.out_path, header);
        if (!created.is_ok()) return fail_input(created.message());
        writer.emplace(std::move(created).value());
    }
    std::printf("%s: %d agents, candidates of %s M %d, labels by %d %s replan%s each; pooling %d/%d/%d\n", map_name.c_str(),
                o.agents, header.source.strategies.front().c_str(), header.source.min_size, header.runs,
                header.replanner.c_str(), header.runs == 1 ? "" : "s", pooling.space, pooling.time, pooling.cutoff);
    std::fflush(stdout);

    PickRanks all_ranks;
    std::vector<double> scores;
    std::vector<int> order;
    ProgressLine progress;
    std::vector<double> labels;
    CandidateSet candidates;
    for (std::uint64_t scene_seed = next_seed; writer->scenes() < o.scenes; ++scene_seed) {
        const int scene = writer->scenes();
        const std::string scene_text = "scene " + std::to_string(scene + 1) + "/" + std::to_string(o.scenes);
        if (const double now = clock.now_seconds(); progress.due(now)) progress.draw(now, scene_text + ": initial solution");
        current_activity() = "generating a scene";
        Rng scenario_rng(scene_seed);
        Result<std::vector<ScenarioEntry>> entries = generate_scenario(grid, map_file, o.agents, scenario_rng);
        if (!entries.is_ok()) return fail_input(entries.message());
        Result<std::vector<Agent>> agents = select_agents(entries.value(), grid, o.agents);
        if (!agents.is_ok()) return fail_input(agents.message());
        Result<Instance> made = Instance::create(grid, std::move(agents).value());
        if (!made.is_ok()) return fail_input(made.message());
        const Instance& instance = made.value();
        const std::uint64_t base = Rng::derive_seed(o.seed, scene_seed);
        Rng init_rng(Rng::derive_seed(base, 0));
        Solution initial;
        InitialSolveStats stats;
        current_activity() = "finding an initial solution";
        if (Status s = solve_initial(o.init, instance, init_rng, Deadline(cpu_clock, o.init_time_limit), initial, stats);
            !s.is_ok()) {
            // A scene without a start is skipped: hours of collection do not end on one seed.
            progress.clear();
            std::fprintf(stderr, "lnslab: warning: scene seed %llu skipped, no initial solution: %s\n",
                         static_cast<unsigned long long>(scene_seed), s.message().c_str());
            continue;
        }
        Result<SearchState> created = SearchState::create(instance, std::move(initial));
        if (!created.is_ok()) return fail_input(created.message());
        SearchState state = std::move(created).value();
        Rng rng(Rng::derive_seed(base, 1));
        Result<CandidateProposer> proposer = CandidateProposer::create(instance, header.source);
        if (!proposer.is_ok()) return fail_collect(proposer.message());
        CandidateEvaluator labeller(instance, header.runs, o.run_time_cap, cpu_clock, rng,
                                    o.ori ? LabelReplanner::kPbs : LabelReplanner::kPp);
        NnsInputBuilder builder(instance, pooling);
        std::unique_ptr<NeuralScorer> scorer;
        if (ranked_model) {
            Result<std::unique_ptr<NeuralScorer>> loaded = runtime->load(*ranked_model, instance);
            if (!loaded.is_ok()) return fail_input(o.model_path + ": " + loaded.message());
            scorer = std::move(loaded).value();
        }
        PickRanks scene_ranks;
        const std::int64_t initial_delay = state.delay();
        if (Status s = writer->begin_scene(scene_seed, builder.input()); !s.is_ok()) return fail_input(s.message());
        current_activity() = "collecting";
        int iteration = 1;
        for (; iteration <= o.iterations; ++iteration) {
            if (const double now = clock.now_seconds(); progress.due(now)) {
                progress.draw(now, scene_text + ", iteration " + std::to_string(iteration) + "/" + std::to_string(o.iterations) +
                                       ", " + std::to_string(samples) + " samples, delay " + std::to_string(state.delay()) +
                                       ", " + duration_text(now - began));
            }
            proposer.value().propose(state.view(), rng, candidates);
            if (candidates.size() < 2) break;  // nothing left to rank
            labeller.evaluate(state, candidates, labels);
            builder.set_state(state.solution());
            if (Status s = writer->add_sample(iteration, builder.input(), candidates, labels); !s.is_ok()) {
                return fail_input(s.message());
            }
            ++samples;
            int pick = -1;
            if (scorer != nullptr) {
                scores.resize(static_cast<std::size_t>(candidates.size()));
                if (Status s = scorer->score(builder.input(), candidates, scores); !s.is_ok()) {
                    return fail_input(o.model_path + ": the network failed: " + s.message());
                }
                order_by_score(scores, order);
                pick = order.front();
                scene_ranks.add(labels, labeller.gains(), pick);
                all_ranks.add(labels, labeller.gains(), pick);
            }
            if (o.advance_model) {
                if (labeller.improving(pick)) labeller.apply(state, candidates, pick);
                continue;
            }
            // The greedy oracle step: the best improving candidate (the first on ties).
            int best = -1;
            for (int k = 0; k < candidates.size(); ++k) {
                if (labeller.improving(k) && (best < 0 || labels[static_cast<std::size_t>(k)] > labels[static_cast<std::size_t>(best)])) {
                    best = k;
                }
            }
            if (best >= 0) labeller.apply(state, candidates, best);
        }
        if (Status s = writer->end_scene(); !s.is_ok()) return fail_input(s.message());
        progress.clear();
        std::printf("scene %d/%d (seed %llu): %d samples, delay %lld -> %lld, %s\n", scene + 1, o.scenes,
                    static_cast<unsigned long long>(scene_seed), iteration - 1, static_cast<long long>(initial_delay),
                    static_cast<long long>(state.delay()), duration_text(clock.now_seconds() - began).c_str());
        if (scorer != nullptr) std::printf("  %s\n", scene_ranks.text().c_str());
        std::fflush(stdout);
    }
    progress.finish();
    std::printf("wrote %s: %d scene%s, %lld samples, %s\n", o.out_path.c_str(), writer->scenes(), writer->scenes() == 1 ? "" : "s",
                static_cast<long long>(samples),
                duration_text(clock.now_seconds() - began).c_str());
    if (all_ranks.states > 0) std::printf("%s: %s\n", o.model_path.c_str(), all_ranks.text().c_str());
    return kExitOk;
}

}  // namespace lnslab::native
