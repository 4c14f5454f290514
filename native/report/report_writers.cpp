#include "report_writers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "eval/number_text.hpp"
#include "file_io.hpp"

namespace lnslab::native {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// One decimal as in the paper; small values (AUC of short runs) with three significant digits.
std::string num(double x) {
    char text[48];
    if (x != 0.0 && std::fabs(x) < 1.0) {
        std::snprintf(text, sizeof text, "%.3g", x);
    } else {
        std::snprintf(text, sizeof text, "%.1f", x);
    }
    return text;
}

std::string marked(const std::string& text, int rank) {
    if (rank == 1) return "**" + text + "**";
    if (rank == 2) return "*" + text + "*";
    return text;
}

std::string size_text(const std::optional<int>& size) { return size ? std::to_string(*size) : "own"; }

std::string column_name(const SettingResult& s) { return s.map + "+" + std::to_string(s.agents); }

std::string table_title(const TableSpec& t) {
    return "initial solver " + t.initial + ", " + format_number(t.time_limit_s) + " s" +
           (t.level.empty() ? "" : ", " + t.level + " agent counts");
}

const MethodResult* method_in(const SettingResult& s, const std::string& method) {
    for (const MethodResult& m : s.methods) {
        if (m.best.method == method) return &m;
    }
    return nullptr;
}

std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string out = "\"";
    for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string csv_number(double x) {
    char text[48];
    std::snprintf(text, sizeof text, "%.10g", x);
    return text;
}

// The head of a table with two columns per setting: "| Method | <setting> first | second |...".
void two_column_head(std::ostringstream& md, const Report& r, const TableSpec& t, const char* first, const char* second) {
    md << "| Method |";
    for (const int i : t.settings) md << " " << column_name(r.settings[i]) << " " << first << " | " << second << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < t.settings.size(); ++i) md << "---:|---:|";
    md << "\n";
}

void markdown_tables(std::ostringstream& md, const Report& r, const TableSpec& t) {
    md << "## Final delay and AUC (×10⁴): " << table_title(t) << "\n\n";
    two_column_head(md, r, t, "delay", "AUC");
    for (const std::string& method : t.methods) {
        md << "| " << method << " |";
        for (const int i : t.settings) {
            const MethodResult* m = method_in(r.settings[i], method);
            if (m == nullptr) {
                md << " – | – |";
                continue;
            }
            const std::string dagger = m->fewer_runs ? "†" : "";
            md << " " << marked(num(m->best.delay_mean), m->delay_rank) << dagger << " | " << marked(num(m->best.auc_mean), m->auc_rank)
               << " |";
        }
        md << "\n";
    }
    md << "\nBest neighborhood size M (\"own\": the strategy chooses), and the runs each mean is over:\n\n| Method |";
    for (const int i : t.settings) md << " " << column_name(r.settings[i]) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < t.settings.size(); ++i) md << "---:|";
    md << "\n";
    for (const std::string& method : t.methods) {
        md << "| " << method << " |";
        for (const int i : t.settings) {
            const MethodResult* m = method_in(r.settings[i], method);
            md << " " << (m == nullptr ? "–" : size_text(m->best.size) + " (" + std::to_string(m->best.runs) + ")") << " |";
        }
        md << "\n";
    }
    bool several_sizes = false;
    for (const int i : t.settings) {
        for (const MethodResult& m : r.settings[i].methods) several_sizes |= m.best.size != m.worst.size;
    }
    if (several_sizes) {
        md << "\nFinal delay at the best and the worst neighborhood size:\n\n";
        two_column_head(md, r, t, "best", "worst");
        for (const std::string& method : t.methods) {
            md << "| " << method << " |";
            for (const int i : t.settings) {
                const MethodResult* m = method_in(r.settings[i], method);
                if (m == nullptr) {
                    md << " – | – |";
                    continue;
                }
                md << " " << num(m->best.delay_mean) << " (M=" << size_text(m->best.size) << ") | " << num(m->worst.delay_mean)
                   << " (M=" << size_text(m->worst.size) << ") |";
            }
            md << "\n";
        }
    }
    md << "\n";
}

