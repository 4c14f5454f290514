#include "slurm_submit.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "command_output.hpp"
#include "file_io.hpp"
#include "local_runner.hpp"
#include "slurm_task.hpp"

namespace lnslab::native {
namespace {

namespace fs = std::filesystem;

// Memory for the task itself (lnslab eval) on top of the cap of its solve runs.
constexpr std::int64_t kTaskMemoryMarginMib = 512;
// A task's time: its cells' estimates with half again as slack, plus this.
constexpr double kTaskSlackS = 300.0;
constexpr double kTargetTaskS = 600.0;
// Slurm's default MaxArraySize allows indices 0-1000.
constexpr int kMaxTasks = 1000;

std::string quoted(const std::string& s) { return command_line_text({s}); }

int task_minutes(const std::vector<Cell>& cells, const std::vector<std::vector<std::pair<std::string, std::string>>>& chunks) {
    double longest = 0.0;
    std::size_t at = 0;
    for (const auto& chunk : chunks) {
        double seconds = 0.0;
        for (std::size_t i = 0; i < chunk.size(); ++i) seconds += cells[at + i].estimate_s;
        at += chunk.size();
        longest = std::max(longest, seconds);
    }
    return static_cast<int>(std::ceil((1.5 * longest + kTaskSlackS) / 60.0));
}

std::string jobs_file(const Plan& plan) { return (fs::path(plan.run_dir) / "slurm" / "jobs.tsv").string(); }

// Job ids among `ids` that squeue still lists (queued or running).
Result<std::vector<std::string>> active_jobs(const std::vector<std::string>& ids) {
    if (ids.empty()) return std::vector<std::string>();
    std::string list;
    for (const std::string& id : ids) list += (list.empty() ? "" : ",") + id;
    const CommandOutput out = capture_command({"squeue", "-h", "-o", "%F", "-j", list});
    // squeue fails for ids it no longer knows at all: none of them is active.
    if (out.exit_code != 0) {
        if (out.output.find("Invalid job id") != std::string::npos) return std::vector<std::string>();
        return Status::error("squeue failed: " + out.output);
    }
    std::vector<std::string> active;
    std::istringstream lines(out.output);
    for (std::string line; std::getline(lines, line);) {
        if (!line.empty() && std::find(active.begin(), active.end(), line) == active.end()) active.push_back(line);
    }
    return active;
}

}  // namespace

std::vector<std::vector<std::string>> slurm_jobs(const Plan& plan) {
    std::vector<std::vector<std::string>> jobs;
    std::ifstream in(jobs_file(plan));
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> fields;
        std::istringstream parts(line);
        for (std::string f; std::getline(parts, f, '\t');) fields.push_back(f);
        if (fields.size() >= 3) jobs.push_back(fields);
    }
    return jobs;
}

std::vector<std::vector<std::pair<std::string, std::string>>> chunk_cells(const std::vector<Cell>& cells, int chunk) {
    if (chunk <= 0) {
        double total = 0.0;
        for (const Cell& c : cells) total += c.estimate_s;
        const double mean = cells.empty() ? 1.0 : std::max(1.0, total / static_cast<double>(cells.size()));
        chunk = std::max(1, static_cast<int>(kTargetTaskS / mean));
        chunk = std::max(chunk, static_cast<int>((cells.size() + kMaxTasks - 1) / kMaxTasks));
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> chunks;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i % static_cast<std::size_t>(chunk) == 0) chunks.emplace_back();
        chunks.back().emplace_back(cells[i].key, cells[i].settings);
    }
    return chunks;
}

std::string sbatch_script(const Plan& plan, const SlurmArray& array, const SlurmSubmitOptions& options) {
    const std::int64_t mem = (plan.memory_cap_mib > 0 ? plan.memory_cap_mib : 2048) + kTaskMemoryMarginMib;
    const fs::path folder = fs::path(array.task_list).parent_path();
    std::vector<std::string> command = {options.lnslab, "eval", plan.file, "--run-dir", plan.run_dir, "--task-list", array.task_list};
    command.insert(command.end(), options.eval_args.begin(), options.eval_args.end());
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << "# lnslab eval, plan " << plan.name << ": " << array.cells << " " << (array.kind == "initial" ? "initial states" : "LNS cells")
      << " in " << array.tasks << " tasks. Results: " << folder.string() << "/" << array.kind << "-<task>.jsonl;\n"
      << "# merge them with: lnslab eval " << quoted(plan.file) << " --run-dir " << quoted(plan.run_dir) << " --collect\n"
      << "#SBATCH --job-name=lnslab-" << plan.name << "-" << array.kind << "\n"
      << "#SBATCH --array=0-" << array.tasks - 1 << "\n"
      << "#SBATCH --ntasks=1\n"
      << "#SBATCH --cpus-per-task=1\n"
      << "#SBATCH --mem=" << mem << "M\n"
      << "#SBATCH --time=" << array.minutes << "\n"
      << "#SBATCH --output=" << (folder / (array.kind + "-%a.out")).string() << "\n"
      << "exec " << command_line_text(command) << " --task \"$SLURM_ARRAY_TASK_ID\"\n";
    return s.str();
}

