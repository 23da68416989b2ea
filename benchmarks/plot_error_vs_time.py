#!/usr/bin/python3
"""Error against wall time (log-log) from bench_error_vs_time's CSV.

usage: /usr/bin/python3 plot_error_vs_time.py error_vs_time.csv error_vs_time.png

One panel per flow, and one more for the shear wave's decay-rate error
|nu_measured / nu - 1| (the profile error can cancel by chance between the
decay-rate error and the initial layer); one line per (collision, precision)
through the resolutions, each point labelled with its resolution.
Poiseuille runs that stopped without meeting the steady-state tolerance
(single precision: "frozen" or "stagnated") are drawn with open markers.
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
# Panels: (flow, CSV column, title).
PANELS = [
    ("poiseuille", "error", "Planar Poiseuille (steady state): max|u - u_exact| / U_max"),
    ("shear_wave", "error", "Decaying shear wave (one decay time): max|u - u_exact| / amplitude"),
    ("shear_wave", "decay_rate_error", "Decaying shear wave: |nu_measured / nu - 1|"),
]
TINY_SECONDS = 1e-4  # runs faster than the clock resolves are drawn here


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    present = {r["case"] for r in rows}
    panels = [p for p in PANELS if p[0] in present]
    fig, axes = plt.subplots(1, len(panels), figsize=(6.2 * len(panels), 5.2), squeeze=False)
    for ax, (flow, column, title) in zip(axes[0], panels):
        lines = defaultdict(list)
        for r in rows:
            if r["case"] == flow:
                lines[(r["collision"], r["precision"])].append(r)
        for key, pts in sorted(lines.items()):
            pts.sort(key=lambda r: int(r["resolution"]))
            color, marker, dash = STYLE.get(key, ("k", "^", ":"))
            t = [max(float(r["wall_seconds"]), TINY_SECONDS) for r in pts]
            e = [abs(float(r[column])) for r in pts]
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
        ax.set_title(title, fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, title="open marker: stopped before tolerance", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(png_path, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
