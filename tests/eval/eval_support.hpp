#pragma once
// Helpers for the tests of lnslab eval and lnslab report: temporary run folders, plans over the
// bundled instances, running the real `lnslab` binary, reading the database.

#include <map>
#include <string>
#include <vector>

#include "eval/plan.hpp"
#include "eval/result_db.hpp"
#include "test_support.hpp"

namespace lnslab::testing {

/// A fresh folder under the system's temporary folder, removed on destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::string& path() const { return path_; }
    /// `name` inside the folder.
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

/// The `lnslab` binary of this build.
std::string lnslab_binary();

/// The project's bundled instances (maps/).
std::string bundled_maps();

/// True in the sanitizer build, whose binaries cannot run under an address-space cap.
bool sanitized_build();

/// Writes `text` to `path` (the test fails on error).
void write_file(const std::string& path, const std::string& text);

/// A plan over the bundled lnslab-random-32-32-15 map: `body` is spliced into the JSON object
/// after "maps" (e.g. "\"methods\": [...], \"time_limits\": [5]"); no memory cap in the
/// sanitizer build.
std::string bundled_plan(const std::string& body, int agents = 100);

/// Parses `text` as a plan file at `dir`/plan.json with run folder `dir`/run.
Result<native::Plan> parse_test_plan(const std::string& text, const std::string& dir);

/// Runs `lnslab` with `args` to completion; returns its exit code (stdout and stderr go to
/// `log`, when given).
int run_lnslab(const std::vector<std::string>& args, const std::string& log = "/dev/null");

/// Rows of the database at `path`, by key.
std::map<std::string, native::CellRow> rows_by_key(const std::string& path);

}  // namespace lnslab::testing
