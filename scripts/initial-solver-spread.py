#!/usr/bin/env python3
"""The paper's finding 6 from eval databases: how much the final delay of LNS depends on the
initial solver. For every (map, agents, time limit, method) of the databases given, the mean final
delay from each initial solver over the scenarios where every solver's cell is done (paired), and
each solver's difference from LNS2's, beside the paper's bounds (LaCAM2: below 350 at 300 s and
below 770 at 60 s except ost003d; EECBS: below 400 at both).

    scripts/initial-solver-spread.py bench/reports/lacam2-eecbs-60s-medium/results.sqlite ... > spread.md
"""
import sqlite3
import sys
from collections import defaultdict

PAPER_BOUND = {("lacam2", 300): 350, ("lacam2", 60): 770, ("eecbs", 300): 400, ("eecbs", 60): 400}


def rows(path):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    query = ("select map, agents, time_limit_s, method, scenario, seed, init_solver, final_delay "
             "from cells where kind = 'lns' and status = 'done'")
    yield from db.execute(query)


def main(paths):
    cells = defaultdict(dict)  # (map, agents, limit, method) -> {(scenario, seed): {solver: delay}}
    for path in paths:
        for map_name, agents, limit, method, scenario, seed, solver, delay in rows(path):
            cells[(map_name, agents, int(limit), method)].setdefault((scenario, seed), {})[solver] = delay
    others = sorted({s for by_run in cells.values() for run in by_run.values() for s in run} - {"lns2"})
    print("| map/agents | time limit | method | scenarios | LNS2 | " +
          " | ".join(f"{s} (minus LNS2's; the paper's bound)" for s in others) + " |")
    print("|---|---:|---|---:|---:|" + "---:|" * len(others))
    for (map_name, agents, limit, method), by_run in sorted(cells.items()):
        solvers = {s for run in by_run.values() for s in run}
        paired = [run for run in by_run.values() if all(s in run for s in solvers)]
        if not paired or "lns2" not in solvers:
            continue
        mean = {s: sum(run[s] for run in paired) / len(paired) for s in solvers}
        parts = []
        for s in others:
            if s not in solvers:
                parts.append("")
                continue
            gap = mean[s] - mean["lns2"]
            bound = PAPER_BOUND.get((s, limit))
            if s == "lacam2" and limit == 60 and map_name == "ost003d":
                bound = None  # the paper exempts ost003d at 60 s
            verdict = "no bound" if bound is None else ("within" if abs(gap) < bound else "OUTSIDE") + f" {bound}"
            parts.append(f"{mean[s]:.1f} ({gap:+.1f}; {verdict})")
        print(f"| {map_name}/{agents} | {limit} s | {method} | {len(paired)} | {mean['lns2']:.1f} | " + " | ".join(parts) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