void markdown_overheads(std::ostringstream& md, const Report& r) {
    md << "## Overheads of learned strategies\n\n";
    bool any = false;
    for (const TableSpec& t : r.tables) {
        std::set<std::string> names;
        for (const int i : t.settings) {
            for (const MethodResult& m : r.settings[i].methods) {
                for (const auto& [name, percent] : m.best.overhead_percent) names.insert(name);
            }
        }
        if (names.empty()) continue;
        any = true;
        md << "Share of core time (%), " << table_title(t) << ":\n\n| Method |";
        for (const int i : t.settings) {
            for (const std::string& name : names) md << " " << column_name(r.settings[i]) << " " << name << " |";
        }
        md << "\n|---|";
        for (std::size_t i = 0; i < t.settings.size() * names.size(); ++i) md << "---:|";
        md << "\n";
        for (const std::string& method : t.methods) {
            bool has = false;
            for (const int i : t.settings) {
                const MethodResult* m = method_in(r.settings[i], method);
                has |= m != nullptr && !m->best.overhead_percent.empty();
            }
            if (!has) continue;
            md << "| " << method << " |";
            for (const int i : t.settings) {
                const MethodResult* m = method_in(r.settings[i], method);
                for (const std::string& name : names) {
                    std::string cell = "–";
                    if (m != nullptr) {
                        if (const auto it = m->best.overhead_percent.find(name); it != m->best.overhead_percent.end()) {
                            cell = num(it->second) + "%";
                        }
                    }
                    md << " " << cell << " |";
                }
            }
            md << "\n";
        }
        md << "\n";
    }
    if (!any) md << "No method reports overheads (result keys `overhead.<name>_s`).\n\n";
}

json curve_json(const BandCurve& c) { return {{"x", c.x}, {"mean", c.mean}, {"min", c.min}, {"max", c.max}}; }

json size_json(const SizeStats& s) {
    json j = {{"method", s.method}, {"strategy", s.strategy}, {"replan", s.replan}, {"variant", s.variant},
              {"size", s.size ? json(*s.size) : json(nullptr)}, {"runs", s.runs},
              {"final_delay", {{"mean", s.delay_mean}, {"min", s.delay_min}, {"max", s.delay_max}}},
              {"auc_1e4", s.auc_mean}, {"iterations", s.iterations_mean}};
    if (!s.overhead_percent.empty()) j["overhead_percent"] = s.overhead_percent;
    return j;
}

}  // namespace

