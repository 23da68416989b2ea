"""Analysis of a study campaign (Liu & Wu, Sec. 3, Fig. 7-10, Eq. 24, 29-30).

Per case (from its LIGGGHTS particle dumps): <|y_r|>(t) and P_f(t), the
fraction of particles with |y_r| >= 1/2 (Eq. 24, y_r = (2y - D)/D); their
values at the end, averaged over the last quarter of the dumps (the spread
there is the quoted uncertainty); whether the run reached a steady state
(the drift of <|y_r|> over the last half, fitted as a line, is below 0.02
per 1e5 LBM steps, and that half spans at least 5e4 LBM steps); the area-fraction profile across the channel averaged
over the same window, disks split across bins by area (Fig. 8).

Across cases: the focusing number F_c = Re_0^m / phi^n and the fit
P_f = 1 - a exp(-b (log10 F_c)^c) (Eq. 29-30), with one-sigma errors, beside
the paper's m = 0.36, n = 2.33, a = 0.50, b = 0.01, c = 6.51.

Snapshots (Fig. 5-6): the last state of every case, particles over the
fluid's u_x / U_max,0, one grid of phi against Re_0 per D/d.

Writes results/study/PRESET/{report.md, cases.csv, fit.json,
fig5_snapshots_dD.png per d, fig7_yr.png, fig8_profiles.png, fig9_pf.png,
fig10_fc.png}.
"""
import argparse
import glob
import json
import math
import os
import re
import shutil
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(TOP, "examples", "dense_channel"))
from case_record import load_record, make_record, records_dir, save_record  # noqa: E402
from dense_snapshot import draw_snapshot, dumps_of, focusing_measures, last_fields, read_dump, read_ux  # noqa: E402
from packing_state import plug_state  # noqa: E402
from case_state import first_error  # noqa: E402
from focusing_fit import PAPER, fit_focusing, focusing_number, pf_law  # noqa: E402
from study_criteria import CLOSE_GAP, DRIFT_LIMIT, MIN_WINDOW  # noqa: E402
from study_preset import cases_of, load_preset  # noqa: E402
from study_channel import D_CELLS, DX, L_CELLS, LAMBDA, NU, uniform_pf  # noqa: E402
from study_report import write_report  # noqa: E402
from volume_fraction import area_fraction_profile  # noqa: E402


