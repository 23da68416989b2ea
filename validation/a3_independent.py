"""A3 against an independent 2D result: one neutrally buoyant circular
cylinder migrating in plane Poiseuille flow (Pan & Glowinski 2002).

Reference. T.-W. Pan and R. Glowinski, "Direct simulation of the motion of
neutrally buoyant circular cylinders in plane Poiseuille flow", J. Comput.
Phys. 181 (2002): distributed-Lagrange-multiplier / fictitious-domain
finite elements. Set-up: channel of width W = 1 between two walls, periodic
along the flow with period L = W (a unit square), one cylinder of diameter
d = 0.25 W (D/d = 4), density equal to the fluid's (rho = 1), released at
rest at y0 = 0.4 W, the flow driven by a constant pressure gradient
(body force) dp, viscosity mu. Three cases, their Re as the reference labels
them, and the cylinder's final height y_eq / W:

    Re (reference)   dp           mu             y_eq / W   r/R = 1 - 2 y_eq/W
    12.78            1.763e-3     3.2498036e-3   0.2732     0.4536
    27.73            8.167e-4     1.5e-3         0.2725     0.4550
    96.74            2.337e-4     4.2834760e-4   0.2722     0.4556

Where the numbers come from: the public repository fradevita/FEN (a
Navier-Stokes / immersed-boundary code) reproduces this case as its test
`test/small_test/fsi/Pan_Eulerian` (commit 4e927b0, "full Pan test case
comparison with two additional Reynolds number"): Pan.f90 sets dp and mu of
the three cases (unit square, periodic along the flow, walls across, radius
0.125, start at (0.5, 0.4), the body force applied to the cylinder too);
postpro.py holds the reference steady heights x2c = 0.2732, 0.2725, 0.2722
(and angular velocities); reference.csv the three reference trajectories
(height against distance travelled, columns Re12.78, Re27.73, Re96.74),
which end at 0.2736, 0.2728, 0.2723. The repository NaokiHori/EllipsesInFlows
(docs/source/examples/case2: "Segre-Silberberg effect", comparison with
Pan & Glowinski 2002) runs the third case (its body force 2.337e-4 and
inverse viscosity 2334 are the same dp and 1/mu) and ships its reference
trajectory (data/PanGlowinski2002.dat), which ends at 0.27231: the same
number from a second, independent transcription. The paper itself was not
read here; its table or figure number is not known here.

Re. The deck's Re is U_mean D / nu of the particle-free channel (U_mean =
dp D^2 / (12 mu)); from the reference's dp and mu it is 13.91, 30.25,
106.07, which this case runs. The reference's labels are 0.919, 0.917,
0.912 of these (its own definition is not known here; the equilibria it
gives change by 0.001 in y/W over the whole range, so the labelling does
not matter for the check).

Runs: decks/in.migration with Lx 1.0 (the reference's period), D = 4 d,
y0 = 0.4 D, the fluid at rest at the start (as both reproductions), the
coupling that does not pin free disks (`exchange galilean
particle_boundary linear`, A3 migration), the lattice moving along the flow
at 0.7 U_max (`frame 0.7`; the disk near y/W = 0.27 moves at about 0.75
U_max, so it crosses the lattice at a few hundredths of U_max), `adaptive
yes` (no contact is expected: one DEM step per LBM step). tau per case such
that the lattice U_max is 0.06 at every resolution (Mach 0.10). The run
stops at a plateau (y/D moving less than 2e-4 over each of two windows of
20000 LBM steps), not before one viscous time D^2/nu, at most 6 (at the
lowest Re the reference needs about 40 W of travel, 2.6 viscous times).
The analysis takes a plateau as a least-squares drift of y/D over the
last two windows below 2e-4 per window (the deck's end-point test misses
a settled disk that wobbles by +/- 2e-4 D about its mean, as the d = 12
disk does at the lowest Re).
r/R = |2 y/D - 1| over the last window.

Error model (r/R; set before the runs, after one timing run of d = 12 at
Re 30.25 for 30000 LBM steps; 1 in y/W is 2 in r/R):
  - the reference: values to 4 digits (5e-5 in y/W); its own discretisation
    error is not known here: the table values and the ends of the
    transcribed trajectories differ by up to 4e-4 in y/W, taken 5 times:
    0.002 in y/W, 0.004 in r/R;
  - our resolution: A3's lift zero moved by 0.003 in r/R from d = 6 to 12
    and from 12 to 24 at D/d = 16.7 and 8.3 (validation/README.md); here
    the gap between disk and wall at equilibrium is 0.15 D (7 cells at
    d = 12), so twice that: 0.006 at d = 12, 0.003 at d = 24;
  - the frame: free disks on the lattice moving at 0.7 U_max ended within
    0.004 of the co-moving lift's zero (A3 migration): 0.004;
  - the Mach number: at U_max 0.06 lattice units, 0.002 (A3: the zero moved
    by less than 0.005 from U_max 0.3 to 0.075);
  - the plateau (2e-4 D per window) and the Re labelling (0.001 in y/W over
    a factor 7.6 in Re): 0.001;
  - channel length, walls, density ratio, start: the reference's: 0.
  Sum: 0.017 at d = 12, 0.014 at d = 24. Tolerance: 0.02 in r/R (0.01 in
  y/W) for every run. A lift that rose with Re as the paper's Fig. 15
  (0.55 -> 0.88) would miss by far more. At this blockage the equilibrium
  is not sensitive to much else (measured after the tolerance was set, by
  hand and in the reported variants, d = 12, Re 30.25): the paper's
  coupling in the laboratory frame moves r/R by -0.010, a channel of 2 D
  instead of D by -0.020, a disk of 14 cells instead of 12 (d/W 0.29
  instead of 0.25) by -0.015.

Checks:
  quick and full (d = 12, D = 48):
  - independent: r/R against the reference at each Re, within 0.02;
  - independent: the change of r/R from the lowest to the highest Re against
    the reference's (+0.002), within 0.01 (the errors above that do not
    depend on Re cancel; the frame and Mach terms do not: 0.004 + 0.002
    twice, rounded up);
  - consistency: every run reaches a plateau; the mirror release (y0 = 0.6 D,
    Re 30.25) ends on the other side at the same r/R within 0.005 (lattice,
    walls and release are mirror images at D = 48 cells, so only the order
    of floating-point operations differs; 0.005 is an eighth of a cell, and
    a disk held in a neighbouring one-cell well would be 0.04 off);
  full only:
  - independent: the same at d = 24 (D = 96), within 0.02;
  - consistency: d = 12 against d = 24 at each Re, within 0.01 (twice
    the resolution term at d = 12, rounded up);
  - consistency: the free d = 12 disk against the zero of the lift on a
    disk held at a height (decks/in.lift in the frame of the fluid there,
    the same channel, coupling and tau; 40000 LBM steps, scan 0.20 - 0.35 D
    and two regula-falsi steps, as a3_lift), within 0.01 (A3 migration's
    tolerance for the same comparison);
  - reported, not checked: d = 12, Re 30.25 in the laboratory frame, with
    the paper's coupling (standard exchange, staircase, laboratory frame),
    and in channels of 1.25 D (60 cells: the paper's 1.2 D is not a whole
    number of cells at D = 48) and 2 D.
  paper (comparison, not part of the verdict): Liu & Wu's A3 text says r/R
  rises with Re from 0.55 to 0.88 (Fig. 15, D/d = 8.3 and 16.7; 0.6 at
  Re = 50, Fig. 14a). Their D/d is not this case's; the comparison rows put
  the rise they state (more than 0.05 from the lowest to the highest Re, a
  tenth of theirs) and their range beside this case's result and the
  reference's.
Full mode also runs the three Re by the partially saturated cells (fix
lb/mbb coupling psm) in the laboratory frame, d = 12, against the same
reference with the same tolerance.
"""
import csv
import json
import os
import concurrent.futures

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import common
import a3_lift

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "decks", "in.migration")

