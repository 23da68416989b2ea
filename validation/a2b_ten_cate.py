"""A2b: a sphere settling onto the bottom of a closed box (ten Cate et al.
2002, Phys. Fluids 14, 4012; Liu & Wu Appendix A2, Fig. 13).

Box 100 x 100 x 160 mm, walls on all faces; sphere d = 15 mm, rho_p = 1120,
released at rest with its centre 120 mm + d/2 above the bottom; dx = 2 mm
(d = 7.5 cells, as the paper). Four silicone oils:
    oil  rho_f  mu [Pa s]  Re    u_inf [m/s]  u_max measured [m/s]
    E1   970    0.373      1.5   0.038        0.035986
    E2   965    0.212      4.1   0.060        0.05718
    E3   962    0.113      11.6  0.091        0.087269
    E4   960    0.058      31.9  0.128        0.12224
u_inf and Re are ten Cate's Table 1: the terminal velocity in an unbounded
fluid (from a drag correlation), not a measurement in the box. The walls of
the 100 x 100 mm box retard the sphere, and the maximum measured in it is
lower: u_max of ten Cate's Table 2, as waLBerla's benchmark of this
experiment carries it (lssfau/walberla,
apps/benchmarks/FluidParticleCoupling/SettlingSphereInBox.cpp, commit
007e77e077ad9d22b5eed6f3d3118240993e553c: "expected velocity given as uMax
in experiments of ten Cate (Table 2, E1-E4), with uInfty from Table 1";
the four values are 0.947, 0.953, 0.959, 0.955 times u_inf to all their
digits). The paper itself was not at hand.
Reference: the measured maximum u_max (kind independent). u_inf is shown
beside it as information.
Error model (written before the run that this version of the script
judges), per oil, as fractions of u_max, combined in quadrature
(independent sources):
  e_num  the discretisation at d = 7.5 cells, chiefly the staircase
         sphere's hydrodynamic radius. The resolution study of the 3c8b842
         pass (d = 7.5 and 15 cells, same lattice gravity and Mach number)
         changed u_max by 2.1 / 2.1 / 3.1 / 4.8 % (E1-E4; U_STUDY below);
         the staircase's radius error is one of O(dx), so the d = 7.5 error
         is taken as twice that change (4.4 / 4.4 / 6.5 / 10.0 %) and the
         d = 15 error as the change itself. The no-lubrication and the
         weightless-fluid variants run at d = 7.5 and take its e_num (an
         upper bound for the interpolated surface of the latter).
  e_exp  the experiment's maximum: its published uncertainty is not at
         hand; the two renderings of the same measurement found (Table 2's
         u_max, and the maxima of the measured velocity curves digitised
         from the paper's figures, reference/ten_cate_2002_digitised.csv)
         differ by up to 4.4 % (E2: 0.0597 against 0.0572 m/s), which is
         taken for every oil: e_exp = 0.044.
  e_noise the velocity's noise: the closed box rings acoustically (below);
         three times the rms of what the 0.05 s mean keeps of it (its
         difference from the 0.15 s mean, where the speed is within 5 % of
         its maximum), per run.
  tolerance = sqrt(e_num^2 + e_exp^2 + e_noise^2): 6.2 / 6.2 / 7.9 / 11.0 %
  at d = 7.5 cells and 4.9 / 4.9 / 5.4 / 6.5 % at d = 15 before the noise
  (which adds 0.1-0.3 % to them in the runs of the 3c8b842 pass).
The time curves: the sphere's settling speed (0.05 s mean) and its gap
above the bottom against time, beside the measured curves digitised from
ten Cate's figures by others (reference/ten_cate_2002_digitised.csv, with
their repositories, paths and commits); no time shift is applied, and the
rms difference of the speeds over the steady fall is reported, not checked.
Measured: u_max is the largest running mean of the settling velocity over
SMOOTH = 0.05 s, one period of the box's slowest acoustic mode (2 H / c_s,
c_s = dx / (sqrt(3) dt) = 7.2 m/s): the fluid starts at uniform density,
and setting up its hydrostatic pressure rings the closed box; the raw
velocity carries that ringing (+/- 0.026 m/s on a neutrally buoyant sphere).
Also checked: the sphere ends near the bottom (|gap| < 1 mm = dx / 2, the
wall position's resolution) without a blow-up. u_max is taken while the gap
exceeds the radius (ten Cate's maximum is reached far from the wall); the
raw velocity peak during the impact is reported beside it. dt_LBM = 1.6e-4 s
for every oil: the fluid's weight is held by its resolved hydrostatic
pressure, whose density change over the box, 3 g dt^2 / dx * 80 cells, must
stay small (3 %); tau = 0.5 + 3 nu dt / dx^2 is then 0.546 (E1) to 0.507
(E4), and TRT (magic 3/16) keeps that stable. (With tau near 1, dt = 1.7e-3
s, the hydrostatic density would change by 350 % and the run blows up
within 100 steps.)
Full mode also runs the fast configuration: the fluid weightless and the
sphere given its buoyancy (fix lb/mbb fluid_weight no: exact for the
hydrostatic part, and the box no longer rings), dt_LBM from tau = 0.8
unless u_inf would exceed 0.05 lattice units (E1 1.04 ms, E2 1.67 ms, E3
1.10 ms, E4 0.78 ms: 4.9 to 10 times the paper's 1.6e-4 s), TRT, the
Galilean-invariant exchange and the interpolated surface.
Full mode runs three more variants of every oil: the paper's resolution
without the particle-wall lubrication (Eq. 21-22), d = 15 cells (dx = 1 mm,
dt = 8e-5 s: the same lattice gravity and Mach number, tau - 1/2 doubled)
with it, and the fast configuration above. Each is checked against the
measured u_max with its tolerance. Lubrication acts within lub_cutoff = 1 dx
of the wall, after u_max: the check there (consistency, no tolerance) is
that it slows the last approach, the 0.05 s mean velocity when the gap
closes through dx / 4 being lower with it than without.
Full mode runs the fast configuration with the partially saturated cells
as well (coupling psm), at d = 7.5 and 15 cells, each judged by the same
error model with e_num from that pair (twice the change at d = 7.5, the
change at d = 15, as the bounce-back's from U_STUDY). The paper's set-up,
the fluid with its weight, is refused with psm (fix lb/mbb stops): the
fluid inside a partially saturated sphere moves with it and cannot
stratify, so the resolved hydrostatic pressure gives it no buoyancy.
A2B_VARIANTS=_fast,_d15 (run-folder suffixes, "paper" for the first) runs
some variants only; A2B_STORED=_d15 takes those variants' trajectories from
the a2b_trajectories.csv already in the report folder (a previous pass,
sampled every 1.6 ms; u_max from it is within 0.15 % of the full-rate value)
instead of running them.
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
DIGITISED = os.path.join(HERE, "reference", "ten_cate_2002_digitised.csv")
# (name, rho_f, mu, Re and u_inf of Table 1, u_max measured in the box: Table 2 via waLBerla)
OILS = [("E1", 970, 0.373, 1.5, 0.038, 0.035986), ("E2", 965, 0.212, 4.1, 0.060, 0.05718),
        ("E3", 962, 0.113, 11.6, 0.091, 0.087269), ("E4", 960, 0.058, 31.9, 0.128, 0.12224)]
MEASURED_SOURCE = ("ten Cate et al. 2002 Table 2 u_max, as lssfau/walberla "
                   "apps/benchmarks/FluidParticleCoupling/SettlingSphereInBox.cpp @007e77e0 gives it")
# The resolution study of the 3c8b842 pass (report/a2b_ten_cate/a2b_ten_cate.csv of c75fb23):
# u_max [m/s] at d = 7.5 and 15 cells, with lubrication. It sets e_num (module docstring).
U_STUDY = {"E1": (0.035122, 0.035892), "E2": (0.058021, 0.059294),
           "E3": (0.087085, 0.089918), "E4": (0.1187, 0.12466)}
E_EXP = 0.044       # the two renderings of the measured maxima differ by up to this (E2); checked below
CSV_INTERVAL = 1.6e-3    # [s] sampling of a2b_trajectories.csv
# (label, run-folder suffix, dx [m], dt_LBM [s] or None for tau = FAST_TAU,
# lubrication, more deck variables); the first is the paper's.
FAST_TAU = 0.8
FAST_LATTICE_SPEED = 0.05    # u_inf in lattice units, at most
FAST = dict(weight="no", coupling="exchange galilean particle_boundary linear")
FAST_PSM = dict(weight="no", coupling="coupling psm")
VARIANTS = [("d = 7.5 cells", "", 2e-3, 1.6e-4, "yes", {}),
            ("d = 7.5 cells, no lubrication", "_nolub", 2e-3, 1.6e-4, "no", {}),
            ("d = 15 cells", "_d15", 1e-3, 8e-5, "yes", {}),
            ("d = 7.5 cells, weightless fluid, long dt_LBM", "_fast", 2e-3, None, "yes", FAST),
            ("d = 7.5 cells, weightless fluid, long dt_LBM, psm", "_fast_psm", 2e-3, None, "yes", FAST_PSM),
            ("d = 15 cells, weightless fluid, long dt_LBM, psm", "_fast_psm_d15", 1e-3, None, "yes", FAST_PSM)]
# The partially saturated variants' resolution pair (their e_num, below).
PSM_PAIR = {"_fast_psm": "_fast_psm_d15", "_fast_psm_d15": "_fast_psm"}
SMOOTH = 0.05
RADIUS = 7.5e-3


def e_num(name, dx, suffix="", measured=None):
    """The discretisation error of u_max (fraction): first order in dx, from the bounce-back's
    resolution study (U_STUDY) or, for the partially saturated cells, from their own pair of
    runs in this pass (`measured`: u_max by (oil, suffix))."""
    if suffix in PSM_PAIR:
        pair = (measured or {}).get((name, PSM_PAIR[suffix]))
        if pair is None:
            return float("nan")    # the other resolution did not run: not judged
        own = measured[(name, suffix)]
        u75, u15 = (own, pair) if dx > 1.5e-3 else (pair, own)
    else:
        u75, u15 = U_STUDY[name]
    return 2 * abs(u15 - u75) / u75 if dx > 1.5e-3 else abs(u15 - u75) / u15


def digitised():
    """{(oil, quantity): (t, value, sources)} from reference/ten_cate_2002_digitised.csv."""
    out = {}
    with open(DIGITISED) as f:
        for row in csv.DictReader(l for l in f if not l.startswith("#")):
            key = (row["oil"], row["quantity"], row["source"].split(":")[0])
            out.setdefault(key, []).append((float(row["time_s"]), float(row["value"])))
    return {k: np.array(sorted(v)).T for k, v in out.items()}


def renderings_spread(curves):
    """Largest |max of a digitised measured velocity curve / Table 2's u_max - 1| over the oils."""
    return max(abs(v[1].max() / oil[5] - 1) for oil in OILS for k, v in curves.items()
               if k[0] == oil[0] and k[1] == "velocity")


