#!/usr/bin/python3
"""Error against wall time (log-log) from bench_error_vs_time's CSV.

usage: /usr/bin/python3 plot_error_vs_time.py error_vs_time.csv error_vs_time.png

One panel per flow; one line per (collision, precision) through the
resolutions, each point labelled with its resolution. Poiseuille runs that
stopped without meeting the steady-state tolerance (single precision:
"frozen" or "stagnated") are drawn with open markers.
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    ("BGK", "double"): ("tab:blue", "o", "-"),
    ("BGK", "single"): ("tab:blue", "s", "--"),
    ("TRT", "double"): ("tab:red", "o", "-"),
    ("TRT", "single"): ("tab:red", "s", "--"),
}
TITLE = {
    "poiseuille": "Planar Poiseuille (steady state), error = max|u - u_exact| / U_max",
    "shear_wave": "Decaying shear wave (one decay time), error = max|u - u_exact| / amplitude",
}
TINY_SECONDS = 1e-4  # runs faster than the clock resolves are drawn here


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    flows = sorted({r["case"] for r in rows}, key=lambda f: list(TITLE).index(f) if f in TITLE else 9)
    fig, axes = plt.subplots(1, len(flows), figsize=(6.5 * len(flows), 5.2), squeeze=False)
    for ax, flow in zip(axes[0], flows):
        lines = defaultdict(list)
        for r in rows:
            if r["case"] == flow:
                lines[(r["collision"], r["precision"])].append(r)
        for key, pts in sorted(lines.items()):
            pts.sort(key=lambda r: int(r["resolution"]))
            color, marker, dash = STYLE.get(key, ("k", "^", ":"))
            t = [max(float(r["wall_seconds"]), TINY_SECONDS) for r in pts]
            e = [float(r["error"]) for r in pts]
            ax.plot(t, e, dash, color=color, label=f"{key[0]} {key[1]}")
            for ti, ei, r in zip(t, e, pts):
                open_marker = r["status"] not in ("converged", "done")
                ax.plot(ti, ei, marker, color=color, mfc="white" if open_marker else color)
                ax.annotate(r["resolution"], (ti, ei), textcoords="offset points", xytext=(4, 4),
                            fontsize=7, color=color)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel("error")
        ax.set_title(TITLE.get(flow, flow), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, title="open marker: stopped before tolerance", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(png_path, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
