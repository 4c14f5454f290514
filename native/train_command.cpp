#include "train_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

#include "cpu_clock.hpp"
#include "exit_codes.hpp"
#include "file_io.hpp"
#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/io/generators.hpp"
#include "lnslab/io/map_format.hpp"
#include "lnslab/learn/candidate_evaluation.hpp"
#include "lnslab/learn/ranking.hpp"
#include "lnslab/learn/svm_features.hpp"
#include "lnslab/learn/svm_model.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "steady_clock.hpp"
#include "svm_trainer.hpp"

namespace lnslab::native {
namespace {

constexpr int kMaxScenes = 50;
// svm_rank's -e 0.01 in the published pipeline: the cutting-plane solver's tolerance.
constexpr double kTrainerEpsilon = 0.01;
constexpr auto kWidth = static_cast<std::size_t>(kNeighborhoodFeatureCount);

int fail_train(const std::string& message) {
    std::fprintf(stderr, "lnslab: error: %s (see 'lnslab train svm --help')\n", message.c_str());
    return kExitUsage;
}

// The `gen scen` seed of training scene i (validation scenes follow at +kMaxScenes), so every
// scene can be remade with `lnslab gen scen --seed`.
std::uint64_t scenario_seed(std::uint64_t seed, int i) { return 1000 + 100 * seed + static_cast<std::uint64_t>(i); }

// One scene being improved: its instance, search state, candidates and their measurements.
struct Scene {
    std::uint64_t seed = 0;
    Instance instance;
    std::optional<SearchState> state;
    Rng rng;
    std::optional<CandidateProposer> proposer;
    std::unique_ptr<CandidateEvaluator> evaluator;
    std::unique_ptr<AgentFeatures> features;
    CandidateSet candidates;
    std::vector<double> improvements;
    std::vector<double> rows;  // normalised features of the candidates
    std::vector<int> grades;
};

// The candidates of a scene's current state, measured and described by normalised features.
void measure(Scene& scene) {
    scene.proposer->propose(scene.state->view(), scene.rng, scene.candidates);
    scene.evaluator->evaluate(*scene.state, scene.candidates, scene.improvements);
    scene.features->compute(scene.state->solution());
    scene.rows.resize(static_cast<std::size_t>(scene.candidates.size()) * kWidth);
    for (int k = 0; k < scene.candidates.size(); ++k) {
        scene.features->aggregate(scene.candidates.agents(k),
                                  std::span<double>(scene.rows).subspan(static_cast<std::size_t>(k) * kWidth, kWidth));
    }
    normalise_columns(scene.rows, kNeighborhoodFeatureCount);
    scene.grades.resize(static_cast<std::size_t>(scene.candidates.size()));
    grade_improvements(scene.improvements, scene.grades);
}

// Index of the highest-scoring candidate (the first on ties), by `weights`.
int predicted_best(const Scene& scene, const std::vector<double>& weights) {
    int best = 0;
    double best_score = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < scene.candidates.size(); ++k) {
        const double s = svm_score(weights, std::span<const double>(scene.rows).subspan(static_cast<std::size_t>(k) * kWidth, kWidth));
        if (s > best_score) {
            best = k;
            best_score = s;
        }
    }
    return best;
}

// A validation query: normalised features and measured improvements of one state's candidates.
struct Query {
    std::vector<double> rows;
    std::vector<double> truth;
};

// Mean over `queries` of the competition rank, by measured improvement, of the candidate the
// weights score highest.
double average_rank(const std::vector<Query>& queries, const std::vector<double>& weights) {
    if (queries.empty()) return 0.0;
    double total = 0.0;
    for (const Query& q : queries) {
        int best = 0;
        double best_score = -std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < q.truth.size(); ++k) {
            const double s = svm_score(weights, std::span<const double>(q.rows).subspan(k * kWidth, kWidth));
            if (s > best_score) {
                best = static_cast<int>(k);
                best_score = s;
            }
        }
        total += competition_rank(q.truth, best);
    }
    return total / static_cast<double>(queries.size());
}

}  // namespace

