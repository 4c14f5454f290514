#pragma once
// Runs a command (sbatch, squeue, sacct, python3) and captures what it prints.

#include <string>
#include <vector>

namespace lnslab::native {

/// What a command printed and how it exited.
struct CommandOutput {
    int exit_code = -1;     ///< -1: it could not be run or was killed
    std::string output;     ///< stdout and stderr together
};

/// Runs `argv` (looked up on PATH) and waits for it.
CommandOutput capture_command(const std::vector<std::string>& argv);

}  // namespace lnslab::native
