#include "report_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>

namespace lnslab::native {
namespace {

// First plan position of each name (map, method, initial solver).
class Order {
public:
    void see(const std::string& name, int ordinal) {
        auto [it, added] = first_.emplace(name, ordinal);
        if (!added) it->second = std::min(it->second, ordinal);
    }
    int of(const std::string& name) const {
        const auto it = first_.find(name);
        return it == first_.end() ? std::numeric_limits<int>::max() : it->second;
    }

private:
    std::map<std::string, int> first_;
};

using SettingKey = std::tuple<std::string, double, std::string, int>;

SizeStats size_stats(const std::vector<const RunResult*>& runs) {
    SizeStats s;
    const Cell& c = runs.front()->cell;
    s.method = c.method;
    s.strategy = c.strategy;
    s.replan = c.replan;
    s.variant = c.variant;
    s.size = c.size;
    s.runs = static_cast<int>(runs.size());
    s.delay_min = std::numeric_limits<double>::infinity();
    s.delay_max = -std::numeric_limits<double>::infinity();
    for (const RunResult* r : runs) {
        s.delay_mean += r->final_delay;
        s.delay_min = std::min(s.delay_min, r->final_delay);
        s.delay_max = std::max(s.delay_max, r->final_delay);
        s.auc_mean += r->auc_1e4;
        s.iterations_mean += r->iterations;
    }
    const double n = static_cast<double>(runs.size());
    s.delay_mean /= n;
    s.auc_mean /= n;
    s.iterations_mean /= n;
    return s;
}

// Mean share of core time of each overhead the runs report, in %.
std::map<std::string, double> overhead_percent(const std::vector<RunDetail>& details) {
    std::map<std::string, std::pair<double, int>> sums;
    for (const RunDetail& d : details) {
        if (d.core_time_s <= 0.0) continue;
        for (const auto& [name, seconds] : d.overhead_s) {
            sums[name].first += 100.0 * seconds / d.core_time_s;
            ++sums[name].second;
        }
    }
    std::map<std::string, double> out;
    for (const auto& [name, sum] : sums) out[name] = sum.first / sum.second;
    return out;
}

// Lower mean final delay first, then lower AUC.
bool better(const SizeStats& a, const SizeStats& b) {
    if (a.delay_mean != b.delay_mean) return a.delay_mean < b.delay_mean;
    return a.auc_mean < b.auc_mean;
}

// The delay of `run` after `x` on axis `axis` (0: core time, 1: iteration): the curve is a step
// function holding each delay until the next improvement.
double delay_at(const RunDetail& run, int axis, double x) {
    double delay = run.curve.front()[2];
    for (const auto& p : run.curve) {
        if (p[axis] > x) break;
        delay = p[2];
    }
    return delay;
}

BandCurve band(const std::vector<RunDetail>& runs, int axis, double end, int points) {
    BandCurve c;
    for (int k = 0; k < points; ++k) {
        double x = end * k / std::max(1, points - 1);
        if (axis == 1) x = std::round(x);
        if (!c.x.empty() && x == c.x.back()) continue;
        c.x.push_back(x);
    }
    for (const double x : c.x) {
        double sum = 0.0;
        double lo = std::numeric_limits<double>::infinity();
        double hi = -std::numeric_limits<double>::infinity();
        for (const RunDetail& r : runs) {
            const double d = delay_at(r, axis, x);
            sum += d;
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
        c.mean.push_back(sum / static_cast<double>(runs.size()));
        c.min.push_back(lo);
        c.max.push_back(hi);
    }
    return c;
}

// Competition ranks (1, 2, 2, 4) of `values`, lowest first.
std::vector<int> ranks(const std::vector<double>& values) {
    std::vector<int> out(values.size(), 1);
    for (std::size_t i = 0; i < values.size(); ++i) {
        for (const double v : values) out[i] += v < values[i];
    }
    return out;
}

}  // namespace

std::string agent_level(int index, int count) {
    if (count <= 1) return "";
    if (index == count - 1) return "highest";
    if (count % 2 == 1 && index == count / 2) return "medium";
    if (index == 0) return "lowest";
    return "level " + std::to_string(index + 1) + " of " + std::to_string(count);
}

Result<Report> build_report(const ReportInput& input, const DetailSource& detail, int points) {
    Report report;
    report.runs = static_cast<int>(input.runs.size());
    report.lns_cells = input.lns_cells;
    Order maps;
    Order methods;
    Order solvers;
    std::map<std::string, std::set<int>> agent_counts;
    for (const RunResult& r : input.runs) {
        maps.see(r.cell.map, r.cell.ordinal);
        methods.see(r.cell.method, r.cell.ordinal);
        solvers.see(r.cell.init_solver, r.cell.ordinal);
        agent_counts[r.cell.map].insert(r.cell.agents);
    }
    for (const InitialResult& r : input.initial) {
        maps.see(r.cell.map, r.cell.ordinal);
        solvers.see(r.cell.init_solver, r.cell.ordinal);
    }

    // Settings and the runs of each method and size in them.
    auto setting_less = [&](const SettingKey& a, const SettingKey& b) {
        return std::make_tuple(solvers.of(std::get<0>(a)), std::get<1>(a), maps.of(std::get<2>(a)), std::get<3>(a)) <
               std::make_tuple(solvers.of(std::get<0>(b)), std::get<1>(b), maps.of(std::get<2>(b)), std::get<3>(b));
    };
    using SizeKey = std::tuple<int, std::string, int>;  // method order, method, size (-1: none)
    std::map<SettingKey, std::map<SizeKey, std::vector<const RunResult*>>, decltype(setting_less)> grouped(setting_less);
    for (const RunResult& r : input.runs) {
        const Cell& c = r.cell;
        grouped[{c.init_solver, c.time_limit_s, c.map, c.agents}][{methods.of(c.method), c.method, c.size.value_or(-1)}].push_back(&r);
    }

    for (const auto& [key, by_size] : grouped) {
        SettingResult s;
        std::tie(s.initial, s.time_limit_s, s.map, s.agents) = key;
        const std::set<int>& counts = agent_counts[s.map];
        s.level = agent_level(static_cast<int>(std::distance(counts.begin(), counts.find(s.agents))), static_cast<int>(counts.size()));
        std::map<std::string, std::vector<std::pair<SizeStats, const std::vector<const RunResult*>*>>> per_method;
        std::vector<std::string> method_order;
        for (const auto& [size_key, runs] : by_size) {
            s.sizes.push_back(size_stats(runs));
            const std::string& method = std::get<1>(size_key);
            if (per_method.find(method) == per_method.end()) method_order.push_back(method);
            per_method[method].emplace_back(s.sizes.back(), &runs);
        }
        int most_runs = 0;
        for (const std::string& method : method_order) {
            const auto& options = per_method[method];
            auto best = options.begin();
            auto worst = options.begin();
            for (auto it = options.begin(); it != options.end(); ++it) {
                if (better(it->first, best->first)) best = it;
                if (better(worst->first, it->first)) worst = it;
            }
            MethodResult m;
            m.best = best->first;
            m.worst = worst->first;
            // The best size's runs in detail, one method at a time (curves can be long).
            std::vector<RunDetail> details;
            double shortest = std::numeric_limits<double>::infinity();
            for (const RunResult* r : *best->second) {
                Result<RunDetail> d = detail(*r);
                if (!d.is_ok()) return d.status();
                details.push_back(std::move(d).value());
                shortest = std::min(shortest, r->iterations);
            }
            m.time_curve = band(details, 0, s.time_limit_s, points);
            m.iteration_curve = band(details, 1, shortest, points);
            m.best.overhead_percent = overhead_percent(details);
            most_runs = std::max(most_runs, m.best.runs);
            s.methods.push_back(std::move(m));
        }
        std::vector<double> delays;
        std::vector<double> aucs;
        for (const MethodResult& m : s.methods) {
            delays.push_back(m.best.delay_mean);
            aucs.push_back(m.best.auc_mean);
        }
        const std::vector<int> delay_ranks = ranks(delays);
        const std::vector<int> auc_ranks = ranks(aucs);
        for (std::size_t i = 0; i < s.methods.size(); ++i) {
            s.methods[i].delay_rank = delay_ranks[i];
            s.methods[i].auc_rank = auc_ranks[i];
            s.methods[i].fewer_runs = s.methods[i].best.runs < most_runs;
        }
        report.settings.push_back(std::move(s));
    }

    // Tables: one per initial solver, time limit and agent level, in order of appearance.
    for (std::size_t i = 0; i < report.settings.size(); ++i) {
        const SettingResult& s = report.settings[i];
        auto table = std::find_if(report.tables.begin(), report.tables.end(), [&s](const TableSpec& t) {
            return t.initial == s.initial && t.time_limit_s == s.time_limit_s && t.level == s.level;
        });
        if (table == report.tables.end()) {
            report.tables.push_back({s.initial, s.time_limit_s, s.level, {}, {}});
            table = report.tables.end() - 1;
        }
        table->settings.push_back(static_cast<int>(i));
        for (const MethodResult& m : s.methods) {
            if (std::find(table->methods.begin(), table->methods.end(), m.best.method) == table->methods.end()) {
                table->methods.push_back(m.best.method);
            }
        }
    }
    for (TableSpec& t : report.tables) {
        std::stable_sort(t.methods.begin(), t.methods.end(),
                         [&methods](const std::string& a, const std::string& b) { return methods.of(a) < methods.of(b); });
    }

    // PP against PBS at equal strategy, size and options.
    for (std::size_t i = 0; i < report.settings.size(); ++i) {
        for (const SizeStats& pp : report.settings[i].sizes) {
            if (pp.replan != "pp") continue;
            for (const SizeStats& pbs : report.settings[i].sizes) {
                if (pbs.replan == "pbs" && pbs.strategy == pp.strategy && pbs.size == pp.size && pbs.variant == pp.variant) {
                    report.replan_pairs.push_back({static_cast<int>(i), pp, pbs});
                }
            }
        }
    }

    // Initial solvers' delays.
    std::map<std::tuple<int, int, int>, InitialStats> initial;
    for (const InitialResult& r : input.initial) {
        InitialStats& st = initial[{solvers.of(r.cell.init_solver), maps.of(r.cell.map), r.cell.agents}];
        st.solver = r.cell.init_solver;
        st.map = r.cell.map;
        st.agents = r.cell.agents;
        ++st.states;
        st.time_mean_s += r.time_s;
        if (r.solved) {
            ++st.solved;
            st.delay_mean += r.delay;
        }
    }
    std::set<std::pair<int, int>> columns;
    for (auto& [key, st] : initial) {
        st.time_mean_s /= st.states;
        if (st.solved > 0) st.delay_mean /= st.solved;
        report.initial.push_back(st);
        columns.insert({std::get<1>(key), std::get<2>(key)});
    }
    for (const auto& [map_order, agents] : columns) {
        for (const InitialStats& st : report.initial) {
            if (maps.of(st.map) == map_order && st.agents == agents) {
                report.initial_columns.push_back(st.map + "+" + std::to_string(agents));
                break;
            }
        }
    }
    return report;
}

Result<Report> build_report(const ResultDb& db, int points) {
    Result<ReportInput> input = report_input(db);
    if (!input.is_ok()) return input.status();
    const DetailSource detail = [&db](const RunResult& run) -> Result<RunDetail> {
        Result<std::string> text = db.result(run.cell.key);
        if (!text.is_ok()) return text.status();
        return run_detail(text.value(), run);
    };
    return build_report(input.value(), detail, points);
}

}  // namespace lnslab::native
