#!/usr/bin/env python3
"""Initial-solver tables from the databases of initial-state plans (`"methods": []`): per map and
agent count, each solver's solved count, mean and max CPU seconds, and mean initial delay; then,
over the scenarios the first solver named solved, every solver's mean initial delay (a paired
comparison), and each solver's figures on the plan's first scenario.

    scripts/initial-solver-tables.py bench/reports/init-medium-eecbs/results.sqlite [eecbs]
"""
import json
import sqlite3
import sys
from collections import defaultdict


def main(path, first):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    runs = defaultdict(dict)  # (map, agents) -> {(scenario, solver): (solved, seconds, delay, attempts)}
    for map_name, agents, scenario, solver, status, delay, result in db.execute(
            "select map, agents, scenario, init_solver, status, initial_delay, result from cells where kind = 'initial'"):
        initial = json.loads(result)["initial"] if result else {}
        runs[(map_name, agents)][(scenario, solver)] = (status == "done", initial.get("time_s"), delay, initial.get("attempts"))
    solvers = sorted({s for by in runs.values() for (_, s) in by}, key=lambda s: (s != first, s))

    print("| map/agents | solver | solved | mean s | max s | mean initial delay |")
    print("|---|---|---:|---:|---:|---:|")
    for (map_name, agents), by in runs.items():
        for solver in solvers:
            mine = [v for (_, s), v in by.items() if s == solver]
            done = [v for v in mine if v[0]]
            times = [v[1] for v in mine if v[1] is not None]
            mean_delay = f"{sum(v[2] for v in done) / len(done):.1f}" if done else "-"
            print(f"| {map_name}/{agents} | {solver} | {len(done)}/{len(mine)} | {sum(times) / len(times):.2f} | "
                  f"{max(times):.2f} | {mean_delay} |")

    print(f"\nMean initial delay over the scenarios {first} solved:\n")
    print("| map/agents | scenarios | " + " | ".join(solvers) + " |")
    print("|---|---:|" + "---:|" * len(solvers))
    for (map_name, agents), by in runs.items():
        scenarios = sorted(sc for (sc, s), v in by.items() if s == first and v[0])
        paired = [sc for sc in scenarios if all(by.get((sc, s), (False,))[0] for s in solvers)]
        means = [sum(by[(sc, s)][2] for sc in paired) / len(paired) if paired else float("nan") for s in solvers]
        print(f"| {map_name}/{agents} | {len(paired)} | " + " | ".join(f"{m:.1f}" for m in means) + " |")

    first_scenario = min(sc for by in runs.values() for (sc, _) in by)
    print(f"\nScenario {first_scenario} (seconds, delay, attempts):\n")
    print("| map/agents | " + " | ".join(solvers) + " |")
    print("|---|" + "---|" * len(solvers))
    for (map_name, agents), by in runs.items():
        cells = []
        for s in solvers:
            v = by.get((first_scenario, s))
            cells.append("-" if v is None or not v[0] else f"{v[1]:.2f} s, {v[2]}, {v[3]}")
        print(f"| {map_name}/{agents} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "lns2")
