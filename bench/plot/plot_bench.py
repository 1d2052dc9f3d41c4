#!/usr/bin/env python3
"""The charts of `frep bench` (docs/bench.md), drawn with matplotlib from the command's CSV.

  plot_bench.py table1 TABLE1.CSV OUTDIR     -> OUTDIR/table1.png
  plot_bench.py accuracy ACCURACY.CSV OUTDIR -> OUTDIR/accuracy_MODEL.png, accuracy_summary.png

table1.png: fps per model on a log scale, each measured cell (backend and mode) beside the
paper's figure for it. accuracy_MODEL.png: one panel per backend, median ms against
error_score, log-log, one marker per method, the Pareto front as a line, the scene's default
configuration ringed. accuracy_summary.png: every model, the ms relative to its default's.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ERROR_FLOOR = 1e-7  # error_score 0 drawn here (a log axis has no 0)
MARKERS = {"approx": "o", "interval": "s", "analytic": "^", "auto": "D"}


def num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def table1(rows, out):
    rows = [r for r in rows if r["status"] == "ok"]
    models = list(dict.fromkeys(r["model"] for r in rows))
    cells = list(dict.fromkeys((r["backend"], r["mode"]) for r in rows))
    fig, ax = plt.subplots(figsize=(max(6, 1.9 * len(models)), 4.5))
    width = 0.8 / max(1, 2 * len(cells))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (backend, mode) in enumerate(cells):
        label = "%s %s" % (backend, mode)
        ours, paper = [], []
        for m in models:
            r = next((r for r in rows if r["model"] == m and (r["backend"], r["mode"]) == (backend, mode)), None)
            ours.append(num(r["fps"]) if r else math.nan)
            paper.append(num(r["paper_fps"]) if r else math.nan)
        x = [i + (2 * k) * width - 0.4 + width / 2 for i in range(len(models))]
        c = colours[k % len(colours)]
        ax.bar(x, ours, width, color=c, label="frep " + label)
        if any(not math.isnan(p) for p in paper):
            ax.bar([v + width for v in x], paper, width, color="white", edgecolor=c, hatch="//",
                   label="paper " + label)
    ax.set_yscale("log")
    ax.set_xticks(range(len(models)))
    ax.set_xticklabels(models)
    ax.set_ylabel("frames per second (log)")
    res = rows[0].get("resolution", "") if rows else ""
    ax.set_title("Table 1: frep on this machine against the paper (hatched)" + (" " + res if res else ""))
    ax.legend(fontsize=7, ncol=2)
    ax.grid(axis="y", which="both", alpha=0.3)
    fig.tight_layout()
    path = os.path.join(out, "table1.png")
    fig.savefig(path, dpi=110)
    print("wrote", path)


def front_line(points):
    """The Pareto front of (ms, error) points as a staircase, ms ascending."""
    pts = sorted(points)
    xs, ys, best = [], [], math.inf
    for x, y in pts:
        if y < best:
            if xs:
                xs.append(x)
                ys.append(best)
            xs.append(x)
            ys.append(y)
            best = y
    return xs, ys


def accuracy(rows, out):
    rows = [r for r in rows if r["status"] == "ok" and not math.isnan(num(r["median_ms"]))]
    for r in rows:
        r["ms"] = num(r["median_ms"])
        r["err"] = max(num(r["error_score"]), ERROR_FLOOR)
    models = list(dict.fromkeys(r["model"] for r in rows))
    backends = list(dict.fromkeys(r["backend"] for r in rows))
    for m in models:
        fig, axes = plt.subplots(1, len(backends), figsize=(5.2 * len(backends), 4.2), squeeze=False)
        for ax, b in zip(axes[0], backends):
            sel = [r for r in rows if r["model"] == m and r["backend"] == b]
            for method, marker in MARKERS.items():
                pts = [r for r in sel if r["method"] == method]
                if pts:
                    ax.scatter([r["ms"] for r in pts], [r["err"] for r in pts], marker=marker,
                               label=method, alpha=0.8)
            xs, ys = front_line([(r["ms"], r["err"]) for r in sel if r["on_front"] == "1"])
            if xs:
                ax.plot(xs, ys, "k-", lw=1, alpha=0.6, label="Pareto front")
            for r in sel:
                if r["is_default"] == "1":
                    ax.scatter([r["ms"]], [r["err"]], s=260, facecolors="none", edgecolors="red",
                               linewidths=2, label="default: " + r["config"])
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("median ms per frame (log)")
            ax.set_ylabel("error_score (log; 0 drawn at %g)" % ERROR_FLOOR)
            ax.set_title("%s, %s backend" % (m, b))
            ax.grid(which="both", alpha=0.3)
            ax.legend(fontsize=7)
        fig.tight_layout()
        path = os.path.join(out, "accuracy_%s.png" % m)
        fig.savefig(path, dpi=100)
        plt.close(fig)
        print("wrote", path)
    fig, axes = plt.subplots(1, len(backends), figsize=(5.5 * len(backends), 4.4), squeeze=False)
    for ax, b in zip(axes[0], backends):
        for m in models:
            sel = [r for r in rows if r["model"] == m and r["backend"] == b]
            d = next((r for r in sel if r["is_default"] == "1"), None)
            if not d:
                continue
            xs, ys = front_line([(r["ms"] / d["ms"], r["err"]) for r in sel if r["on_front"] == "1"])
            line, = ax.plot(xs, ys, "-", lw=1, label=m)
            ax.scatter([1.0], [d["err"]], marker="*", s=160, color=line.get_color(),
                       edgecolors="black", zorder=3)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("ms relative to the default configuration (log)")
        ax.set_ylabel("error_score (log)")
        ax.set_title("Pareto fronts, %s backend (star: the default)" % b)
        ax.grid(which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(out, "accuracy_summary.png")
    fig.savefig(path, dpi=100)
    print("wrote", path)


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("table1", "accuracy"):
        sys.exit(__doc__)
    kind, path, out = sys.argv[1:]
    rows = read(path)
    if not rows:
        sys.exit(path + ": no rows")
    (table1 if kind == "table1" else accuracy)(rows, out)


if __name__ == "__main__":
    main()