# Pan & Glowinski (2002) via fradevita/FEN test/small_test/fsi/Pan_Eulerian
# (Pan.f90: dp, mu; postpro.py: x2c) and NaokiHori/EllipsesInFlows
# docs/source/examples/case2 (the third case; its trajectory ends at 0.27231).
PAN = [dict(label=12.78, dp=1.763e-3, mu=3.2498036e-3, y_eq=0.2732),
       dict(label=27.73, dp=8.167e-4, mu=1.5e-3, y_eq=0.2725),
       dict(label=96.74, dp=2.337e-4, mu=4.2834760e-4, y_eq=0.2722)]
for c in PAN:
    c["Re0"] = c["dp"] / (12.0 * c["mu"] ** 2)     # U_mean W / nu, W = 1, rho = 1
    c["rR"] = abs(1.0 - 2.0 * c["y_eq"])
TOL = 0.02              # r/R, every run (error model in the docstring)
TOL_TREND = 0.01        # r/R, change from the lowest to the highest Re
TOL_RES = 0.01          # r/R, d = 12 against d = 24
TOL_MIRROR = 0.005      # r/R, mirror release
LIFT_TOL = 0.01         # r/R, free disk against the held disk's lift zero (A3 migration's)
LIFT_STEPS = 40000      # LBM steps per held-disk lift at D = 48 (about one viscous time at Re 30)
LIFT_GRID = (20, 25, 30, 35)   # heights scanned, in % of D (the disk's radius is 12.5 %)
PAPER_RANGE = (0.55, 0.88)   # Liu & Wu A3 text (Fig. 15): r/R from 0.55 to 0.88 as Re rises
PAPER_RE50 = 0.6             # Fig. 14a, Re = 50
PAPER_RISE = 0.05            # a tenth of 0.55 -> 0.88: "rises" in the comparison row
U_MAX = 0.06                 # lattice U_max of every run (Mach 0.10)
WINDOW, EPS = 20000, 2e-4
FRAME = 0.7
GALILEAN = (("exchange", "galilean"), ("boundary", "linear"), ("frame", FRAME))
PSM = (("method", "psm"),)   # partially saturated cells, laboratory frame


