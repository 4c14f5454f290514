// libFuzzer target: the paths parser never crashes, and what it accepts it writes back the same.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "lnslab/io/map_format.hpp"
#include "lnslab/io/paths_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const lnslab::Grid grid = lnslab::parse_map("type octile\nheight 4\nwidth 5\nmap\n.....\n.@...\n.....\n..@..\n").value();
    const lnslab::Result<lnslab::Solution> paths = lnslab::parse_paths(text, grid);
    if (paths.is_ok()) {
        const lnslab::Result<lnslab::Solution> again = lnslab::parse_paths(lnslab::write_paths(grid, paths.value()), grid);
        if (!again.is_ok() || again.value() != paths.value()) std::abort();
    }
    return 0;
}
