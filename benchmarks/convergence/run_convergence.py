"""Convergence in resolution of the coupled solver: the lateral equilibrium
of a single disk in planar Poiseuille flow (validation A3) at fixed D/d and
Re, from d = 6 to 24 cells per diameter.

    /usr/bin/python3 benchmarks/convergence/run_convergence.py [--lbdem PATH] [--out DIR]
        [--series 8.3,16.7] [--re 50]

For each series (D/d) and resolution d, the equilibrium r/R is the zero of
the time-averaged lift on a held disk in the frame of the fluid at its
height (validation/a3_lift.py, decks/in.lift), and the spread of the
laboratory-frame lift over positions within a cell (the spurious force of a
disk crossing the lattice, which pins a free disk) is measured near the
equilibrium. Richardson extrapolation of the three finest r/R gives the
converged value and the observed order; each resolution's error is
reported against it, with the wall time of its lift evaluations.

Writes DIR/convergence.csv, convergence.md and convergence.png
(default DIR = benchmarks/results). Prints figures; passes or fails nothing.
"""
import argparse
import concurrent.futures
import math
import os
import subprocess
import sys
import types

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "validation"))
import a3_lift   # noqa: E402  (the lift runs and the zero search)

RESOLUTIONS = {8.3: [(6, 50), (12, 100), (24, 200)], 16.7: [(6, 100), (12, 200), (24, 400)]}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--lbdem", default=os.path.join(TOP, "build", "fix_lbm_coupling", "lbdem"))
    p.add_argument("--out", default=os.path.join(TOP, "benchmarks", "results"))
    p.add_argument("--series", default="8.3", help="comma-separated D/d: 8.3 (D = 50-200), 16.7 (D = 100-400)")
    p.add_argument("--re", type=int, default=50)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--mach", action="store_true",
                   help="instead: d = 6, D = 100 at Re = 50 and 100 with tau 1.1, 0.8, 0.65 (Mach study)")
    a = p.parse_args()
    if a.mach:
        return mach_study(a)
    work = os.path.join(a.out, "convergence_runs")
    args = types.SimpleNamespace(lbdem=a.lbdem, reuse=True)   # finished runs are read again
    rows = []
    for series in [float(s) for s in a.series.split(",")]:
        for d, Dc in RESOLUTIONS[series]:
            co = a3_lift.Lift(args, work, d, Dc, a.re, 1)
            y_eq, slope = a3_lift.equilibrium(co, grid=(15, 20, 25, 30, 35))
            lab = a3_lift.Lift(args, work, d, Dc, a.re, 0)
            near = round(y_eq, 1) if np.isfinite(y_eq) else 26.0
            cells = 100.0 / Dc                    # one cell in units of a 100-cell channel
            offs = [near + cells * k / 6 for k in range(6)]
            with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
                lab_cl = list(pool.map(lab, offs))
            wall = sum(v[2] for v in co.points.values())
            spread = max(lab_cl) - min(lab_cl)
            band = a3_lift.pinning_band(spread, slope)
            rows.append(dict(series=series, d=d, D=Dc, r=a3_lift.r_over_R(y_eq), evals=len(co.points),
                             wall=wall, spread=spread, band=band, slope=slope))
            print("D/d = %.1f, d = %d (D = %d): r/R = %.4f from %d lift runs (%.0f s); lab spread %.2e, "
                  "pinning band +/- %.3f" % (series, d, Dc, rows[-1]["r"], len(co.points), wall, spread, band))
            sys.stdout.flush()
    extrapolate(rows)
    write(a.out, rows, a.re)


def mach_study(a):
    """The same equilibrium at one resolution (d = 6, D = 100) and Re with a
    smaller tau: the lattice speed falls as tau - 1/2 (Mach 0.26 / 0.13 /
    0.065 at Re = 50), the steps for the same physical time grow as 1 /
    (tau - 1/2)."""
    work = os.path.join(a.out, "mach_runs")
    rows = []
    for re in (50, 100):
        for tau in (1.1, 0.8, 0.65):
            args = types.SimpleNamespace(lbdem=a.lbdem, reuse=True)
            a3_lift.BASE_STEPS = int(round(20000 * 0.6 / (tau - 0.5)))
            co = a3_lift.Lift(args, work, 6, 100, re, 1, {"tau": tau})
            y_eq, _ = a3_lift.equilibrium(co, grid=(15, 20, 25, 30, 35))
            wall = sum(v[2] for v in co.points.values())
            umax = 1.5 * re * (tau - 0.5) / 3 / 100
            rows.append(dict(re=re, tau=tau, umax=umax, mach=umax / math.sqrt(1 / 3.0), r=a3_lift.r_over_R(y_eq),
                             evals=len(co.points), wall=wall, steps=a3_lift.BASE_STEPS))
            print("Re = %d, tau = %.2f (U_max %.3f, Mach %.3f): r/R = %.4f, %d lift runs of %d steps, %.0f s" % (
                re, tau, umax, rows[-1]["mach"], rows[-1]["r"], rows[-1]["evals"], rows[-1]["steps"], wall))
            sys.stdout.flush()
    a3_lift.BASE_STEPS = 20000
    for r in rows:   # the change from the lowest Mach number (tau 0.65) at the same Re
        r["change"] = r["r"] - next(x for x in rows if x["re"] == r["re"] and x["tau"] == 0.65)["r"]
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "mach.csv"), "w") as f:
        f.write("Re,tau,U_max_lattice,Mach,r_over_R,change_from_lowest_Mach,lift_runs,steps_per_run,wall_s\n")
        for r in rows:
            f.write("%d,%.2f,%.4f,%.3f,%.5f,%.5f,%d,%d,%.1f\n" % (r["re"], r["tau"], r["umax"], r["mach"], r["r"],
                                                                r["change"], r["evals"], r["steps"], r["wall"]))
    lines = ["| Re | tau | U_max [lattice] | Mach | r/R (zero lift) | change from tau = 0.65 | wall time [s] |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %d | %.2f | %.3f | %.3f | %.4f | %+.4f | %.0f |" % (r["re"], r["tau"], r["umax"], r["mach"],
                                                                       r["r"], r["change"], r["wall"]))
    with open(os.path.join(a.out, "mach.md"), "w") as f:
        f.write("# Mach number: the single-disk equilibrium at d = 6, D = 100 against tau\n\n"
                "`/usr/bin/python3 benchmarks/convergence/run_convergence.py --mach`; the same physical "
                "time per lift run (steps x (tau - 1/2) fixed).\n\n" + "\n".join(lines) + "\n")
    print("\n".join(lines))


