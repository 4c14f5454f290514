#include "nns_train_command.hpp"

#include <CLI/CLI.hpp>

#include "option_checks.hpp"
#include "torch_plugin.hpp"

namespace lnslab::native {

CLI::App& add_train_nns_command(CLI::App& train, TrainNnsOptions& o) {
    CLI::App& nns = *train.add_subcommand(
        "nns", "Train a Neural-LNS network (LibTorch) on data from lnslab collect; writes a JSON sidecar and its weights");
    nns.add_option("--data", o.data_paths, "Dataset file from lnslab collect (repeatable: the files' scenes in order)")
        ->required();
    nns.add_option("--validation-scenes", o.validation_scenes,
                   "Validate on the last V scenes of the --data files (default 1; none with --validation)")
        ->check(CLI::NonNegativeNumber);
    nns.add_option("--validation", o.validation_paths, "Validate on these dataset files instead (repeatable)");
    nns.add_option("--out", o.out_path,
                   "Sidecar to write (JSON); the weights go beside it as <name>.pt, the checkpoint as <name>.ckpt")
        ->required();
    nns.add_option("--widths", o.trainer.widths, "Channels of the input embedding, then of each convolution stage")
        ->delimiter(',')
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    nns.add_option("--steps", o.steps, "Optimiser steps in all (a resumed run goes on up to this)")->check(positive())->capture_default_str();
    nns.add_option("--batch", o.trainer.batch, "States per step")->check(positive())->capture_default_str();
    nns.add_option("--lr", o.trainer.learning_rate, "Adam's learning rate (constant)")->check(positive())->capture_default_str();
    nns.add_option("--seed", o.trainer.seed,
                   "Seed of the initial weights, the sample order and dropout (at most 2^53: the model records it as a JSON number)")
        ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1} << 53))
        ->capture_default_str();
    nns.add_option("--threads", o.threads, "LibTorch threads")->check(positive())->capture_default_str();
    nns.add_option("--validate-every", o.validate_every,
                   "Measure the validation rank, keep the best weights and write the checkpoint every N steps")
        ->check(positive())
        ->capture_default_str();
    nns.add_flag("--resume", o.resume, "Continue from the checkpoint beside --out (step, optimiser state, best so far)");
    return nns;
}

int run_train_nns(const TrainNnsOptions& options) {
    const Result<const TorchPlugin*> plugin = torch_plugin();
    if (!plugin.is_ok()) return fail_train_nns("train nns needs LibTorch: " + plugin.message());
    return plugin.value()->train_nns(options);
}

}  // namespace lnslab::native