def smoothed(t, w):
    """The SMOOTH-second running mean of w and the number of samples it spans."""
    n = max(1, int(round(SMOOTH / np.median(np.diff(t)))))
    return np.convolve(w, np.ones(n) / n, mode="valid"), n


def speed_at_gap(gap, w, t, at):
    """Settling speed (SMOOTH-second mean) when the gap first falls below `at`."""
    wm, n = smoothed(t, w)
    below = np.nonzero(gap[n - 1:] < at)[0]
    return -wm[below[0]] if below.size else float("nan")


def noise(t, gap, w, umax):
    """e_noise: 3 x the rms of the 0.05 s mean less the 0.15 s mean, where the speed is within 5 %
    of u_max and the gap exceeds the radius (the ringing the 0.05 s mean keeps), over u_max."""
    n = max(1, int(round(SMOOTH / np.median(np.diff(t)))))
    short = np.convolve(w, np.ones(n) / n, mode="same")
    long_ = np.convolve(w, np.ones(3 * n) / (3 * n), mode="same")
    sel = (-short > 0.95 * umax) & (gap > RADIUS)
    sel[:3 * n] = sel[-3 * n:] = False
    return 3 * float(np.std((short - long_)[sel])) / umax if sel.sum() > 10 else 0.0


def stored_trajectories(out):
    """The trajectories and run times already in the report folder: {(oil, label): (t, gap, w)}, {..: s}."""
    traj, wall = {}, {}
    path = os.path.join(out, "a2b_trajectories.csv")
    if os.path.exists(path):
        rows = {}
        with open(path) as f:
            for r in csv.DictReader(f):
                rows.setdefault((r["oil"], r["variant"]), []).append(
                    (float(r["time_s"]), float(r["gap_m"]), float(r["vz_m_per_s"])))
        traj = {k: tuple(np.array(v).T) for k, v in rows.items()}
    path = os.path.join(out, "a2b_ten_cate.csv")
    if os.path.exists(path):
        with open(path) as f:
            wall = {(r["oil"], r["variant"]): float(r["wall_s"]) for r in csv.DictReader(f)}
    return traj, wall