std::string report_markdown(const Report& r, const std::string& source) {
    std::ostringstream md;
    md << "# lnslab report\n\nFrom `" << source << "`: " << r.runs << " of " << r.lns_cells
       << " LNS cells done. Each method at its best neighborhood size (lowest mean final delay, then AUC); means over "
          "scenarios and seeds; lower is better, **first** and *second* of each column marked; † a mean over fewer runs than "
          "the column's fullest method.\n\n";
    if (r.tables.empty()) md << "No LNS cell is done yet.\n\n";
    for (const TableSpec& t : r.tables) markdown_tables(md, r, t);

    if (!r.replan_pairs.empty()) {
        md << "## PP vs PBS\n\nThe same strategy, size and options with either replan solver; **bold**: PBS ended lower.\n\n"
              "| Setting | Strategy | M | PP delay | PBS delay | PP iterations (×1k) | PBS iterations (×1k) |\n"
              "|---|---|---:|---:|---:|---:|---:|\n";
        for (const ReplanPair& p : r.replan_pairs) {
            const SettingResult& s = r.settings[p.setting];
            md << "| " << column_name(s) << ", " << s.initial << ", " << format_number(s.time_limit_s) << " s | " << p.pp.strategy
               << " | " << size_text(p.pp.size) << " | " << num(p.pp.delay_mean) << " | "
               << (p.pbs.delay_mean < p.pp.delay_mean ? "**" + num(p.pbs.delay_mean) + "**" : num(p.pbs.delay_mean)) << " | "
               << num(p.pp.iterations_mean / 1e3) << " | " << num(p.pbs.iterations_mean / 1e3) << " |\n";
        }
        md << "\n";
    }

    if (!r.initial.empty()) {
        md << "## Initial solutions\n\nMean delay of the fixed initial states (solved of all in parentheses when some were not):\n\n"
              "| Solver |";
        for (const std::string& c : r.initial_columns) md << " " << c << " |";
        md << "\n|---|";
        for (std::size_t i = 0; i < r.initial_columns.size(); ++i) md << "---:|";
        md << "\n";
        std::vector<std::string> solvers;
        for (const InitialStats& st : r.initial) {
            if (std::find(solvers.begin(), solvers.end(), st.solver) == solvers.end()) solvers.push_back(st.solver);
        }
        for (const std::string& solver : solvers) {
            md << "| " << solver << " |";
            for (const std::string& c : r.initial_columns) {
                const InitialStats* found = nullptr;
                for (const InitialStats& st : r.initial) {
                    if (st.solver == solver && st.map + "+" + std::to_string(st.agents) == c) found = &st;
                }
                if (found == nullptr) {
                    md << " – |";
                } else if (found->solved == 0) {
                    md << " unsolved (0/" << found->states << ") |";
                } else {
                    md << " " << num(found->delay_mean)
                       << (found->solved < found->states ? " (" + std::to_string(found->solved) + "/" + std::to_string(found->states) + ")" : "")
                       << " |";
                }
            }
            md << "\n";
        }
        md << "\n";
    }
    markdown_overheads(md, r);
    return md.str();
}

std::map<std::string, std::string> report_csv(const Report& r) {
    std::map<std::string, std::string> files;
    const std::string stats_header = "method,strategy,replan,variant,size,runs,final_delay_mean,final_delay_min,final_delay_max,auc_1e4_mean,iterations_mean";
    auto stats_fields = [](const SizeStats& s) {
        return csv_field(s.method) + "," + csv_field(s.strategy) + "," + csv_field(s.replan) + "," + csv_field(s.variant) + "," +
               (s.size ? std::to_string(*s.size) : "") + "," + std::to_string(s.runs) + "," + csv_number(s.delay_mean) + "," +
               csv_number(s.delay_min) + "," + csv_number(s.delay_max) + "," + csv_number(s.auc_mean) + "," + csv_number(s.iterations_mean);
    };
    auto setting_fields = [](const SettingResult& s) {
        return csv_field(s.initial) + "," + csv_number(s.time_limit_s) + "," + csv_field(s.level) + "," + csv_field(s.map) + "," +
               std::to_string(s.agents);
    };
    const std::string setting_header = "initial,time_limit_s,level,map,agents,";
    std::string best = setting_header + stats_header + ",delay_rank,auc_rank,worst_size,worst_final_delay_mean\n";
    std::string sizes = setting_header + stats_header + "\n";
    std::string overheads = setting_header + "method,size,overhead,percent_of_core_time\n";
    for (const SettingResult& s : r.settings) {
        for (const MethodResult& m : s.methods) {
            best += setting_fields(s) + "," + stats_fields(m.best) + "," + std::to_string(m.delay_rank) + "," +
                    std::to_string(m.auc_rank) + "," + (m.worst.size ? std::to_string(*m.worst.size) : "") + "," +
                    csv_number(m.worst.delay_mean) + "\n";
            for (const auto& [name, percent] : m.best.overhead_percent) {
                overheads += setting_fields(s) + "," + csv_field(m.best.method) + "," + (m.best.size ? std::to_string(*m.best.size) : "") +
                             "," + csv_field(name) + "," + csv_number(percent) + "\n";
            }
        }
        for (const SizeStats& st : s.sizes) sizes += setting_fields(s) + "," + stats_fields(st) + "\n";
    }
    std::string initial = "solver,map,agents,states,solved,delay_mean,time_mean_s\n";
    for (const InitialStats& st : r.initial) {
        initial += csv_field(st.solver) + "," + csv_field(st.map) + "," + std::to_string(st.agents) + "," + std::to_string(st.states) +
                   "," + std::to_string(st.solved) + "," + (st.solved > 0 ? csv_number(st.delay_mean) : "") + "," +
                   csv_number(st.time_mean_s) + "\n";
    }
    std::string replan = setting_header + "strategy,size,variant,pp_delay_mean,pbs_delay_mean,pp_iterations_mean,pbs_iterations_mean\n";
    for (const ReplanPair& p : r.replan_pairs) {
        replan += setting_fields(r.settings[p.setting]) + "," + csv_field(p.pp.strategy) + "," + (p.pp.size ? std::to_string(*p.pp.size) : "") +
                  "," + csv_field(p.pp.variant) + "," + csv_number(p.pp.delay_mean) + "," + csv_number(p.pbs.delay_mean) + "," +
                  csv_number(p.pp.iterations_mean) + "," + csv_number(p.pbs.iterations_mean) + "\n";
    }
    files["best.csv"] = best;
    files["sizes.csv"] = sizes;
    files["initial.csv"] = initial;
    files["replan.csv"] = replan;
    files["overheads.csv"] = overheads;
    return files;
}