def tau_for(Re0, Dc):
    """tau such that U_max = 1.5 Re nu / D is U_MAX lattice units."""
    nu = U_MAX * Dc / (1.5 * Re0)
    return 0.5 + 3.0 * nu


def run(a, out, d, Re0, y0=40, Lx=1.0, coupling=GALILEAN, extra=()):
    """One free-disk run; returns a dict of its result (raises on a failed run)."""
    Dc = 4 * d
    tau = tau_for(Re0, Dc)
    nu = (tau - 0.5) / 3.0
    tv = Dc ** 2 / nu                     # viscous time, LBM steps
    v = dict(d=d, Dc=Dc, Lx=Lx, y0=y0, Re="%.4f" % Re0, tau="%.6f" % tau, adaptive="yes",
             window=WINDOW, stop_eps=EPS, min_steps=int(tv), max_steps=int(6 * tv), out="trajectory.txt")
    v.update(dict(coupling))
    v.update(dict(extra))
    tag = "d%d_Re%.2f_y%d_Lx%g" % (d, Re0, y0, Lx) + "".join("_%s%s" % kv for kv in tuple(coupling) + tuple(extra))
    wd = os.path.join(out, "runs", tag)
    _, wall = common.run_lbdem(a.lbdem, DECK, wd, v, "a3 done", a.reuse)
    data = np.loadtxt(os.path.join(wd, "trajectory.txt"), comments="#", ndmin=2)
    if data.shape[0] < 10 or not np.all(np.isfinite(data)):
        raise common.RunError("trajectory incomplete or not finite in %s" % wd)
    t, y, ux = data[:, 0], data[:, 1], data[:, 2]
    end = t[-1]
    # Plateau: the least-squares drift of y/D over the last two windows is
    # less than EPS per window (a fit, not the end points: at the lowest Re
    # the settled disk wobbles by +/- 2e-4 D, 0.01 cell, about its mean).
    sel = t > end - 2 * WINDOW
    d1 = abs(np.polyfit(t[sel], y[sel], 1)[0]) * WINDOW if end >= 2 * WINDOW and sel.sum() > 4 else float("nan")
    conv = end >= tv and d1 < EPS
    last = t >= end - WINDOW
    frame = float(dict(v).get("frame", 0.0))
    umax = 1.5 * Re0 * nu / Dc
    return dict(d=d, Dc=Dc, Re0=Re0, y0=y0, Lx=Lx, tag=tag, tau=tau, conv=conv, steps=int(end),
                y=float(np.mean(y[last])), rR=float(abs(2 * np.mean(y[last]) - 1)), drift=d1,
                crossing=float(np.mean(ux[last]) / umax - frame), wall=wall,
                travel=float(np.trapz(ux, t) / Dc), traj=(t, y, ux / Dc))