def run_variant(a, res, out, variant, oil, stored):
    """Runs (or reuses) one oil in one variant; returns its measurement, or None."""
    label, suffix, dx, dt, lub, extra = variant
    name, rho, mu, re_inf, u_inf, u_meas = oil
    if dt is None:  # tau = FAST_TAU, dt = (tau - 1/2) dx^2 / (3 nu), unless that is too fast on the lattice
        dt = min((FAST_TAU - 0.5) * dx ** 2 / (3 * mu / rho), FAST_LATTICE_SPEED * dx / u_inf)
    tau = 0.5 + 3 * (mu / rho) * dt / dx ** 2
    t_end = 1.3 * 0.12 / u_inf + 0.3           # past the arrival at the bottom
    wd = os.path.join(out, "runs", name + suffix)
    tag = "%s, %s" % (name, label)
    origin = ""
    try:
        if stored is not None:
            if (name, label) not in stored[0]:
                raise RuntimeError("no stored trajectory of %s in a2b_trajectories.csv" % tag)
            t, gap, w = stored[0][(name, label)]
            wall = stored[1].get((name, label), float("nan"))
            common.RUN_SECONDS[0] += wall if wall == wall else 0.0
            common.RUN_COMMITS.add("not recorded")    # the stored trajectories do not say
            origin = "; the stored trajectory of an earlier pass (1.6 ms samples)"
        else:
            _, wall = common.run_lbdem(a.lbdem, DECK, wd, dict(rho_f=rho, mu=mu, dt=dt, dx=dx, lub=lub,
                                       t_end=t_end, out="trajectory.txt", **extra), "a2b done", a.reuse)
            data = np.loadtxt(os.path.join(wd, "trajectory.txt"), comments="#", ndmin=2)
            if data.shape[0] < 10 or not np.all(np.isfinite(data)):
                raise RuntimeError("trajectory incomplete or not finite")
            t, gap, w = data[:, 0], data[:, 1], data[:, 2]
    except Exception as e:
        res.fail("%s run" % tag, str(e))
        return None
    wm, n = smoothed(t, w)
    umax = -wm[gap[n - 1:] > RADIUS].min()     # before the last radius above the wall
    spike = -w[gap < RADIUS].min() if np.any(gap < RADIUS) else float("nan")
    return dict(variant=variant, oil=oil, tau=tau, tag=tag, origin=origin, t=t, gap=gap, w=w, wall=wall,
                umax=umax, spike=spike)


