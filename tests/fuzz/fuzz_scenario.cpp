// libFuzzer target: the scenario parser and agent selection never crash on any text.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lnslab/io/map_format.hpp"
#include "lnslab/io/scenario_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const lnslab::Result<std::vector<lnslab::ScenarioEntry>> entries = lnslab::parse_scenario(text);
    if (entries.is_ok() && !entries.value().empty()) {
        const lnslab::Grid grid = lnslab::parse_map("type octile\nheight 4\nwidth 4\nmap\n....\n.@..\n....\n..@.\n").value();
        const int count = static_cast<int>(entries.value().size() % 8) + 1;
        (void)lnslab::select_agents(entries.value(), grid, count);
    }
    return 0;
}