def main():
    a = common.parse_args()
    out = os.path.join(a.out, "a3_independent")
    res = common.Result("a3_independent", "A3 single disk against an independent DNS (Pan & Glowinski 2002)", out)
    workers = max(1, min(2, os.cpu_count() or 1))
    jobs = [("main", 12, c["Re0"], 40, 1.0, GALILEAN, ()) for c in PAN]
    jobs += [("mirror", 12, PAN[1]["Re0"], 60, 1.0, GALILEAN, ())]
    if a.mode == "full":
        jobs += [("main", 24, c["Re0"], 40, 1.0, GALILEAN, ()) for c in PAN]
        jobs += [("laboratory frame", 12, PAN[1]["Re0"], 40, 1.0, GALILEAN[:2], ()),
                 ("paper's coupling, laboratory frame", 12, PAN[1]["Re0"], 40, 1.0, (), ()),
                 ("channel 1.25 D", 12, PAN[1]["Re0"], 40, 1.25, GALILEAN, ()),
                 ("channel 2 D", 12, PAN[1]["Re0"], 40, 2.0, GALILEAN, ())]
        jobs += [("psm", 12, c["Re0"], 40, 1.0, PSM, ()) for c in PAN]

    def one(job):
        kind, d, Re0, y0, Lx, coupling, extra = job
        try:
            return job, run(a, out, d, Re0, y0, Lx, coupling, extra)
        except common.RunError as e:
            return job, e
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:
        done = list(pool.map(one, jobs))
    results = {}
    for job, r in done:
        kind, d, Re0 = job[:3]
        if isinstance(r, Exception):
            res.fail("%s: d = %d, Re = %.2f run" % (kind, d, Re0), str(r))
            continue
        results[(kind, d, round(Re0, 2))] = r
        print("  [%s] d=%d D=%d Re=%.2f y0=%d Lx=%g: %s r/R = %.4f (y/D %.4f) after %d steps, crossing the "
              "lattice at %+.4f U_max, %.0f s" % (kind, d, r["Dc"], Re0, r["y0"], r["Lx"],
                                                 "plateau" if r["conv"] else "NOT CONVERGED",
                                                 r["rR"], r["y"], r["steps"], r["crossing"], r["wall"]))

    ds = (12, 24) if a.mode == "full" else (12,)
    main_runs = [r for (k, _, _), r in results.items() if k in ("main", "mirror")]
    conv = [r for r in main_runs if r["conv"]]
    res.check("every run reaches a plateau (d = %s)" % " and ".join(map(str, ds)),
              "%d of %d" % (len(conv), len(main_runs)), "all", "-",
              bool(main_runs) and len(conv) == len(main_runs) == len([j for j in jobs if j[0] in ("main", "mirror")]),
              "drift of y/D (least squares over the last two windows) below %g per window of %d LBM steps, after one viscous time"
              % (EPS, WINDOW), kind="consistency", model="no tolerance: the plateau criterion")
    for d in ds:
        for c in PAN:
            r = results.get(("main", d, round(c["Re0"], 2)))
            if not r or not r["conv"]:
                res.fail("d = %d, Re = %.2f: r/R against Pan & Glowinski" % (d, c["Re0"]), "no converged run")
                continue
            res.check("d = %d (D = %d, D/d = 4, L = D), Re = %.2f (reference's label %.2f): r/R against "
                      "Pan & Glowinski 2002" % (d, 4 * d, c["Re0"], c["label"]),
                      "%.4f (y/D %.4f)" % (r["rR"], r["y"]), "%.4f (y/W %.4f)" % (c["rR"], c["y_eq"]),
                      "%g" % TOL, abs(r["rR"] - c["rR"]) < TOL,
                      "difference %+.4f; crossing the lattice at %+.3f U_max" % (r["rR"] - c["rR"], r["crossing"]),
                      model="docstring: reference 0.004 + resolution %s + frame 0.004 + Mach 0.002 + Re 0.001 "
                            "= %s, rounded up" % (("0.006", "0.017") if d == 12 else ("0.003", "0.014")))
        lo, hi = results.get(("main", d, round(PAN[0]["Re0"], 2))), results.get(("main", d, round(PAN[-1]["Re0"], 2)))
        ref_change = PAN[-1]["rR"] - PAN[0]["rR"]
        if lo and hi and lo["conv"] and hi["conv"]:
            change = hi["rR"] - lo["rR"]
            res.check("d = %d: change of r/R from Re = %.2f to %.2f against the reference's" % (
                d, PAN[0]["Re0"], PAN[-1]["Re0"]), "%+.4f" % change, "%+.4f" % ref_change, "%g" % TOL_TREND,
                abs(change - ref_change) < TOL_TREND,
                model="the Re-dependent terms, frame 0.004 + Mach 0.002, twice, rounded up")
            res.check("d = %d: the paper's trend, r/R rising with Re (Fig. 15: 0.55 -> 0.88 over Re 10 - 100, "
                      "at D/d = 8.3 and 16.7)" % d, "%+.4f (Pan & Glowinski %+.4f)" % (change, ref_change),
                      "> %+.2f" % PAPER_RISE, "-", change > PAPER_RISE, kind="paper")
            inside = all(PAPER_RANGE[0] - 0.05 <= results[("main", d, round(c["Re0"], 2))]["rR"] <= PAPER_RANGE[1] + 0.05
                         for c in PAN)
            res.check("d = %d: r/R within the paper's Fig. 15 range (D/d = 8.3 and 16.7)" % d,
                      "%.4f - %.4f (Pan & Glowinski %.4f - %.4f)" % (
                          min(lo["rR"], hi["rR"]), max(lo["rR"], hi["rR"]), PAN[0]["rR"], PAN[-1]["rR"]),
                      "%.2f - %.2f" % PAPER_RANGE, "0.05", inside, kind="paper")
        else:
            res.fail("d = %d: change of r/R with Re" % d, "no converged run at the lowest or highest Re")
    # The partially saturated cells (coupling psm) in the laboratory frame:
    # the same reference and error model (their frame term, measured in
    # frame_lift.py, is below the bounce-back coupling's).
    for c in PAN if a.mode == "full" else []:
        r = results.get(("psm", 12, round(c["Re0"], 2)))
        if not r or not r["conv"]:
            res.fail("psm, d = 12, Re = %.2f: r/R against Pan & Glowinski" % c["Re0"], "no converged run")
            continue
        res.check("psm (partially saturated cells, laboratory frame), d = 12, Re = %.2f: r/R against Pan & "
                  "Glowinski 2002" % c["Re0"], "%.4f (y/D %.4f)" % (r["rR"], r["y"]),
                  "%.4f (y/W %.4f)" % (c["rR"], c["y_eq"]), "%g" % TOL, abs(r["rR"] - c["rR"]) < TOL,
                  "difference %+.4f; bounce-back coupling at frame %.1f: %s; %.0f s" % (
                      r["rR"] - c["rR"], FRAME,
                      "%+.4f" % (results[("main", 12, round(c["Re0"], 2))]["rR"] - c["rR"])
                      if ("main", 12, round(c["Re0"], 2)) in results else "-", r["wall"]),
                  model="as the bounce-back coupling's at d = 12: reference 0.004 + resolution 0.006 + frame "
                        "0.004 + Mach 0.002 + Re 0.001, rounded up")
    m, p = results.get(("mirror", 12, round(PAN[1]["Re0"], 2))), results.get(("main", 12, round(PAN[1]["Re0"], 2)))
    if m and p and m["conv"] and p["conv"]:
        res.check("mirror release y0 = 0.6 D against 0.4 D (d = 12, Re = %.2f): r/R, opposite sides" % PAN[1]["Re0"],
                  "%.4f / %.4f (y/D %.4f / %.4f)" % (m["rR"], p["rR"], m["y"], p["y"]), "equal", "%g" % TOL_MIRROR,
                  abs(m["rR"] - p["rR"]) < TOL_MIRROR and (m["y"] - 0.5) * (p["y"] - 0.5) < 0, kind="consistency",
                  model="lattice, walls and release are mirror images (D = 48 cells): only the order of "
                        "floating-point operations differs; an eighth of a cell (a neighbouring one-cell well: 0.04)")
    else:
        res.fail("mirror release", "no converged pair")
    if a.mode == "full":
        for c in PAN:
            r12, r24 = (results.get(("main", d, round(c["Re0"], 2))) for d in (12, 24))
            if r12 and r24 and r12["conv"] and r24["conv"]:
                res.check("resolution, Re = %.2f: r/R at d = 12 against d = 24" % c["Re0"],
                          "%.4f / %.4f" % (r12["rR"], r24["rR"]), "equal", "%g" % TOL_RES,
                          abs(r12["rR"] - r24["rR"]) < TOL_RES, kind="consistency",
                          model="twice the resolution term at d = 12 (0.006), rounded up")
            else:
                res.fail("resolution, Re = %.2f" % c["Re0"], "no converged pair")

    lift_rows = []
    if a.mode == "full":
        lift_rows = lift_zeros(a, out, res, results, workers)

    write_tables(out, res, results, lift_rows)
    plot(out, res, results, a.out)
    res.note("Reference: Pan & Glowinski (2002, J. Comput. Phys. 181), as transcribed by the tests of "
             "fradevita/FEN (test/small_test/fsi/Pan_Eulerian: Pan.f90, postpro.py, reference.csv) and "
             "NaokiHori/EllipsesInFlows (docs/source/examples/case2). D/d = 4, channel period L = W, "
             "neutrally buoyant, released at rest at 0.4 W in fluid at rest. Re = U_mean D / nu of the "
             "particle-free channel from the reference's pressure gradient and viscosity (the reference's "
             "own labels 12.78, 27.73, 96.74 beside). Runs: decks/in.migration, `exchange galilean "
             "particle_boundary linear`, the lattice moving at %g U_max, adaptive sub-cycle, lattice U_max "
             "%g. Tolerances and their error model: a3_independent.py." % (FRAME, U_MAX))
    return 0 if res.write() else 1