def judge(res, m, measured):
    """The checks of one run (run_variant's measurement); returns its row and trajectory."""
    label, suffix, dx, _, _, _ = m["variant"]
    name, rho, mu, re_inf, u_inf, u_meas = m["oil"]
    t, gap, w, umax, spike, tau, tag, origin, wall = (m[k] for k in ("t", "gap", "w", "umax", "spike", "tau",
                                                                    "tag", "origin", "wall"))
    re = rho * umax * 2 * RADIUS / mu
    en, ez = e_num(name, dx, suffix, measured), noise(t, gap, w, umax)
    if en != en:
        res.fail("%s: u_max" % tag, "the other resolution of the pair (e_num) did not run")
        return None
    tol = (en ** 2 + E_EXP ** 2 + ez ** 2) ** 0.5
    res.check("%s: u_max / measured maximum" % tag, "%.4f" % (umax / u_meas), "1 (u_max %.4g m/s)" % u_meas,
              "%.3f" % tol, abs(umax / u_meas - 1) < tol,
              "u_max = %.4f m/s; unbounded terminal velocity u_inf %.3f (Table 1): u_max / u_inf %.3f; "
              "Re %.1f (Table 1 %.1f); tau %.3f; raw peak at the impact %.3f m/s%s"
              % (umax, u_inf, umax / u_inf, re, re_inf, tau, spike, origin),
              model="sqrt(e_num^2 + e_exp^2 + e_noise^2): %.3f, %.3f, %.3f" % (en, E_EXP, ez))
    res.check("%s: at the bottom at t = %.2f s (gap)" % (tag, t[-1]), "%.2e m" % gap[-1],
              "0", "1e-3 m", abs(gap[-1]) < 1e-3,   # a Hertz overlap is a negative gap
              model="dx / 2 at d = 7.5 cells, the wall position's resolution")
    row = (name, label, rho, mu, tau, umax, u_meas, umax / u_meas, tol, u_inf, umax / u_inf, re, re_inf,
           gap[-1], wall)
    return row, (t, gap, w, u_meas)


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
                  "%.4f / %.4f m/s (0.05 s means)" % (v_on, v_off), kind="consistency",
                  model="a sign: the lubrication force opposes the approach")