def extrapolate(rows):
    """Richardson from the three resolutions of each series (ratio 2)."""
    for series in {r["series"] for r in rows}:
        s = sorted((r for r in rows if r["series"] == series), key=lambda r: r["d"])
        if len(s) < 3:
            for r in s:
                r["extrapolated"] = r["order"] = float("nan")
            continue
        f1, f2, f3 = s[-3]["r"], s[-2]["r"], s[-1]["r"]   # coarse .. fine
        num, den = f1 - f2, f2 - f3
        if den != 0 and num / den > 0:
            order = math.log(num / den) / math.log(2.0)
            ext = f3 - den / (2 ** order - 1)
        else:                    # not monotone: the finest value, order unknown
            order, ext = float("nan"), f3
        for r in s:
            r["extrapolated"], r["order"] = ext, order


def write(out, rows, re):
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "convergence.csv"), "w") as f:
        f.write("D_over_d,d,D_cells,Re,r_over_R,extrapolated,abs_error,observed_order,lift_runs,"
                "wall_s,lab_spread_CL,pinning_band_rR\n")
        for r in rows:
            f.write("%.1f,%d,%d,%d,%.5f,%.5f,%.5f,%.3f,%d,%.1f,%.3e,%.4f\n" % (
                r["series"], r["d"], r["D"], re, r["r"], r["extrapolated"], abs(r["r"] - r["extrapolated"]),
                r["order"], r["evals"], r["wall"], r["spread"], r["band"]))
    lines = ["| D/d | d | D | r/R (zero lift) | error against extrapolated | lift runs | wall time [s] "
             "| lab-frame spread of C_L | free-disk pinning band |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %.1f | %d | %d | %.4f | %.4f | %d | %.0f | %.1e | +/- %.3f |" % (
            r["series"], r["d"], r["D"], r["r"], abs(r["r"] - r["extrapolated"]), r["evals"], r["wall"],
            r["spread"], r["band"]))
    notes = []
    for series in sorted({r["series"] for r in rows}):
        r = next(x for x in rows if x["series"] == series)
        notes.append("D/d = %.1f: extrapolated r/R = %.4f, observed order %.2f." % (
            series, r["extrapolated"], r["order"]))
    with open(os.path.join(out, "convergence.md"), "w") as f:
        f.write("# Convergence of the single-disk equilibrium (Re = %d, tau = 1.1)\n\n" % re)
        f.write("`/usr/bin/python3 benchmarks/convergence/run_convergence.py`; zero of the co-moving lift "
                "(validation/a3_lift.py); the pinning band is half the laboratory-frame spread of the "
                "lift over six positions within a cell near the equilibrium, over the lift's slope "
                "there, in r/R.\n\n")
        f.write("\n".join(lines) + "\n\n" + "\n".join(notes) + "\n")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for series, mk in ((8.3, "o"), (16.7, "s")):
        s = sorted((r for r in rows if r["series"] == series), key=lambda r: r["d"])
        if not s:
            continue
        ax[0].errorbar([r["d"] for r in s], [r["r"] for r in s], yerr=[r["band"] for r in s], fmt=mk + "-",
                       capsize=4, label="D/d = %.1f (bars: free-disk pinning band)" % series)
        ax[1].loglog([r["d"] for r in s], [r["wall"] for r in s], mk + "-", label="D/d = %.1f" % series)
    ax[0].set_xscale("log", base=2); ax[0].set_xlabel("d [cells]"); ax[0].set_ylabel("r/R at zero lift")
    ax[0].legend(fontsize=8); ax[0].set_title("equilibrium against resolution, Re = %d" % re)
    ax[1].set_xlabel("d [cells]"); ax[1].set_ylabel("wall time of the lift runs [s]"); ax[1].legend(fontsize=8)
    fig.tight_layout(); fig.savefig(os.path.join(out, "convergence.png"), dpi=110)
    print("\n".join(lines)); print("\n".join(notes))


if __name__ == "__main__":
    main()
    if "--out" not in sys.argv:   # benchmarks/README.md's figures from the stored results
        subprocess.call([sys.executable, os.path.join(TOP, "scripts", "write_generated_docs.py")])
