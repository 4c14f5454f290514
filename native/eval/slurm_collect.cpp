#include "slurm_collect.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "command_output.hpp"
#include "slurm_submit.hpp"
#include "slurm_task.hpp"

namespace lnslab::native {
namespace {

namespace fs = std::filesystem;

// Complete lines of `path` (a line still being written has no newline yet).
std::vector<std::string> complete_lines(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    std::vector<std::string> lines;
    std::size_t at = 0;
    for (std::size_t nl = text.find('\n'); nl != std::string::npos; nl = text.find('\n', at)) {
        lines.push_back(text.substr(at, nl - at));
        at = nl + 1;
    }
    return lines;
}

std::vector<std::string> result_files(const Plan& plan) {
    std::vector<std::string> files;
    const fs::path slurm = fs::path(plan.run_dir) / "slurm";
    std::error_code ec;
    if (!fs::is_directory(slurm, ec)) return files;
    for (const auto& entry : fs::recursive_directory_iterator(slurm, ec)) {
        if (entry.is_regular_file() && entry.path().extension() == ".jsonl") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string counts_text(const std::map<std::string, int>& counts) {
    std::string text;
    for (const auto& [name, n] : counts) text += (text.empty() ? "" : ", ") + std::to_string(n) + " " + name;
    return text.empty() ? "none" : text;
}

}  // namespace

Result<CollectSummary> collect_slurm(const Plan& plan, ResultDb& db) {
    CollectSummary summary;
    Result<std::vector<CellRow>> rows = db.rows();
    if (!rows.is_ok()) return rows.status();
    std::set<std::string> keys;
    for (const CellRow& r : rows.value()) keys.insert(r.cell.key);
    for (const std::string& file : result_files(plan)) {
        ++summary.files;
        const std::string name = fs::relative(file, plan.run_dir).string();
        Status s = db.transaction([&]() -> Status {
            Result<long long> done = db.collected_lines(name);
            if (!done.is_ok()) return done.status();
            const std::vector<std::string> lines = complete_lines(file);
            for (std::size_t i = static_cast<std::size_t>(done.value()); i < lines.size(); ++i) {
                Result<std::pair<std::string, AttemptOutcome>> line = parse_outcome_line(lines[i]);
                if (!line.is_ok()) return Status::error(file + " line " + std::to_string(i + 1) + ": " + line.message());
                ++summary.lines;
                if (!keys.count(line.value().first)) {
                    ++summary.unknown;
                    continue;
                }
                const AttemptOutcome& o = line.value().second;
                Status st = o.status == CellStatus::kNoInitial ? db.set_status(line.value().first, o.status, o.message)
                                                               : db.add_attempt(line.value().first, o);
                if (!st.is_ok()) return st;
            }
            return db.set_collected_lines(name, static_cast<long long>(lines.size()));
        });
        if (!s.is_ok()) return s;
    }
    return summary;
}

std::string slurm_status_text(const Plan& plan, const std::vector<Cell>& cells, const std::vector<CellRow>& rows) {
    std::ostringstream out;
    const auto jobs = slurm_jobs(plan);
    if (jobs.empty()) {
        out << "no Slurm submissions in " << plan.run_dir << "\n";
    } else {
        std::string ids;
        for (const auto& job : jobs) ids += (ids.empty() ? "" : ",") + job[1];
        const CommandOutput queue = capture_command({"squeue", "-h", "-r", "-o", "%F %T", "-j", ids});
        std::map<std::string, std::map<std::string, int>> queued;
        if (queue.exit_code == 0) {
            std::istringstream lines(queue.output);
            for (std::string id, state; lines >> id >> state;) ++queued[id][state];
        }
        const CommandOutput accounting = capture_command({"sacct", "-n", "-P", "-X", "-o", "JobID,State", "-j", ids});
        const bool have_accounting = accounting.exit_code == 0;
        std::map<std::string, std::map<std::string, int>> accounted;
        if (have_accounting) {
            std::istringstream lines(accounting.output);
            for (std::string line; std::getline(lines, line);) {
                const std::size_t bar = line.find('|');
                if (bar == std::string::npos) continue;
                const std::string id = line.substr(0, line.find('_'));
                ++accounted[id][line.substr(bar + 1, line.find(' ', bar) - bar - 1)];
            }
        }
        for (const auto& job : jobs) {
            const std::string& id = job[1];
            int lines = 0;
            for (const std::string& file : result_files(plan)) {
                if (fs::path(file).parent_path() == fs::path(job[2]) && fs::path(file).filename().string().rfind(job[0] + "-", 0) == 0) {
                    lines += static_cast<int>(complete_lines(file).size());
                }
            }
            out << "job " << id << " (" << job[0] << ", " << (job.size() > 3 ? job[3] : "?") << " tasks): ";
            if (queue.exit_code != 0 && queue.output.find("Invalid job id") == std::string::npos) {
                out << "squeue failed (" << queue.output.substr(0, queue.output.find('\n')) << ")";
            } else {
                out << "queue: " << counts_text(queued[id]);
            }
            if (have_accounting) out << "; sacct: " << counts_text(accounted[id]);
            out << "; " << lines << "/" << (job.size() > 4 ? job[4] : "?") << " results written\n";
        }
        if (!have_accounting) {
            out << "sacct is unavailable here (" << accounting.output.substr(0, accounting.output.find('\n'))
                << "): finished tasks are known only by their result files\n";
        }
    }
    std::set<std::string> keys;
    for (const Cell& c : cells) keys.insert(c.key);
    std::map<std::string, int> counts;
    for (const CellRow& r : rows) {
        if (keys.count(r.cell.key)) ++counts[std::string(status_name(r.status))];
    }
    out << "database (collected so far): " << counts_text(counts) << " of " << cells.size() << " runs\n";
    return out.str();
}

}  // namespace lnslab::native
