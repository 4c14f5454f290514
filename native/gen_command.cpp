#include "gen_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "exit_codes.hpp"
#include "file_io.hpp"
#include "option_checks.hpp"
#include "lnslab/io/map_format.hpp"
#include "lnslab/io/scenario_format.hpp"

namespace lnslab::native {

CLI::App& add_gen_command(CLI::App& app, GenMapOptions& m, GenScenarioOptions& s) {
    CLI::App& gen = *app.add_subcommand("gen", "Generate maps and scenarios");
    gen.require_subcommand(1);

    CLI::App& map = *gen.add_subcommand("map", "Generate a MovingAI map");
    map.add_option("--type", m.kind, "Map kind")->check(CLI::IsMember({"empty", "random", "warehouse"}))->capture_default_str();
    map.add_option("--width", m.width, "Columns (empty, random)")->capture_default_str();
    map.add_option("--height", m.height, "Rows (empty, random)")->capture_default_str();
    map.add_option("--obstacles", m.obstacle_percent, "Percentage of blocked cells (random)")->capture_default_str();
    map.add_option("--shelf-length", m.warehouse.shelf_length, "Cells per shelf block along a row (warehouse)")->capture_default_str();
    map.add_option("--shelf-depth", m.warehouse.shelf_depth, "Cells per shelf block across a row (warehouse)")->capture_default_str();
    map.add_option("--shelf-columns", m.warehouse.shelf_columns, "Shelf blocks per row (warehouse)")->capture_default_str();
    map.add_option("--shelf-rows", m.warehouse.shelf_rows, "Rows of shelf blocks (warehouse)")->capture_default_str();
    map.add_option("--aisle", m.warehouse.aisle, "Aisle width (warehouse)")->capture_default_str();
    map.add_option("--margin", m.warehouse.margin, "Open columns left and right (warehouse)")->capture_default_str();
    map.add_option("--seed", m.seed, "Random seed (random)")->capture_default_str();
    map.add_option("--out", m.out_path, "Output .map file")->required();

    CLI::App& scen = *gen.add_subcommand("scen", "Generate a MovingAI scenario for a map");
    scen.add_option("--map", s.map_path, "MovingAI .map file")->required();
    scen.add_option("--agents", s.agents, "Number of start/goal pairs")->required()->check(positive());
    scen.add_option("--seed", s.seed, "Random seed")->capture_default_str();
    scen.add_option("--out", s.out_path, "Output .scen file")->required();
    return gen;
}

int run_gen_map(const GenMapOptions& m) {
    current_activity() = "generating the map";
    Rng rng(m.seed);
    Result<Grid> grid = m.kind == "empty"  ? generate_empty_map(m.width, m.height)
                        : m.kind == "random" ? generate_random_map(m.width, m.height, m.obstacle_percent, rng)
                                             : generate_warehouse_map(m.warehouse);
    if (!grid.is_ok()) return fail_input(grid.message());
    if (Status st = write_text_file(m.out_path, write_map(grid.value())); !st.is_ok()) return fail_input(st.message());
    std::printf("wrote %s (%s, %dx%d, %d free cells)\n", m.out_path.c_str(), m.kind.c_str(), grid.value().width(),
                grid.value().height(), grid.value().free_cell_count());
    return kExitOk;
}

int run_gen_scenario(const GenScenarioOptions& s) {
    current_activity() = "generating the scenario";
    Result<std::string> text = read_text_file(s.map_path);
    if (!text.is_ok()) return fail_input(text.message());
    Result<Grid> grid = parse_map(text.value());
    if (!grid.is_ok()) return fail_input(s.map_path + ": " + grid.message());
    Rng rng(s.seed);
    const std::string map_name = std::filesystem::path(s.map_path).filename().string();
    Result<std::vector<ScenarioEntry>> entries = generate_scenario(grid.value(), map_name, s.agents, rng);
    if (!entries.is_ok()) return fail_input(entries.message());
    if (Status st = write_text_file(s.out_path, write_scenario(entries.value())); !st.is_ok()) return fail_input(st.message());
    std::printf("wrote %s (%d agents on %s)\n", s.out_path.c_str(), s.agents, map_name.c_str());
    return kExitOk;
}

}  // namespace lnslab::native