def analyse_case(folder, case):
    dumps = dumps_of(folder)
    if len(dumps) < 4:
        return None
    D = D_CELLS * DX
    t, yr_mean, pf = [], [], []
    frames = []
    for p in dumps:
        step, atoms = read_dump(p)
        t.append(step // LAMBDA)
        for series, value in zip((yr_mean, pf), focusing_measures(atoms["y"], D)):
            series.append(value)
        frames.append(atoms)
    t, yr_mean, pf = np.array(t), np.array(yr_mean), np.array(pf)
    last = slice(len(t) - max(2, len(t) // 4), len(t))
    half = slice(len(t) // 2, len(t))
    slope = np.polyfit(t[half], yr_mean[half], 1)[0] * 1e5
    profiles = [area_fraction_profile(a["y"], a["radius"], D, L_CELLS * DX, 20)[1] for a in frames[last]]
    with open(os.path.join(folder, "done.json")) as f:
        done = json.load(f)
    wall, wall_lower_bound = wall_of(folder, done)
    # The settings the case ran with (done.json) count, not the preset's of today.
    ran = {key: done[key] for key in ("frame", "coupling", "collision") if key in done}
    changed = [f"{key} {case[key]!r} in the preset, {value!r} in the run"
               for key, value in ran.items() if str(value) != str(case[key])]
    if changed:
        print(f"study_analysis.py: warning: {case['name']} ran with other settings than its preset's: "
              + "; ".join(changed))
    # How jammed the last dump is: disks in contact (overlapping in the DEM),
    # pairs nearly so, and the streamwise speed of the disks against U_max,0.
    plug = plug_state(frames[-1], L_CELLS * DX, CLOSE_GAP * DX, 1.5 * case["re0"] * NU / D)
    return dict(case, **ran, **plug, t=t, yr=yr_mean, pf_t=pf, pf=pf[last].mean(), pf_err=pf[last].std(),
                yr_end=yr_mean[last].mean(), drift=slope,
                steady=abs(slope) < DRIFT_LIMIT and t[-1] - t[len(t) // 2] >= MIN_WINDOW,
                profile=np.mean(profiles, axis=0), particles=len(frames[-1]["y"]),
                wall=wall, wall_lower_bound=wall_lower_bound, steps_run=int(t[-1]),
                steady_stop=done.get("steady_stop"),
                # The packing's (a run's first dump is its LBM step 0): where P_f and
                # <|y_r|> would stay if the disks did not migrate.
                pf_start=pf[0] if t[0] == 0 else None, yr_start=yr_mean[0] if t[0] == 0 else None)


def record_of_run(folder, case, records):
    """Analyses a finished case's run folder and saves its record (case_record.py)
    in `records`; returns the record as the analysis reads it, or None if the
    run left too few dumps. Fresh and archived cases go through the same
    record, so the report draws both alike."""
    r = analyse_case(folder, case)
    if r is None:
        return None
    step, atoms = read_dump(dumps_of(folder)[-1])
    fields, ux_over_umax, cell = last_fields(folder), None, None
    if fields:
        ux, cell, _ = read_ux(fields)
        ux_over_umax = ux / (1.5 * case["re0"] * NU / (D_CELLS * DX))
    path = os.path.join(records, case["name"] + ".json")
    save_record(path, make_record(r, atoms, step // LAMBDA, ux_over_umax, cell))
    return load_record(path)


LOOP_TIME = re.compile(r"^Loop time of ([0-9.eE+-]+) on", re.M)


def wall_of(folder, done):
    """(wall seconds, whether it is only a lower bound) of a finished case.

    The runner sums the wall time of all runs of a case (done.json's
    "resumed" key says it did). A case resumed by an older runner recorded
    its last run only: then the sum of LIGGGHTS' loop times over all its
    logs (log.until_*.lammps are the interrupted runs') is given instead, a
    lower bound (start-up and the unfinished window of each interrupted run
    are not in it).
    """
    wall = done.get("wall_seconds", float("nan"))
    earlier_logs = glob.glob(os.path.join(folder, "log.until_*.lammps"))
    if "resumed" in done or not earlier_logs:
        return wall, False
    loops = 0.0
    for path in earlier_logs + [os.path.join(folder, "log.lammps")]:
        try:
            with open(path) as f:
                loops += sum(float(x) for x in LOOP_TIME.findall(f.read()))
        except OSError:
            pass
    return max(wall, loops), True


def failure_of(folder):
    """' (failed: <the run's error>)' for a case whose run stopped with an error."""
    error = first_error(folder)
    if not error:
        return ""
    text = error.replace("ERROR: Fix lb/mbb: ", "").split(" (lower the")[0].split(" [DEM")[0]
    return f" (failed: {text.strip()})"


def legend_or_note(ax, fontsize):
    """The panel's legend, or a note that no case of it kept the curves drawn there."""
    if ax.get_legend_handles_labels()[1]:
        ax.legend(fontsize=fontsize)
    else:
        ax.text(0.5, 0.5, "no case with a time series", ha="center", va="center", transform=ax.transAxes,
                color="gray")


def plot_all(results, fit, out):
    """Fig. 7-10; Fig. 7 and 8 leave out the cases whose record has no time series."""
    with_series = [r for r in results if r.get("series")]
    re0s = sorted({r["re0"] for r in results})
    ds = sorted({r["d"] for r in results})
    # Fig. 7: <|y_r|>(t) at Re_0 = 40 (or the middle Re_0), per phi
    ref = 40 if 40 in re0s else re0s[len(re0s) // 2]
    fig, axes = plt.subplots(1, len(ds), figsize=(5.5 * len(ds), 4), squeeze=False)
    for ax, d in zip(axes[0], ds):
        for r in sorted((r for r in with_series if r["re0"] == ref and r["d"] == d), key=lambda r: r["phi"]):
            ax.plot(r["t"], r["yr"], label=f"phi = {r['phi']:.2f}")
        ax.set_xlabel("LBM step")
        ax.set_ylabel(r"$\langle |y_r| \rangle$")
        ax.set_title(f"Re_0 = {ref}, D/d = {D_CELLS / d:.1f}")
        legend_or_note(ax, 8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig7_yr.png"), dpi=110)
    # Fig. 8: area-fraction profiles, one panel per Re_0 (largest d)
    fig, axes = plt.subplots(1, len(re0s), figsize=(4.5 * len(re0s), 3.8), squeeze=False)
    centres = np.linspace(-1, 1, 21)
    centres = 0.5 * (centres[1:] + centres[:-1])
    for ax, re0 in zip(axes[0], re0s):
        for r in sorted((r for r in with_series if r["re0"] == re0 and r["d"] == ds[-1]), key=lambda r: r["phi"]):
            ax.plot(centres, r["profile"], "-o", ms=3, label=f"phi = {r['phi']:.2f}")
        ax.set_xlabel("$y_r$")
        ax.set_ylabel("local area fraction")
        ax.set_title(f"Re_0 = {re0}, D/d = {D_CELLS / ds[-1]:.1f}")
        legend_or_note(ax, 7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig8_profiles.png"), dpi=110)
    # Fig. 9: P_f against phi, per Re_0 and d, with the paper's fit (left),
    # and its change from the packing's P_f (right)
    fig, (ax, ax_moved) = plt.subplots(1, 2, figsize=(11, 4.2))
    phis = np.linspace(0.005, 0.55, 200)
    for k, re0 in enumerate(re0s):
        for d, mark in zip(ds, "os"):
            rs = sorted((r for r in results if r["re0"] == re0 and r["d"] == d), key=lambda r: r["phi"])
            ax.errorbar([r["phi"] for r in rs], [r["pf"] for r in rs], [r["pf_err"] for r in rs], fmt=mark + "-",
                        color=f"C{k}", label=f"Re_0 = {re0}, D/d = {D_CELLS / d:.1f}")
            rs = [r for r in rs if r.get("pf_start") is not None]
            ax_moved.plot([r["phi"] for r in rs], [r["pf"] - r["pf_start"] for r in rs], mark + "-", color=f"C{k}")
        ax.plot(phis, pf_law(focusing_number(re0, phis, PAPER["m"], PAPER["n"]), PAPER["a"], PAPER["b"],
                             PAPER["c"]), ":", color=f"C{k}", lw=1)
    for d, style in zip(ds, ("--", "-.")):
        ax.axhline(uniform_pf(d), color="gray", ls=style, lw=0.8)
    ax.set_xlabel("phi")
    ax.set_ylabel("$P_f$")
    ax.set_ylim(0, 1.05)
    ax.set_title("P_f (points: this study; dotted: the paper's Eq. 29-30;\n"
                 "gray: uniform centres, " + ", ".join(f"d = {d} {s}" for d, s in zip(ds, ("--", "-."))) + ")",
                 fontsize=9)
    ax.legend(fontsize=7)
    ax_moved.axhline(0.0, color="gray", lw=0.8)
    ax_moved.set_xlabel("phi")
    ax_moved.set_ylabel("$P_f - P_f(t = 0)$")
    ax_moved.set_title("migration: P_f against the packing's", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig9_pf.png"), dpi=110)
    # Fig. 10: P_f against F_c
    fig, ax = plt.subplots(figsize=(6, 4.2))
    m, n = (fit["m"], fit["n"]) if fit.get("status") == "fitted" else (PAPER["m"], PAPER["n"])
    fc = np.array([focusing_number(r["re0"], r["phi"], m, n) for r in results])
    ax.scatter(fc, [r["pf"] for r in results], c=[math.log10(r["re0"]) for r in results], cmap="viridis")
    grid = np.logspace(0, 6, 300)
    ax.plot(grid, pf_law(grid, PAPER["a"], PAPER["b"], PAPER["c"]), "k:", label="paper's fit")
    if fit.get("status") == "fitted":
        ax.plot(grid, pf_law(grid, fit["a"], fit["b"], fit["c"]), "C3-", label="fit to this study")
    ax.axvline(30, color="gray", lw=0.5)
    ax.axvline(300, color="gray", lw=0.5)
    ax.set_xscale("log")
    ax.set_xlabel(f"$F_c = Re_0^{{{m:.2f}}} / \\phi^{{{n:.2f}}}$")
    ax.set_ylabel("$P_f$")
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig10_fc.png"), dpi=110)


def plot_snapshots(preset, results, out):
    """Fig. 5-6: the last state of every case of the preset, particles over
    u_x / U_max,0 (from the cases' records), a grid of phi (rows) against
    Re_0 (columns) per d; cases not run yet, or whose record keeps no last
    state, are marked so, a d without any case is left out. Returns the
    files written."""
    written = []
    D, L = D_CELLS * DX, L_CELLS * DX
    phis, re0s = sorted(preset["phi"]), sorted(preset["re0"])
    # The first seed's case of each (phi, Re_0, d).
    by_key = {(r["phi"], r["re0"], r["d"]): r for r in results if r["seed"] == preset["seeds"][0]}
    for d in sorted(preset["d"], reverse=True):
        if not any(key[2] == d for key in by_key):
            continue  # no case of this d has run: no figure
        fig, axes = plt.subplots(len(phis), len(re0s), figsize=(4.2 * len(re0s), 1.15 * len(phis) + 0.9),
                                 squeeze=False)
        for i, phi in enumerate(phis):
            for j, re0 in enumerate(re0s):
                ax = axes[i][j]
                ax.set_xticks([])
                ax.set_yticks([])
                r = by_key.get((phi, re0, d))
                if r is None or "snapshot" not in r:
                    ax.text(0.5, 0.5, "not run" if r is None else "last state not kept", ha="center",
                            va="center", transform=ax.transAxes, color="gray")
                    ax.set_title(f"phi = {phi:.2f}, Re_0 = {re0:g}", fontsize=8)
                    continue
                snap = r["snapshot"]
                atoms = {k: np.array(snap[k]) for k in ("x", "y", "radius")}
                field = (r["field"]["ux_over_umax"], r["field"]["cell"]) if "field" in r else None
                draw_snapshot(ax, atoms, 1.5 * re0 * NU / D, D, length=L, field=field)
                ax.set_title(f"phi = {phi:.2f}, Re_0 = {re0:g}, LBM step {snap['step']}", fontsize=8)
        fig.suptitle(f"D/d = {D_CELLS / d:.1f}: particles over $u_x / U_{{max,0}}$ (0 dark - 1 bright), "
                     "the last state of each case", fontsize=10)
        fig.tight_layout()
        path = os.path.join(out, f"fig5_snapshots_d{d}.png")
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(os.path.basename(path))
    return written


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", required=True)
    a = ap.parse_args()
    preset = load_preset(a.preset)
    out = os.path.join(TOP, "results", "study", preset["name"])
    os.makedirs(os.path.join(out, "records"), exist_ok=True)
    records, archive = os.path.join(out, "records"), records_dir(TOP, preset["name"])
    results, missing = [], []
    for case in cases_of(preset):
        folder = os.path.join(out, case["name"])
        archived = os.path.join(archive, case["name"] + ".json")
        if os.path.exists(os.path.join(folder, "done.json")):
            r = record_of_run(folder, case, records)  # a run here: analysed afresh
        elif os.path.exists(archived):
            r = load_record(archived)  # run elsewhere: its record, kept with the report
            shutil.copy(archived, records)
        else:
            r = None
        (results.append(r) if r else missing.append(case["name"] + failure_of(folder)))
    if not results:
        raise SystemExit("study_analysis.py: no finished case to analyse")
    fit = fit_focusing(results)
    plot_all(results, fit, out)
    snapshots = plot_snapshots(preset, results, out)
    write_report(preset, results, missing, fit, out, snapshots)
    print(open(os.path.join(out, "report.md")).read())


if __name__ == "__main__":
    main()
