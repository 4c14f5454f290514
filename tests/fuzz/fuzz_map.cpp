// libFuzzer target: the MovingAI map parser never crashes and every grid it accepts round-trips.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "lnslab/io/map_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const lnslab::Result<lnslab::Grid> grid = lnslab::parse_map(text);
    if (grid.is_ok()) {
        const lnslab::Result<lnslab::Grid> again = lnslab::parse_map(lnslab::write_map(grid.value()));
        if (!again.is_ok() || again.value().passability() != grid.value().passability()) std::abort();
    }
    return 0;
}
