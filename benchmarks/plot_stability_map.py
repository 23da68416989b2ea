#!/usr/bin/python3
"""Largest stable lattice velocity against tau from bench_stability_map's CSV.

usage: /usr/bin/python3 plot_stability_map.py stability_map.csv stability_map.png

x axis: tau - 1/2 (log scale, labelled with tau); y axis: the largest stable
U, with a bar up to the smallest unstable U of the bisection. An upward
triangle marks a run that stayed stable up to the top of the search range.
One panel per flow in the file.
"""
import csv
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOR = {"BGK": "tab:blue", "TRT": "tab:red"}


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    flows = sorted({r["flow"] for r in rows})
    fig, axes = plt.subplots(1, len(flows), figsize=(6.5 * len(flows), 5), squeeze=False)
    for ax, flow in zip(axes[0], flows):
        by_coll = defaultdict(list)
        for r in rows:
            if r["flow"] == flow:
                by_coll[r["collision"]].append(r)
        for coll, pts in sorted(by_coll.items()):
            pts.sort(key=lambda r: float(r["tau"]))
            x = [float(r["tau"]) - 0.5 for r in pts]
            lo = [float(r["u_stable"]) for r in pts]
            c = COLOR.get(coll, "k")
            ax.plot(x, lo, "-o", color=c, label=coll, ms=4)
            for xi, r in zip(x, pts):
                if r["u_unstable"]:
                    ax.plot([xi, xi], [float(r["u_stable"]), float(r["u_unstable"])], color=c, lw=3,
                            alpha=0.4)
                else:
                    ax.plot(xi, float(r["u_stable"]), "^", color=c, ms=8)
        ax.set_xscale("log")
        ticks = sorted({float(r["tau"]) - 0.5 for r in rows if r["flow"] == flow})
        ax.set_xticks(ticks[:: max(1, len(ticks) // 6)])
        ax.set_xticklabels([f"{t + 0.5:.3g}" for t in ticks[:: max(1, len(ticks) // 6)]])
        ax.set_xlabel("tau  (log scale in tau - 1/2)")
        ax.set_ylabel("largest stable lattice velocity U")
        sec = ax.secondary_yaxis("right", functions=(lambda u: u * math.sqrt(3), lambda m: m / math.sqrt(3)))
        sec.set_ylabel("Mach number U / c_s")
        ax.set_title(f"Stability map, {flow} (triangle: stable up to the search limit)", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(png_path, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
