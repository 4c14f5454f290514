#include "lnslab/io/scenario_format.hpp"

#include <cstdio>
#include <unordered_map>

#include "io/text_lines.hpp"

namespace lnslab {
namespace {

Status line_error(int line, const std::string& what) {
    return Status::error("scenario line " + std::to_string(line) + ": " + what);
}

std::string cell_text(int x, int y) { return "(x=" + std::to_string(x) + ", y=" + std::to_string(y) + ")"; }

// Checks one endpoint (start or goal) of a scenario entry against the map.
Status check_endpoint(const ScenarioEntry& e, const Grid& grid, const char* what, int x, int y) {
    if (!grid.contains(y, x)) {
        return line_error(e.line, std::string(what) + " " + cell_text(x, y) + " is outside the " +
                                      std::to_string(grid.width()) + "x" + std::to_string(grid.height()) + " map");
    }
    if (!grid.passable(grid.vertex(y, x))) {
        return line_error(e.line, std::string(what) + " " + cell_text(x, y) + " is on a blocked cell");
    }
    return Status::ok();
}

}  // namespace

Result<std::vector<ScenarioEntry>> parse_scenario(std::string_view text) {
    std::vector<ScenarioEntry> entries;
    bool first_content = true;
    for (const text::Line& line : text::split_lines(text)) {
        const std::vector<std::string_view> fields = text::split_fields(line.content);
        if (fields.empty()) continue;
        if (first_content && fields[0] == "version") {
            first_content = false;
            continue;
        }
        first_content = false;
        if (fields.size() != 9) {
            return line_error(line.number, "expected 9 columns (bucket, map, width, height, start x, start y, "
                                           "goal x, goal y, optimal length), found " + std::to_string(fields.size()));
        }
        ScenarioEntry e;
        e.line = line.number;
        e.map_name = std::string(fields[1]);
        static constexpr const char* kNames[9] = {"bucket", "map", "map width", "map height", "start x",
                                                  "start y", "goal x", "goal y", "optimal length"};
        int* const ints[9] = {&e.bucket, nullptr, &e.map_width, &e.map_height, &e.start_x,
                              &e.start_y, &e.goal_x, &e.goal_y, nullptr};
        for (int k = 0; k < 8; ++k) {
            if (ints[k] != nullptr && !text::parse_int(fields[static_cast<std::size_t>(k)], *ints[k])) {
                return line_error(line.number, std::string(kNames[k]) + " is not an integer: '" +
                                                   text::printable_excerpt(fields[static_cast<std::size_t>(k)]) + "'");
            }
        }
        if (!text::parse_real(fields[8], e.optimal_length)) {
            return line_error(line.number, "optimal length is not a number: '" + text::printable_excerpt(fields[8]) + "'");
        }
        entries.push_back(std::move(e));
    }
    return entries;
}

Result<std::vector<Agent>> select_agents(const std::vector<ScenarioEntry>& entries, const Grid& grid, int count) {
    if (count < 1) return Status::error("the number of agents must be at least 1, got " + std::to_string(count));
    if (static_cast<std::size_t>(count) > entries.size()) {
        return Status::error("the scenario has " + std::to_string(entries.size()) + " agents, " +
                             std::to_string(count) + " requested");
    }
    std::vector<Agent> agents;
    agents.reserve(static_cast<std::size_t>(count));
    std::unordered_map<int, int> start_owner;  // vertex -> scenario line
    std::unordered_map<int, int> goal_owner;
    for (int i = 0; i < count; ++i) {
        const ScenarioEntry& e = entries[static_cast<std::size_t>(i)];
        if (e.map_width != grid.width() || e.map_height != grid.height()) {
            return line_error(e.line, "map size " + std::to_string(e.map_width) + "x" + std::to_string(e.map_height) +
                                          " does not match the map's " + std::to_string(grid.width()) + "x" +
                                          std::to_string(grid.height()));
        }
        if (Status s = check_endpoint(e, grid, "start", e.start_x, e.start_y); !s.is_ok()) return s;
        if (Status s = check_endpoint(e, grid, "goal", e.goal_x, e.goal_y); !s.is_ok()) return s;
        const int start = grid.vertex(e.start_y, e.start_x);
        const int goal = grid.vertex(e.goal_y, e.goal_x);
        if (auto [it, fresh] = start_owner.emplace(start, e.line); !fresh) {
            return line_error(e.line, "start " + cell_text(e.start_x, e.start_y) + " is also the start on line " +
                                          std::to_string(it->second));
        }
        if (auto [it, fresh] = goal_owner.emplace(goal, e.line); !fresh) {
            return line_error(e.line, "goal " + cell_text(e.goal_x, e.goal_y) + " is also the goal on line " +
                                          std::to_string(it->second));
        }
        agents.push_back({start, goal, e.line});
    }
    return agents;
}

std::string write_scenario(const std::vector<ScenarioEntry>& entries) {
    std::string out = "version 1\n";
    char length[32];
    for (const ScenarioEntry& e : entries) {
        std::snprintf(length, sizeof length, "%.8f", e.optimal_length);
        out += std::to_string(e.bucket) + '\t' + e.map_name + '\t' + std::to_string(e.map_width) + '\t' +
               std::to_string(e.map_height) + '\t' + std::to_string(e.start_x) + '\t' + std::to_string(e.start_y) +
               '\t' + std::to_string(e.goal_x) + '\t' + std::to_string(e.goal_y) + '\t' + length + '\n';
    }
    return out;
}

}  // namespace lnslab