def lift_zeros(a, out, res, results, workers):
    """The same equilibria from the other route: the zero of the lift on a
    disk held at a height (decks/in.lift, co-moving frame, the same coupling,
    channel and tau; LIFT_STEPS, the lift averaged over the second half),
    against the free disk (d = 12), within LIFT_TOL."""
    lifts = {}
    for c in PAN:
        Dc = 48
        extra = dict(Lx=1.0, tau="%.6f" % tau_for(c["Re0"], Dc), exchange="galilean", boundary="linear",
                     steps=LIFT_STEPS)
        lifts[round(c["Re0"], 2)] = a3_lift.Lift(a, out, 12, Dc, round(c["Re0"], 4), 1, extra)
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:
        found = dict(pool.map(lambda k: (k, _zero(lifts[k])), list(lifts)))
    rows = []
    for Re0, z in sorted(found.items()):
        free = results.get(("main", 12, Re0))
        if isinstance(z, Exception) or not np.isfinite(z[0]):
            res.fail("d = 12, Re = %.2f: zero of the held disk's lift" % Re0, str(z) if isinstance(z, Exception)
                     else "no sign change in y/D = %s" % (LIFT_GRID,))
            continue
        rz = a3_lift.r_over_R(z[0])
        rows.append((Re0, rz, z[1]))
        if free and free["conv"]:
            res.check("d = 12, Re = %.2f: free disk against the zero of the held disk's lift (co-moving frame)" % Re0,
                      "%.4f / %.4f" % (free["rR"], rz), "equal", "%g" % LIFT_TOL, abs(free["rR"] - rz) < LIFT_TOL,
                      "lift slope %.2e per 1 %% of D" % z[1], kind="consistency",
                      model="A3 migration's: the laboratory-frame error at the disk's lattice speed, 0.006")
    return rows


