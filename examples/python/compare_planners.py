#!/usr/bin/env python3
"""Bench three planners on the thesis scenarios, then plot success and length ratio.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_planners.py --seeds 1-20 --out out/compare

runs `forage bench` from Python (runs.csv comes back as a DataFrame, and stays in OUT/bench
with the bench's own report.md), prints the success rate and median length ratio of each
scenario x planner, and writes OUT/compare.png: the success rate per scenario (bars, with
Wilson's 95% interval) and the length ratio of the reached robots (path length over the
shortest path, box plots).
"""

import argparse
import math
import os
import pathlib

import matplotlib

matplotlib.use("Agg")  # headless: CI and batch runs
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import forage  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def wilson(k, n, z=1.959963984540054):
    """Wilson's score interval for k successes in n trials, as the bench's report computes it."""
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return centre - half, centre + half


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenarios", default=str(ROOT / "scenarios" / "thesis"))
    ap.add_argument("--planners", default="apf,bfo,swbfo")
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--out", default="out/compare")
    args = ap.parse_args()
    planners = args.planners.split(",")
    os.makedirs(args.out, exist_ok=True)

    runs = forage.bench(args.scenarios, planners=planners, seeds=args.seeds, threads=args.threads,
                        out=os.path.join(args.out, "bench"))
    runs["reached"] = runs["status"] == "reached"
    cells = runs.groupby(["scenario", "planner"]).agg(robots=("reached", "size"), reached=("reached", "sum"),
                                                     ratio=("length_ratio", "median"))
    cells["success"] = cells["reached"] / cells["robots"]
    print(cells.to_string(float_format=lambda v: f"{v:.3f}"))

    scenarios = sorted(runs["scenario"].unique())
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(max(8, 1.3 * len(scenarios)), 8), sharex=True)
    width = 0.8 / len(planners)
    x = np.arange(len(scenarios))
    for k, p in enumerate(planners):
        at = x - 0.4 + width * (k + 0.5)
        rate, lo, hi = [], [], []
        for s in scenarios:
            c = cells.loc[(s, p)]
            a, b = wilson(int(c["reached"]), int(c["robots"]))
            rate.append(c["success"])
            lo.append(max(0.0, c["success"] - a))  # rounding must not make a bar negative
            hi.append(max(0.0, b - c["success"]))
        top.bar(at, rate, width, yerr=[lo, hi], capsize=2, label=p)
        ratios = [runs[(runs["scenario"] == s) & (runs["planner"] == p) & runs["reached"]]["length_ratio"].dropna()
                  for s in scenarios]
        kept = [(pos, r.values) for pos, r in zip(at, ratios) if len(r)]
        if kept:
            parts = bottom.boxplot([r for _, r in kept], positions=[pos for pos, _ in kept], widths=0.9 * width,
                                   patch_artist=True, manage_ticks=False)
            colour = top.patches[-1].get_facecolor()
            for box in parts["boxes"]:
                box.set_facecolor(colour)
    top.set_ylabel("success rate")
    top.set_ylim(0, 1.3)  # room above the bars for the legend
    top.legend(ncol=len(planners), loc="upper center")
    top.set_title(f"{len(scenarios)} scenarios x {len(planners)} planners, seeds {args.seeds}")
    bottom.set_ylabel("length ratio (reached)")
    bottom.axhline(1.0, color="0.5", linewidth=0.8)
    bottom.set_xticks(x)
    bottom.set_xticklabels(scenarios, rotation=30, ha="right")
    fig.tight_layout()
    png = os.path.join(args.out, "compare.png")
    fig.savefig(png, dpi=90)
    print(f"-> {png}")


if __name__ == "__main__":
    main()
