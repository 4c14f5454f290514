#pragma once
// The body of `lnslab train nns`, in the LibTorch plugin (torch_plugin.hpp).

#include "nns_train_command.hpp"

namespace lnslab::native {

/// Trains as `options` say (nns_train_command.hpp); returns the process exit code. LibTorch's
/// errors are reported as usage errors; running out of memory is left to main().
int run_train_nns_with_torch(const TrainNnsOptions& options);

}  // namespace lnslab::native
