#include "eval_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include "eval/child_process.hpp"

namespace lnslab::testing {

namespace fs = std::filesystem;

TempDir::TempDir() {
    std::string pattern = (fs::temp_directory_path() / "lnslab-eval-test-XXXXXX").string();
    path_ = mkdtemp(pattern.data()) != nullptr ? pattern : std::string();
}

TempDir::~TempDir() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
}

std::string lnslab_binary() { return LNSLAB_CLI; }

std::string bundled_maps() { return LNSLAB_BUNDLED_MAPS; }

bool sanitized_build() {
#ifdef LNSLAB_SANITIZED
    return true;
#else
    return false;
#endif
}

void write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    ASSERT_TRUE(out.good()) << path;
}

std::string bundled_plan(const std::string& body, int agents) {
    return "{\"maps_root\": \"" + bundled_maps() +
           "\", \"maps\": {\"lnslab-random-32-32-15\": {\"scen\": \"{map}-{scenario}.scen\", \"agents\": [" + std::to_string(agents) +
           "]}}, " + (sanitized_build() ? "\"memory_mib\": 0, " : "") + body + "}";
}

Result<native::Plan> parse_test_plan(const std::string& text, const std::string& dir) {
    native::PlanContext context;
    context.plan_file = dir + "/plan.json";
    context.default_maps = bundled_maps();
    context.working_dir = dir;
    Result<native::Plan> plan = native::parse_plan(text, context);
    if (plan.is_ok()) plan.value().run_dir = dir + "/run";
    return plan;
}

int run_lnslab(const std::vector<std::string>& args, const std::string& log) {
    std::vector<std::string> argv = {lnslab_binary()};
    argv.insert(argv.end(), args.begin(), args.end());
    Result<pid_t> pid = native::spawn_child(argv, log, 0);
    if (!pid.is_ok()) return -1;
    const native::ChildExit exit = native::wait_child(pid.value());
    return exit.signaled ? 128 + exit.code : exit.code;
}

std::map<std::string, native::CellRow> rows_by_key(const std::string& path) {
    std::map<std::string, native::CellRow> out;
    Result<native::ResultDb> db = native::ResultDb::open(path, true);
    if (!db.is_ok()) return out;
    Result<std::vector<native::CellRow>> rows = db.value().rows(true);
    if (!rows.is_ok()) return out;
    for (native::CellRow& r : rows.value()) out[r.cell.key] = std::move(r);
    return out;
}

}  // namespace lnslab::testing