def compare_curves(res, traj, curves):
    """The rms difference of the 0.05 s mean speed from the digitised measured speed over the steady
    fall (measured speed above 0.9 u_max, gap above the radius), per oil and variant: reported."""
    lines = ["| oil | variant | rms difference over the steady fall / u_max | points | time at gap = d "
             "(ours / digitised) [s] |", "|---|---|---|---|---|"]
    for (name, label), (t, gap, w, u_meas) in traj.items():
        key = (name, "velocity", "musubi")
        if key not in curves:
            continue
        te, ve = curves[key]
        wm, n = smoothed(t, w)
        tm = t[n - 1:]
        sel = (ve > 0.9 * u_meas) & (te < tm[-1])
        ours = np.interp(te[sel], tm, -wm)
        gaps = np.interp(te[sel], t, gap)
        sel2 = gaps > RADIUS
        rms = float(np.sqrt(np.mean((ours[sel2] - ve[sel][sel2]) ** 2))) / u_meas if sel2.any() else float("nan")
        arrive = t[np.argmax(gap < 2 * RADIUS)] if np.any(gap < 2 * RADIUS) else float("nan")
        tg, zg = curves.get((name, "gap_over_d", "musubi"), (np.array([]), np.array([])))
        arrive_e = float(np.interp(1.0, zg[::-1], tg[::-1])) if zg.size else float("nan")
        lines.append("| %s | %s | %.3f | %d | %.2f / %.2f |" % (name, label, rms, int(sel2.sum()), arrive, arrive_e))
    res.note("Time curves against the experiment (reported, not checked): the 0.05 s mean settling speed "
             "against ten Cate's measured speed digitised from the paper's figures (apes-suite/musubi-source, "
             "reference/ten_cate_2002_digitised.csv), at the digitised points of the steady fall; no time "
             "shift applied.\n\n" + "\n".join(lines))


