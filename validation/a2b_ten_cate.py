"""A2b: a sphere settling onto the bottom of a closed box (ten Cate et al.
2002, Phys. Fluids 14, 4012; Liu & Wu Appendix A2, Fig. 13).

Box 100 x 100 x 160 mm, walls on all faces; sphere d = 15 mm, rho_p = 1120,
released at rest with its centre 120 mm + d/2 above the bottom; dx = 2 mm
(d = 7.5 cells, as the paper). Four silicone oils (ten Cate's Table 1):
    E1 rho_f 970, mu 0.373: Re 1.5,  u_max 0.038 m/s
    E2       965,    0.212:    4.1,        0.060
    E3       962,    0.113:   11.6,        0.091
    E4       960,    0.058:   31.9,        0.128
Reference: the experiment's maximum settling velocity u_max.
Tolerance: 10 %: at d = 7.5 cells the staircase sphere's hydrodynamic radius
is uncertain by about a third of a cell, 5 % of the drag, and the walls
(half-way bounce-back) add a similar uncertainty to the wall retardation.
Measured: u_max is the largest running mean of the settling velocity over
SMOOTH = 0.05 s, one period of the box's slowest acoustic mode (2 H / c_s,
c_s = dx / (sqrt(3) dt) = 7.2 m/s): the fluid starts at uniform density,
and setting up its hydrostatic pressure rings the closed box; the raw
velocity carries that ringing (+/- 0.026 m/s on a neutrally buoyant sphere).
Also checked: the sphere ends near the bottom (|gap| < 1 mm = dx / 2)
without a blow-up. u_max is taken while the gap exceeds the radius (ten
Cate's maximum is reached far from the wall); the raw velocity peak during
the impact is reported beside it. dt_LBM = 1.6e-4 s for every oil: the fluid's weight is
held by its resolved hydrostatic pressure, whose density change over the box,
3 g dt^2 / dx * 80 cells, must stay small (3 %); tau = 0.5 + 3 nu dt / dx^2
is then 0.546 (E1) to 0.507 (E4), and TRT (magic 3/16) keeps that stable.
(With tau near 1, dt = 1.7e-3 s, the hydrostatic density would change by
350 % and the run blows up within 100 steps.)
Full mode also runs the fast configuration: the fluid weightless and the
sphere given its buoyancy (fix lb/mbb fluid_weight no: exact for the
hydrostatic part, and the box no longer rings), dt_LBM from tau = 0.8
unless the experiment's u_max would exceed 0.05 lattice units (E1 1.04 ms,
E2 1.67 ms, E3 1.10 ms, E4 0.78 ms: 4.9 to 10 times the paper's 1.6e-4 s),
TRT, the Galilean-invariant exchange and the interpolated surface; judged
against the same reference and tolerance, with its run time beside the
others'.
Full mode runs three more variants of every oil: the paper's resolution with the
particle-wall lubrication (Eq. 21-22), the same without it, and d = 15
cells (dx = 1 mm, dt = 8e-5 s: the same lattice gravity and Mach number,
tau - 1/2 doubled) with it. Each is checked against the experiment's u_max
with the same tolerance. Lubrication acts within lub_cutoff = 1 dx of the
wall, after u_max: the check there is that it slows the last approach, the
0.05 s mean velocity when the gap closes through dx / 4 being lower with it
than without (the difference is reported).
"""
import csv
import os

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import common

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "decks", "in.ten_cate")
OILS = [("E1", 970, 0.373, 1.5, 0.038), ("E2", 965, 0.212, 4.1, 0.060),
        ("E3", 962, 0.113, 11.6, 0.091), ("E4", 960, 0.058, 31.9, 0.128)]
CSV_INTERVAL = 1.6e-3    # [s] sampling of a2b_trajectories.csv
# (label, run-folder suffix, dx [m], dt_LBM [s] or None for tau = FAST_TAU,
# lubrication, more deck variables); the first is the paper's.
FAST_TAU = 0.8
FAST_LATTICE_SPEED = 0.05    # the experiment's u_max in lattice units, at most
FAST = dict(weight="no", coupling="exchange galilean particle_boundary linear")
VARIANTS = [("d = 7.5 cells", "", 2e-3, 1.6e-4, "yes", {}),
            ("d = 7.5 cells, no lubrication", "_nolub", 2e-3, 1.6e-4, "no", {}),
            ("d = 15 cells", "_d15", 1e-3, 8e-5, "yes", {}),
            ("d = 7.5 cells, weightless fluid, long dt_LBM", "_fast", 2e-3, None, "yes", FAST)]
TOL = 0.10
SMOOTH = 0.05
RADIUS = 7.5e-3


def smoothed(t, w):
    """The SMOOTH-second running mean of w and the number of samples it spans."""
    n = max(1, int(round(SMOOTH / np.median(np.diff(t)))))
    return np.convolve(w, np.ones(n) / n, mode="valid"), n


