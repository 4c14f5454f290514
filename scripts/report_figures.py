#!/usr/bin/python3
"""The figures of an lnslab report, as SVG, from its summary.json (lnslab report calls this).

    report_figures.py SUMMARY.json OUT_DIR

Per table of the report (initial solver, time limit, agent level), one panel per map:
  delay-time-<tag>.svg       delay over core time, each method at its best size: the mean over
                             scenarios with a min-max band
  delay-iteration-<tag>.svg  the same over iterations (up to each method's shortest run)
  size-best-worst-<tag>.svg  final delay at the best and the worst neighborhood size per method
                             (methods run at one size only are left out)
Needs Debian's python3-matplotlib.
"""

import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)

# Reproducible SVG: no date, fixed ids.
matplotlib.rcParams["svg.hashsalt"] = "lnslab"
matplotlib.rcParams["font.size"] = 8
COLORS = plt.get_cmap("tab10").colors
BEST, WORST = "#4c72b0", "#e8a0bf"


def tag(table):
    text = f"{table['initial']}-{table['time_limit_s']:g}s"
    if table["level"]:
        text += "-" + table["level"]
    return re.sub(r"[^A-Za-z0-9_.+-]+", "-", text)


def size_label(size):
    return "own" if size is None else str(size)


def grid(count):
    cols = min(3, count)
    return math.ceil(count / cols), cols


def panels(count):
    rows, cols = grid(count)
    fig, axes = plt.subplots(rows, cols, figsize=(3.4 * cols, 2.6 * rows), squeeze=False)
    flat = [ax for row in axes for ax in row]
    for ax in flat[count:]:
        ax.set_visible(False)
    return fig, flat[:count]


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    fig.savefig(path, format="svg", metadata={"Date": None})
    plt.close(fig)
    print(path)


def curve_figure(table, settings, key, xlabel, out_dir, name):
    fig, axes = panels(len(settings))
    color = {m: COLORS[i % len(COLORS)] for i, m in enumerate(table["methods"])}
    handles = {}
    for ax, setting in zip(axes, settings):
        for method in setting["methods"]:
            curve = method[key]
            if len(curve["x"]) < 2:
                continue
            label = f"{method['method']} (M={size_label(method['size'])})"
            c = color[method["method"]]
            (line,) = ax.step(curve["x"], curve["mean"], where="post", color=c, linewidth=1.2, label=label)
            ax.fill_between(curve["x"], curve["min"], curve["max"], step="post", color=c, alpha=0.18, linewidth=0)
            handles.setdefault(method["method"], line)
        ax.set_title(f"{setting['map']}+{setting['agents']}")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("delay")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    save(fig, out_dir, name)


def size_figure(table, settings, out_dir, name):
    shown = [s for s in settings if any(m["worst"]["size"] != m["size"] for m in s["methods"])]
    if not shown:
        return
    fig, axes = panels(len(shown))
    for ax, setting in zip(axes, shown):
        methods = [m for m in setting["methods"] if m["worst"]["size"] != m["size"]]
        xs = range(len(methods))
        best = [m["final_delay"]["mean"] for m in methods]
        worst = [m["worst"]["final_delay"]["mean"] for m in methods]
        ax.bar([x - 0.2 for x in xs], best, width=0.4, color=BEST, label="best size")
        ax.bar([x + 0.2 for x in xs], worst, width=0.4, color=WORST, label="worst size")
        for x, m, b, w in zip(xs, methods, best, worst):
            ax.annotate(f"M={size_label(m['size'])}", (x - 0.2, b), ha="center", va="bottom", fontsize=6)
            ax.annotate(f"M={size_label(m['worst']['size'])}", (x + 0.2, w), ha="center", va="bottom", fontsize=6)
        ax.set_xticks(list(xs))
        ax.set_xticklabels([m["method"] for m in methods])
        ax.set_title(f"{setting['map']}+{setting['agents']}")
        ax.set_ylabel("final delay")
        ax.legend(fontsize=6)
    save(fig, out_dir, name)


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1], encoding="utf-8") as f:
        summary = json.load(f)
    if summary.get("format") != "lnslab-report-1":
        print(f"{sys.argv[1]}: not an lnslab report summary", file=sys.stderr)
        return 2
    out_dir = sys.argv[2]
    for table in summary["tables"]:
        settings = [summary["settings"][i] for i in table["settings"]]
        t = tag(table)
        curve_figure(table, settings, "time_curve", "core time (s)", out_dir, f"delay-time-{t}.svg")
        curve_figure(table, settings, "iteration_curve", "iteration", out_dir, f"delay-iteration-{t}.svg")
        size_figure(table, settings, out_dir, f"size-best-worst-{t}.svg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