CLI::App& add_train_command(CLI::App& app, TrainSvmOptions& o) {
    CLI::App& train = *app.add_subcommand("train", "Train a learned neighborhood strategy");
    train.require_subcommand(1);
    CLI::App& svm = *train.add_subcommand(
        "svm", "Train an SVM-LNS ranking model online on generated scenarios of a map (the paper's scheme)");
    svm.add_option("--map", o.map_path, "MovingAI .map file")->required();
    svm.add_option("--agents", o.agents, "Agents per training and validation scene")->required()->check(positive());
    svm.add_option("--setting", o.setting,
                   "unified: candidates from --base with --size (the paper's SVM); ori: random-walk or intersection, "
                   "sizes 5-16 (Huang et al.'s, for --strategy ori-svm)")
        ->check(CLI::IsMember({"unified", "ori"}))
        ->capture_default_str();
    svm.add_option("--base", o.base, "Base strategy proposing the candidates (unified setting)")->capture_default_str();
    svm.add_option("--size", o.size, "Neighborhood size of the candidates (unified setting)")->check(positive())->capture_default_str();
    svm.add_option("--candidates", o.candidates, "Candidates per state")->check(positive())->capture_default_str();
    svm.add_option("--runs", o.runs, "PP replans per candidate for its label (mean improvement)")->check(positive())->capture_default_str();
    svm.add_option("--scenes", o.scenes, "Training scenes")->check(CLI::Range(1, kMaxScenes))->capture_default_str();
    svm.add_option("--validation-scenes", o.validation_scenes, "Validation scenes")->check(CLI::Range(1, kMaxScenes))->capture_default_str();
    svm.add_option("--iterations", o.iterations, "Training iterations (and states per validation scene)")->check(positive())->capture_default_str();
    svm.add_option("--seed", o.seed,
                   "Seed: training scene i is `lnslab gen scen --seed <1000 + 100*seed + i>`, validation scene j the same "
                   "with i = 50 + j (at most 2^53: the model records it as a JSON number)")
        ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1} << 53))
        ->capture_default_str();
    svm.add_option("--c", o.c, "The SVM's regularisation constant C")->check(positive())->capture_default_str();
    svm.add_option("--init", o.init, "Initial solver of every scene")->capture_default_str();
    svm.add_option("--init-time-limit", o.init_time_limit, "CPU seconds for each scene's initial solution")->check(positive())->capture_default_str();
    svm.add_option("--run-time-cap", o.run_time_cap, "CPU seconds each labelling replan may take")->check(positive())->capture_default_str();
    svm.add_option("--out", o.out_path, "Model file to write (JSON)")->required();
    svm.add_option("--log", o.log_path, "Write one CSV row per training iteration to this file");
    return train;
}