std::string report_summary_json(const Report& r, const std::string& source) {
    json settings = json::array();
    for (const SettingResult& s : r.settings) {
        json methods = json::array();
        for (const MethodResult& m : s.methods) {
            json j = size_json(m.best);
            j["delay_rank"] = m.delay_rank;
            j["auc_rank"] = m.auc_rank;
            j["worst"] = size_json(m.worst);
            j["time_curve"] = curve_json(m.time_curve);
            j["iteration_curve"] = curve_json(m.iteration_curve);
            methods.push_back(j);
        }
        json sizes = json::array();
        for (const SizeStats& st : s.sizes) sizes.push_back(size_json(st));
        settings.push_back({{"initial", s.initial}, {"time_limit_s", s.time_limit_s}, {"map", s.map}, {"agents", s.agents},
                            {"level", s.level}, {"methods", methods}, {"sizes", sizes}});
    }
    json tables = json::array();
    for (const TableSpec& t : r.tables) {
        tables.push_back({{"title", table_title(t)}, {"initial", t.initial}, {"time_limit_s", t.time_limit_s}, {"level", t.level},
                          {"settings", t.settings}, {"methods", t.methods}});
    }
    json initial = json::array();
    for (const InitialStats& st : r.initial) {
        initial.push_back({{"solver", st.solver}, {"map", st.map}, {"agents", st.agents}, {"states", st.states}, {"solved", st.solved},
                           {"delay_mean", st.solved > 0 ? json(st.delay_mean) : json(nullptr)}, {"time_mean_s", st.time_mean_s}});
    }
    json replan = json::array();
    for (const ReplanPair& p : r.replan_pairs) replan.push_back({{"setting", p.setting}, {"pp", size_json(p.pp)}, {"pbs", size_json(p.pbs)}});
    const json summary = {{"format", "lnslab-report-1"}, {"source", source}, {"lns_cells", r.lns_cells}, {"runs", r.runs},
                          {"tables", tables}, {"settings", settings}, {"replan_pairs", replan}, {"initial", initial}};
    return summary.dump() + "\n";
}

Status write_report(const Report& report, const std::string& source, const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Status::error("cannot create '" + dir + "': " + ec.message());
    if (Status s = write_text_file((fs::path(dir) / "report.md").string(), report_markdown(report, source)); !s.is_ok()) return s;
    for (const auto& [name, text] : report_csv(report)) {
        if (Status s = write_text_file((fs::path(dir) / name).string(), text); !s.is_ok()) return s;
    }
    return write_text_file((fs::path(dir) / "summary.json").string(), report_summary_json(report, source));
}

}  // namespace lnslab::native