def plot_fig13(res, out, traj, curves):
    """Fig. 13 analogue at the paper's resolution: trajectory and settling velocity per oil, with the
    measured curves (digitised) and maxima."""
    paper = VARIANTS[0][0]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.4))
    for (name, label), (t, gap, w, u_meas) in traj.items():
        if label != paper:
            continue
        l, = ax[0].plot(t, gap / (2 * RADIUS), label=name)
        if (name, "gap_over_d", "musubi") in curves:
            te, ze = curves[(name, "gap_over_d", "musubi")]
            ax[0].plot(te, ze, "s", c=l.get_color(), ms=3, mfc="none")
        ax[1].plot(t, -w, c=l.get_color(), lw=0.5, alpha=0.4)
        wm, n = smoothed(t, w)
        ax[1].plot(t[n - 1:], -wm, c=l.get_color(), label=name)
        for src, mk in (("musubi", "s"), ("lethe", "o")):
            if (name, "velocity", src) in curves:
                te, ve = curves[(name, "velocity", src)]
                ax[1].plot(te, ve, mk, c=l.get_color(), ms=3, mfc="none")
        ax[1].axhline(u_meas, c=l.get_color(), ls=":", lw=0.8)
    ax[0].set_xlabel("t [s]"); ax[0].set_ylabel("gap above the bottom / d")
    ax[0].set_title("(a) trajectory; squares: experiment (digitised)", fontsize=10); ax[0].legend(fontsize=8)
    ax[1].set_xlabel("t [s]"); ax[1].set_ylabel("settling velocity [m/s]"); ax[1].set_ylim(0, 0.16)
    ax[1].set_title("(b) raw, 0.05 s mean; markers: experiment (digitised); dotted: measured u_max",
                    fontsize=9)
    ax[1].legend(fontsize=8)
    fig.tight_layout(); fig.savefig(os.path.join(out, "a2b_ten_cate.png"), dpi=110)
    res.figure("a2b_ten_cate/a2b_ten_cate.png", "Fig. 13 analogue (d = 7.5 cells, lubrication): trajectory and "
               "settling velocity against ten Cate's measurements (squares: digitised from the paper's figures, "
               "apes-suite/musubi-source; circles: E4 from chaos-polymtl/lethe; dotted: Table 2's u_max).")


def plot_variants(res, out, traj, curves):
    """Per oil: the 0.05 s mean velocity of every variant against time, and the last 5 mm of the approach."""
    names = [n for n, *_ in OILS if any(key[0] == n for key in traj)]
    fig, ax = plt.subplots(2, len(names), figsize=(3.6 * len(names), 6.4), squeeze=False)
    for k, name in enumerate(names):
        for label, *_ in VARIANTS:
            if (name, label) not in traj:
                continue
            t, gap, w, u_meas = traj[(name, label)]
            wm, n = smoothed(t, w)
            ax[0][k].plot(t[n - 1:], -wm, lw=1, label=label)
            near = gap < 5e-3
            ax[1][k].plot(gap[near] * 1e3, -w[near], lw=0.8, label=label)
        if (name, "velocity", "musubi") in curves:
            te, ve = curves[(name, "velocity", "musubi")]
            ax[0][k].plot(te, ve, "ks", ms=2.5, mfc="none", label="experiment (digitised)")
        ax[0][k].axhline(traj[next(key for key in traj if key[0] == name)][3], c="k", ls=":", lw=0.8)
        ax[0][k].set_title(name); ax[0][k].set_xlabel("t [s]")
        ax[1][k].set_xlabel("gap [mm]"); ax[1][k].invert_xaxis()
    ax[0][0].set_ylabel("settling velocity (0.05 s mean) [m/s]"); ax[1][0].set_ylabel("raw velocity [m/s]")
    ax[0][0].legend(fontsize=6)
    fig.tight_layout(); fig.savefig(os.path.join(out, "a2b_variants.png"), dpi=100)
    res.figure("a2b_ten_cate/a2b_variants.png", "Resolution and lubrication: the settling velocity of each "
               "variant (top; squares: the experiment digitised, dotted: its u_max) and the last 5 mm of the "
               "approach (bottom).")