def _zero(lift):
    try:
        return a3_lift.equilibrium(lift, grid=LIFT_GRID)
    except common.RunError as e:
        return e


def write_tables(out, res, results, lift_rows=()):
    rows = sorted(results.items(), key=lambda kv: (kv[0][0] != "main", kv[0][0], kv[0][1], kv[0][2]))
    with open(os.path.join(out, "a3_independent.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "d", "D_cells", "Lx_over_D", "Re", "y0_over_D", "tau", "converged", "r_over_R",
                    "y_over_D", "lbm_steps", "drift_last_window", "crossing_over_umax", "travel_over_D", "wall_s"])
        for (kind, d, Re0), r in rows:
            w.writerow([kind, d, r["Dc"], r["Lx"], "%.2f" % Re0, r["y0"] / 100.0, "%.4f" % r["tau"], int(r["conv"]),
                        "%.5f" % r["rR"], "%.5f" % r["y"], r["steps"], "%.1e" % r["drift"],
                        "%+.4f" % r["crossing"], "%.1f" % r["travel"], "%.1f" % r["wall"]])
        for Re0, rz, slope in lift_rows:
            w.writerow(["lift zero (held disk, co-moving)", 12, 48, 1.0, "%.2f" % Re0, "", "", 1, "%.5f" % rz,
                        "%.5f" % ((1 - rz) / 2), "", "", "", "", ""])
    ref = {round(c["Re0"], 2): c for c in PAN}
    lines = ["| run | d | D | L/D | Re | plateau | r/R | Pan & Glowinski | difference | steps | across the lattice [U_max] | run [s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for (kind, d, Re0), r in rows:
        c = ref.get(Re0)
        lines.append("| %s | %d | %d | %g | %.2f | %s | %.4f | %.4f | %+.4f | %d | %+.4f | %.0f |" % (
            kind, d, r["Dc"], r["Lx"], Re0, "yes" if r["conv"] else "**no**", r["rR"], c["rR"],
            r["rR"] - c["rR"], r["steps"], r["crossing"], r["wall"]))
    res.note("\n".join(lines))


def plot(out, res, results, report_dir):
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.4))
    for (kind, d, Re0), r in sorted(results.items()):
        if kind == "main" and Re0 == round(PAN[1]["Re0"], 2):
            t, y, x = r["traj"]
            ax[0].plot(np.cumsum(np.r_[0, np.diff(t) * 0.5 * (x[1:] + x[:-1])]), y, label="lbdem d = %d" % d)
    ax[0].axhline(PAN[1]["y_eq"], c="k", ls=":", lw=1)
    ax[0].set_xlim(0, 50); ax[0].set_ylim(0.25, 0.43)
    ax[0].set_xlabel("distance travelled / W"); ax[0].set_ylabel("y / W")
    ax[0].set_title("D/d = 4, L = W, Re = %.2f: trajectory" % PAN[1]["Re0"], fontsize=9)
    ax[0].legend(fontsize=7)
    for d, mk in ((12, "o"), (24, "s")):
        pts = sorted((Re0, r["rR"]) for (kind, dd, Re0), r in results.items() if kind == "main" and dd == d and r["conv"])
        if pts:
            ax[1].plot(*zip(*pts), mk + "-", mfc="none", label="lbdem, D/d = 4, d = %d" % d)
    ax[1].errorbar([c["Re0"] for c in PAN], [c["rR"] for c in PAN], yerr=TOL, fmt="k*", ms=9, capsize=3,
                   label="Pan & Glowinski 2002, D/d = 4 (bars: tolerance)")
    zeros = os.path.join(report_dir, "a3_lift", "lift_zeros.json")
    if not os.path.exists(zeros):
        zeros = os.path.join(HERE, "report", "a3_lift", "lift_zeros.json")
    if os.path.exists(zeros):
        z = json.load(open(zeros))
        for d, mk in ((6, "v"), (12, "^")):
            pts = sorted((p["Re"], p["r_over_R"]) for p in z if p["d"] == d)
            if pts:
                ax[1].plot(*zip(*pts), mk + "--", c="gray", mfc="none",
                           label="lbdem lift zero, paper's channel, D/d = %.1f (a3_lift)" % (100.0 / d))
    ax[1].plot([10, 100], PAPER_RANGE, "-", c="orange", lw=3, alpha=0.6,
               label="paper's claim: 0.55 -> 0.88 (Fig. 15 text, D/d = 8.3, 16.7)")
    ax[1].plot([50], [PAPER_RE50], "*", c="orange", ms=11, label="paper Fig. 14a (Re 50, D/d = 16.7)")
    ax[1].set_ylim(0.3, 1.0); ax[1].set_xlabel("Re = U_mean D / nu (particle-free channel)")
    ax[1].set_ylabel("r / R = |2 y - D| / D")
    ax[1].set_title("equilibrium against Re", fontsize=9); ax[1].legend(fontsize=6.5, loc="upper left")
    fig.tight_layout(); fig.savefig(os.path.join(out, "a3_independent.png"), dpi=110)
    res.figure("a3_independent/a3_independent.png",
               "Left: height against distance travelled, D/d = 4, L = W, Re = %.2f (dotted: Pan & Glowinski's "
               "equilibrium). Right: the equilibrium "
               "r/R against Re: this case's runs and Pan & Glowinski's values at D/d = 4, the lift zeros of "
               "a3_lift in the paper's channel (D/d = 8.3, 16.7), and the paper's stated rise." % PAN[1]["Re0"])


if __name__ == "__main__":
    raise SystemExit(main())