Result<std::vector<SlurmArray>> submit_slurm(const Plan& plan, const std::vector<Cell>& cells, ResultDb& db,
                                             const SlurmSubmitOptions& options) {
    if (options.submit) {
        std::vector<std::string> ids;
        for (const auto& job : slurm_jobs(plan)) ids.push_back(job[1]);
        Result<std::vector<std::string>> active = active_jobs(ids);
        if (!active.is_ok()) return active.status();
        if (!active.value().empty()) {
            return Status::error("job " + active.value().front() +
                                 " of an earlier submission is still queued or running: wait for it (--status) or scancel it");
        }
    }
    Result<std::vector<CellRow>> rows = db.rows();
    if (!rows.is_ok()) return rows.status();
    const std::vector<Cell> initial = runnable_cells(plan, cells, rows.value(), CellKind::kInitial, nullptr);
    // LNS cells whose initial state is done or is about to be run.
    std::vector<CellRow> assumed = rows.value();
    for (CellRow& r : assumed) {
        if (std::any_of(initial.begin(), initial.end(), [&r](const Cell& c) { return c.key == r.cell.key; })) r.status = CellStatus::kDone;
    }
    const std::vector<Cell> lns = runnable_cells(plan, cells, assumed, CellKind::kLns, nullptr);
    if (initial.empty() && lns.empty()) return std::vector<SlurmArray>();

    const fs::path slurm_dir = fs::path(plan.run_dir) / "slurm";
    int n = 1;
    while (fs::exists(slurm_dir / std::to_string(n))) ++n;
    const fs::path folder = slurm_dir / std::to_string(n);
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) return Status::error("cannot create '" + folder.string() + "': " + ec.message());

    std::vector<SlurmArray> arrays;
    for (const auto& [kind, list] : {std::make_pair(std::string("initial"), &initial), std::make_pair(std::string("lns"), &lns)}) {
        if (list->empty()) continue;
        SlurmArray a;
        a.kind = kind;
        TaskList tasks;
        tasks.chunks = chunk_cells(*list, options.chunk);
        if (tasks.chunks.size() > static_cast<std::size_t>(kMaxTasks) + 1) {
            return Status::error(std::to_string(tasks.chunks.size()) + " tasks exceed Slurm's usual MaxArraySize of 1001: give a larger --chunk");
        }
        a.tasks = static_cast<int>(tasks.chunks.size());
        a.cells = static_cast<int>(list->size());
        a.minutes = task_minutes(*list, tasks.chunks);
        a.task_list = (folder / (kind + ".tasks")).string();
        a.script = (folder / (kind + ".sbatch")).string();
        if (Status s = write_text_file(a.task_list, task_list_text(tasks)); !s.is_ok()) return s;
        if (Status s = write_text_file(a.script, sbatch_script(plan, a, options)); !s.is_ok()) return s;
        fs::permissions(a.script, fs::perms::owner_exec, fs::perm_options::add, ec);
        arrays.push_back(a);
    }
    if (!options.submit) return arrays;

    for (std::size_t i = 0; i < arrays.size(); ++i) {
        SlurmArray& a = arrays[i];
        std::vector<std::string> argv = {"sbatch", "--parsable"};
        argv.insert(argv.end(), options.sbatch_args.begin(), options.sbatch_args.end());
        if (i > 0 && !arrays[0].job_id.empty()) argv.push_back("--dependency=afterany:" + arrays[0].job_id);
        argv.push_back(a.script);
        const CommandOutput out = capture_command(argv);
        std::string id = out.output.substr(0, out.output.find_first_of(";\n"));
        if (out.exit_code != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
            return Status::error("sbatch failed for " + a.script + ": " + out.output);
        }
        a.job_id = id;
        std::ofstream jobs(jobs_file(plan), std::ios::app);
        jobs << a.kind << '\t' << a.job_id << '\t' << folder.string() << '\t' << a.tasks << '\t' << a.cells << '\n';
        if (!jobs) return Status::error("cannot write '" + jobs_file(plan) + "'");
    }
    return arrays;
}

}  // namespace lnslab::native
