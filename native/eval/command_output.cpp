#include "command_output.hpp"

#include <cstdio>
#include <sys/wait.h>

#include "cells.hpp"

namespace lnslab::native {

CommandOutput capture_command(const std::vector<std::string>& argv) {
    CommandOutput out;
    const std::string line = command_line_text(argv) + " 2>&1";
    FILE* pipe = popen(line.c_str(), "r");
    if (pipe == nullptr) return out;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.output.append(buffer, n);
    const int status = pclose(pipe);
    if (status != -1 && WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
    return out;
}

}  // namespace lnslab::native