int run_train_svm(const TrainSvmOptions& o) {
    // Wall time for the progress and the record; CPU time for the initial solvers' limits and the
    // labelling replans' caps, so that a busy machine does not change what is learned.
    SteadyClock clock;
    ProcessCpuClock cpu_clock;
    const double began = clock.now_seconds();
    const double cpu_began = cpu_clock.now_seconds();
    if (find_initial_solver(o.init) == nullptr) return fail_train("unknown initial solver '" + o.init + "'");
    Result<std::string> map_text = read_text_file(o.map_path);
    if (!map_text.is_ok()) return fail_input(map_text.message());
    Result<Grid> grid = parse_map(map_text.value());
    if (!grid.is_ok()) return fail_input(o.map_path + ": " + grid.message());
    const std::string map_name = std::filesystem::path(o.map_path).stem().string();
    const std::string map_file = std::filesystem::path(o.map_path).filename().string();

    const bool ori = o.setting == "ori";
    CandidateSource source = ori ? ori_candidate_source() : CandidateSource{{o.base}, o.size, o.size, o.candidates};
    source.count = o.candidates;

    std::FILE* log = nullptr;
    if (!o.log_path.empty()) {
        log = std::fopen(o.log_path.c_str(), "w");
        if (log == nullptr) return fail_input("cannot write '" + o.log_path + "'");
        std::fputs("iteration,seconds,queries,pairs,validation_rank,best_iteration,best_validation_rank,mean_training_delay\n", log);
    }
    ProgressLine progress;
    const auto show = [&](const std::string& text) {
        if (const double now = clock.now_seconds(); progress.due(now)) progress.draw(now, text);
    };

    // Scenes: generated scenarios with initial solutions.
    const int total_scenes = o.scenes + o.validation_scenes;
    std::vector<std::unique_ptr<Scene>> scenes;
    for (int i = 0; i < total_scenes; ++i) {
        const bool validation = i >= o.scenes;
        auto scene = std::make_unique<Scene>();
        scene->seed = scenario_seed(o.seed, validation ? kMaxScenes + i - o.scenes : i);
        show("preparing scene " + std::to_string(i + 1) + "/" + std::to_string(total_scenes));
        Rng scenario_rng(scene->seed);
        Result<std::vector<ScenarioEntry>> entries = generate_scenario(grid.value(), map_file, o.agents, scenario_rng);
        if (!entries.is_ok()) return fail_input(entries.message());
        Result<std::vector<Agent>> agents = select_agents(entries.value(), grid.value(), o.agents);
        if (!agents.is_ok()) return fail_input(agents.message());
        Result<Instance> instance = Instance::create(grid.value(), std::move(agents).value());
        if (!instance.is_ok()) return fail_input(instance.message());
        scene->instance = std::move(instance).value();
        Rng init_rng(Rng::derive_seed(scene->seed, 0));
        Solution initial;
        InitialSolveStats stats;
        if (Status s = solve_initial(o.init, scene->instance, init_rng, Deadline(cpu_clock, o.init_time_limit), initial, stats);
            !s.is_ok()) {
            std::fprintf(stderr, "lnslab: error: no initial solution for scene seed %llu: %s\n",
                         static_cast<unsigned long long>(scene->seed), s.message().c_str());
            return kExitNoSolution;
        }
        Result<SearchState> state = SearchState::create(scene->instance, std::move(initial));
        if (!state.is_ok()) return fail_input(state.message());
        scene->state.emplace(std::move(state).value());
        scene->rng = Rng(Rng::derive_seed(scene->seed, 1));
        Result<CandidateProposer> proposer = CandidateProposer::create(scene->instance, source);
        if (!proposer.is_ok()) return fail_train(proposer.message());
        scene->proposer.emplace(std::move(proposer).value());
        scene->evaluator = std::make_unique<CandidateEvaluator>(scene->instance, o.runs, o.run_time_cap, cpu_clock, scene->rng);
        scene->features = std::make_unique<AgentFeatures>(scene->instance);
        scenes.push_back(std::move(scene));
    }

    // Validation data: each validation scene advanced by its measured best candidate.
    std::vector<Query> validation;
    for (int v = 0; v < o.validation_scenes; ++v) {
        Scene& scene = *scenes[static_cast<std::size_t>(o.scenes + v)];
        for (int it = 1; it <= o.iterations; ++it) {
            show("validation data: scene " + std::to_string(v + 1) + "/" + std::to_string(o.validation_scenes) + ", state " +
                 std::to_string(it) + "/" + std::to_string(o.iterations));
            measure(scene);
            if (scene.candidates.size() < 2) break;  // (nearly) nothing left to improve
            validation.push_back({scene.rows, scene.improvements});
            int best = -1;
            for (int k = 0; k < scene.candidates.size(); ++k) {
                if (scene.evaluator->improving(k) &&
                    (best < 0 || scene.improvements[static_cast<std::size_t>(k)] > scene.improvements[static_cast<std::size_t>(best)])) {
                    best = k;
                }
            }
            if (best >= 0) scene.evaluator->apply(*scene.state, scene.candidates, best);
        }
    }
    progress.clear();
    std::printf("%s: %d agents, %s candidates, %d training and %d validation scenes (%zu validation states), %.1f s\n",
                map_name.c_str(), o.agents,
                ori ? "ori (random-walk/intersection, sizes 5-16)" : (o.base + "/" + std::to_string(o.size)).c_str(),
                o.scenes, o.validation_scenes, validation.size(), clock.now_seconds() - began);
    std::fflush(stdout);

    // Online training: measure, retrain on everything so far, advance by the model's choice.
    RankingSvmTrainer trainer(kNeighborhoodFeatureCount);
    std::vector<double> best_weights(kWidth, 0.0);
    double best_rank = std::numeric_limits<double>::infinity();
    double last_rank = 0.0;
    int best_iteration = 0;
    long long queries = 0;
    for (int it = 1; it <= o.iterations; ++it) {
        char best_text_buffer[80] = "";
        if (best_iteration > 0) {
            std::snprintf(best_text_buffer, sizeof best_text_buffer, ", validation rank %.2f (best %.2f at %d)", last_rank,
                          best_rank, best_iteration);
        }
        const std::string best_text = best_text_buffer;
        for (int i = 0; i < o.scenes; ++i) {
            show("iteration " + std::to_string(it) + "/" + std::to_string(o.iterations) + ", scene " + std::to_string(i + 1) +
                 "/" + std::to_string(o.scenes) + best_text + ", " + duration_text(clock.now_seconds() - began));
            Scene& scene = *scenes[static_cast<std::size_t>(i)];
            measure(scene);
            if (scene.candidates.size() < 2) continue;
            trainer.add_query(scene.rows, scene.grades);
            ++queries;
        }
        show("iteration " + std::to_string(it) + "/" + std::to_string(o.iterations) + ", training the SVM" + best_text);
        const std::vector<double> weights = trainer.train(o.c, kTrainerEpsilon);
        std::int64_t delay = 0;
        for (int i = 0; i < o.scenes; ++i) {
            Scene& scene = *scenes[static_cast<std::size_t>(i)];
            if (scene.candidates.size() >= 2) {
                const int chosen = predicted_best(scene, weights);
                if (scene.evaluator->improving(chosen)) scene.evaluator->apply(*scene.state, scene.candidates, chosen);
            }
            delay += scene.state->delay();
        }
        const double rank = average_rank(validation, weights);
        last_rank = rank;
        if (rank < best_rank) {
            best_rank = rank;
            best_weights = weights;
            best_iteration = it;
        }
        const double elapsed = clock.now_seconds() - began;
        const double mean_delay = static_cast<double>(delay) / o.scenes;
        progress.clear();
        std::printf("iteration %3d/%d: validation rank %.3f (best %.3f at %d), %lld queries, %lld pairs, mean training "
                    "delay %.1f, %s\n",
                    it, o.iterations, rank, best_rank, best_iteration, queries, trainer.pairs(), mean_delay,
                    duration_text(elapsed).c_str());
        std::fflush(stdout);
        if (log != nullptr) {
            std::fprintf(log, "%d,%.3f,%lld,%lld,%.6f,%d,%.6f,%.2f\n", it, elapsed, queries, trainer.pairs(), rank,
                         best_iteration, best_rank, mean_delay);
            std::fflush(log);
        }
    }
    progress.finish();
    if (log != nullptr) std::fclose(log);

    SvmModel model;
    model.setting = ori ? SvmSetting::kOri : SvmSetting::kUnified;
    model.weights = best_weights;
    SvmTraining& t = model.training;
    t.map = MapIdentity::of(grid.value(), map_name);
    t.agents = o.agents;
    t.source = source;
    t.runs = o.runs;
    t.scenes = o.scenes;
    t.validation_scenes = o.validation_scenes;
    t.iterations = o.iterations;
    t.best_iteration = std::max(best_iteration, 1);
    t.validation_rank = std::isfinite(best_rank) ? best_rank : 0.0;
    t.c = o.c;
    t.seed = o.seed;
    t.seconds = clock.now_seconds() - began;
    t.cpu_seconds = cpu_clock.now_seconds() - cpu_began;
    t.command = o.command;
    if (Status s = write_text_file(o.out_path, write_svm_model(model)); !s.is_ok()) return fail_input(s.message());
    std::printf("wrote %s: validation rank %.3f (iteration %d of %d), %s (%.0f CPU seconds)\n", o.out_path.c_str(),
                t.validation_rank, t.best_iteration, o.iterations, duration_text(t.seconds).c_str(), t.cpu_seconds);
    return kExitOk;
}

}  // namespace lnslab::native