def speed_at_gap(gap, w, t, at):
    """Settling speed (SMOOTH-second mean) when the gap first falls below `at`."""
    wm, n = smoothed(t, w)
    below = np.nonzero(gap[n - 1:] < at)[0]
    return -wm[below[0]] if below.size else float("nan")


def run_variant(a, res, out, variant, oil):
    """Runs (or reuses) one oil in one variant; returns its row and trajectory, or None."""
    label, suffix, dx, dt, lub, extra = variant
    name, rho, mu, re_exp, u_exp = oil
    if dt is None:  # tau = FAST_TAU, dt = (tau - 1/2) dx^2 / (3 nu), unless that is too fast on the lattice
        dt = min((FAST_TAU - 0.5) * dx ** 2 / (3 * mu / rho), FAST_LATTICE_SPEED * dx / u_exp)
    tau = 0.5 + 3 * (mu / rho) * dt / dx ** 2
    t_end = 1.3 * 0.12 / u_exp + 0.3           # past the arrival at the bottom
    wd = os.path.join(out, "runs", name + suffix)
    tag = "%s, %s" % (name, label)
    try:
        _, wall = common.run_lbdem(a.lbdem, DECK, wd, dict(rho_f=rho, mu=mu, dt=dt, dx=dx, lub=lub,
                                   t_end=t_end, out="trajectory.txt", **extra), "a2b done", a.reuse)
        data = np.loadtxt(os.path.join(wd, "trajectory.txt"), comments="#", ndmin=2)
        if data.shape[0] < 10 or not np.all(np.isfinite(data)):
            raise RuntimeError("trajectory incomplete or not finite")
    except Exception as e:
        res.fail("%s run" % tag, str(e))
        return None
    t, gap, w = data[:, 0], data[:, 1], data[:, 2]
    wm, n = smoothed(t, w)
    umax = -wm[gap[n - 1:] > RADIUS].min()     # before the last radius above the wall
    spike = -w[gap < RADIUS].min() if np.any(gap < RADIUS) else float("nan")
    re = rho * umax * 2 * RADIUS / mu
    res.check("%s: u_max / experiment" % tag, "%.4f" % (umax / u_exp), "1", "%g" % TOL,
              abs(umax / u_exp - 1) < TOL, "u_max = %.4f m/s, experiment %.3f; Re %.1f (experiment %.1f); tau %.3f"
              % (umax, u_exp, re, re_exp, tau) + "; raw peak at the impact %.3f m/s" % spike)
    res.check("%s: at the bottom at t = %.2f s (gap)" % (tag, t[-1]), "%.2e m" % gap[-1],
              "0", "1e-3 m", abs(gap[-1]) < 1e-3)   # a Hertz overlap is a negative gap
    row = (name, label, rho, mu, tau, umax, u_exp, umax / u_exp, re, re_exp, gap[-1], wall)
    return row, (t, gap, w, u_exp)


def check_lubrication(res, traj):
    """Per oil with both d = 7.5 runs: lubrication slows the last approach."""
    with_lub, without = VARIANTS[0][0], VARIANTS[1][0]
    dx = VARIANTS[0][2]
    for name, *_ in OILS:
        if (name, with_lub) not in traj or (name, without) not in traj:
            continue
        v_on, v_off = (speed_at_gap(traj[(name, v)][1], traj[(name, v)][2], traj[(name, v)][0], dx / 4)
                       for v in (with_lub, without))
        res.check("%s: lubrication slows the approach (speed at gap dx/4, with / without)" % name,
                  "%.3f" % (v_on / v_off), "< 1", "-", v_on < v_off,
                  "%.4f / %.4f m/s (0.05 s means)" % (v_on, v_off))


def plot_fig13(res, out, traj):
    """Fig. 13 analogue at the paper's resolution: trajectory and settling velocity per oil."""
    paper = VARIANTS[0][0]
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for (name, label), (t, gap, w, u_exp) in traj.items():
        if label != paper:
            continue
        l, = ax[0].plot(t, gap * 1e3 + 1e3 * RADIUS, label=name)
        ax[1].plot(t, -w, c=l.get_color(), lw=0.5, alpha=0.5)
        wm, n = smoothed(t, w)
        ax[1].plot(t[n - 1:], -wm, c=l.get_color(), label=name)
        ax[1].axhline(u_exp, c=l.get_color(), ls=":", lw=0.8)
    ax[0].set_xlabel("t [s]"); ax[0].set_ylabel("centre height above the bottom [mm]")
    ax[0].set_title("(a) trajectory"); ax[0].legend(fontsize=8)
    ax[1].set_xlabel("t [s]"); ax[1].set_ylabel("settling velocity [m/s]")
    ax[1].set_title("(b) velocity: raw, 0.05 s mean; dotted: experiment", fontsize=10); ax[1].legend(fontsize=8)
    fig.tight_layout(); fig.savefig(os.path.join(out, "a2b_ten_cate.png"), dpi=110)
    res.figure("a2b_ten_cate/a2b_ten_cate.png", "Fig. 13 analogue (d = 7.5 cells, lubrication): trajectory and "
               "settling velocity; dotted lines the experiment's maximum velocity.")