def main():
    a = common.parse_args()
    out = os.path.join(a.out, "a2b_ten_cate")
    res = common.Result("a2b_ten_cate", "A2b sphere settling onto a wall (ten Cate et al. 2002, Fig. 13)", out)
    variants, oils = (VARIANTS, OILS) if a.mode == "full" else (VARIANTS[:1], OILS[:1])
    chosen = os.environ.get("A2B_VARIANTS")
    if chosen:
        keep = [x if x != "paper" else "" for x in chosen.split(",")]
        variants = [v for v in variants if v[1] in keep]
    from_store = [x if x != "paper" else "" for x in os.environ.get("A2B_STORED", "").split(",") if x]
    stored = stored_trajectories(out) if from_store else None
    curves = digitised()
    spread = renderings_spread(curves)
    if abs(spread - E_EXP) > 0.001:    # the error model's e_exp is this spread
        res.fail("e_exp", "the digitised curves give %.4f, the error model states %.3f" % (spread, E_EXP))
    rows, traj, runs = [], {}, []
    for variant in variants:
        for oil in oils:
            m = run_variant(a, res, out, variant, oil, stored if variant[1] in from_store else None)
            if m:
                runs.append(m)
    measured = {(m["oil"][0], m["variant"][1]): m["umax"] for m in runs}
    for m in runs:
        done = judge(res, m, measured)
        if done:
            rows.append(done[0])
            traj[(m["oil"][0], m["variant"][0])] = done[1]
    check_lubrication(res, traj)
    with open(os.path.join(out, "a2b_ten_cate.csv"), "w", newline="") as f:
        w_ = csv.writer(f)
        w_.writerow(["oil", "variant", "rho_f", "mu", "tau", "u_max", "u_max_measured", "ratio", "tolerance",
                     "u_inf", "ratio_u_inf", "Re", "Re_table1", "final_gap_m", "wall_s"])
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
        plot_fig13(res, out, traj, curves)
        compare_curves(res, traj, curves)
    if len(variants) > 1 and traj:
        plot_variants(res, out, traj, curves)
    lines = ["| oil | variant | rho_f | mu [Pa s] | tau | u_max [m/s] | measured u_max | ratio | tolerance | "
             "u_inf (Table 1) | u_max / u_inf | Re | Re Table 1 | final gap [m] | run [s] |", "|" + "---|" * 15]
    for r in rows:
        lines.append("| %s | %s | %g | %g | %.3f | %.4f | %.4g | %.3f | %.3f | %.3f | %.3f | %.1f | %.1f | "
                     "%.1e | %.0f |" % r)
    res.note("Reference: %s; u_inf, Table 1's terminal velocity in an unbounded fluid, for information. "
             "Tolerance from the error model in a2b_ten_cate.py (e_num from the d = 7.5 / 15 study of the "
             "3c8b842 pass, e_exp = %.3f the spread of the measured maxima's two renderings, e_noise per run)."
             "\n\n" % (MEASURED_SOURCE, E_EXP) + "\n".join(lines))
    return 0 if res.write() else 1


if __name__ == "__main__":
    raise SystemExit(main())