def plot_variants(res, out, traj):
    """Per oil: the 0.05 s mean velocity of every variant against time, and the last 5 mm of the approach."""
    names = [n for n, *_ in OILS if any(key[0] == n for key in traj)]
    fig, ax = plt.subplots(2, len(names), figsize=(3.6 * len(names), 6.4), squeeze=False)
    for k, name in enumerate(names):
        for label, *_ in VARIANTS:
            if (name, label) not in traj:
                continue
            t, gap, w, u_exp = traj[(name, label)]
            wm, n = smoothed(t, w)
            ax[0][k].plot(t[n - 1:], -wm, lw=1, label=label)
            near = gap < 5e-3
            ax[1][k].plot(gap[near] * 1e3, -w[near], lw=0.8, label=label)
        ax[0][k].axhline(traj[next(key for key in traj if key[0] == name)][3], c="k", ls=":", lw=0.8)
        ax[0][k].set_title(name); ax[0][k].set_xlabel("t [s]")
        ax[1][k].set_xlabel("gap [mm]"); ax[1][k].invert_xaxis()
    ax[0][0].set_ylabel("settling velocity (0.05 s mean) [m/s]"); ax[1][0].set_ylabel("raw velocity [m/s]")
    ax[0][0].legend(fontsize=7)
    fig.tight_layout(); fig.savefig(os.path.join(out, "a2b_variants.png"), dpi=100)
    res.figure("a2b_ten_cate/a2b_variants.png", "Resolution and lubrication: the settling velocity of each "
               "variant (top; dotted: the experiment's maximum) and the last 5 mm of the approach (bottom).")


def main():
    a = common.parse_args()
    out = os.path.join(a.out, "a2b_ten_cate")
    res = common.Result("a2b_ten_cate", "A2b sphere settling onto a wall (ten Cate et al. 2002, Fig. 13)", out)
    variants, oils = (VARIANTS, OILS) if a.mode == "full" else (VARIANTS[:1], OILS[:1])
    # A2B_VARIANTS=_fast,_d15 (run-folder suffixes; "paper" for the first) re-runs some of them only.
    chosen = os.environ.get("A2B_VARIANTS")
    if chosen:
        keep = [x if x != "paper" else "" for x in chosen.split(",")]
        variants = [v for v in variants if v[1] in keep]
    rows, traj = [], {}
    for variant in variants:
        for oil in oils:
            done = run_variant(a, res, out, variant, oil)
            if done:
                rows.append(done[0])
                traj[(oil[0], variant[0])] = done[1]
    check_lubrication(res, traj)
    with open(os.path.join(out, "a2b_ten_cate.csv"), "w", newline="") as f:
        w_ = csv.writer(f)
        w_.writerow(["oil", "variant", "rho_f", "mu", "tau", "u_max", "u_max_experiment", "ratio", "Re",
                     "Re_experiment", "final_gap_m", "wall_s"])
        for r in rows:
            w_.writerow(["%.5g" % x if isinstance(x, float) else x for x in r])
    with open(os.path.join(out, "a2b_trajectories.csv"), "w", newline="") as f:
        w_ = csv.writer(f)
        w_.writerow(["oil", "variant", "time_s", "gap_m", "vz_m_per_s"])
        for (name, label), (t, gap, w, _) in traj.items():
            # every 1.6 ms (the d = 7.5 runs' 10 LBM steps) for every variant: the
            # finer runs' own samples would triple the file; the plots use them all
            stride = max(1, int(round(CSV_INTERVAL / np.median(np.diff(t)))))
            for x, y, z in zip(t[::stride], gap[::stride], w[::stride]):
                w_.writerow([name, label, "%.5f" % x, "%.6e" % y, "%.6e" % z])
    if traj:
        plot_fig13(res, out, traj)
    if len(variants) > 1 and traj:
        plot_variants(res, out, traj)
    lines = ["| oil | variant | rho_f | mu [Pa s] | tau | u_max [m/s] | experiment | ratio | Re | Re exp. | "
             "final gap [m] | run [s] |", "|" + "---|" * 12]
    for r in rows:
        lines.append("| %s | %s | %g | %g | %.3f | %.4f | %.3f | %.3f | %.1f | %.1f | %.1e | %.0f |" % r)
    res.note("\n".join(lines))
    return 0 if res.write() else 1


if __name__ == "__main__":
    raise SystemExit(main())
