"""A2: a sphere settling in a periodic box (Liu & Wu Appendix A2, Table II, Fig. 12).

Reference: Stokes' law (Eq. A3) times the drag correction of a simple cubic
array of spheres at solid fraction phi = (4/3) pi r^3 / N^3 (Hasimoto 1959,
extended by Sangani & Acrivos 1982):
    U / U_Stokes = 1 - 1.7601 chi + chi^3 - 1.5593 chi^6 + 3.9799 chi^8 - 3.0734 chi^10,
    chi = phi^(1/3),
a periodic box being exactly such an array. The paper's Table II values
(simulation and unbounded Stokes) are listed beside it; its r = 5 value is
above even the unbounded Stokes velocity, which a sphere among periodic
images cannot reach, so it is not the pass criterion.
Measured: the settling velocity averaged over the last 5 % of the run.
Tolerance: 10 % quick (50^3, r = 5: 5 cells per radius, 8000 steps),
7 % full (100^3): the staircase sphere's hydrodynamic radius is uncertain
by about a third of a cell, 7 % of r = 5. A missing 1/c_s^2 in the moving-
boundary term, or a wrong force unit, is a factor of order one.
Both couplings run each case: the modified bounce-back (coupling mbb) and
the partially saturated cells (coupling psm), with the same reference and
tolerance: the partially saturated sphere's hydrodynamic radius is also
uncertain by a fraction of a cell (its solid fraction is exact, but the
blended collision lets some flow through the surface cells, more so at
small tau).
Full mode also sweeps tau (0.55 to 2; dt_LBM = (tau - 1/2) dx^2 / (3 nu),
so the sphere's physical settling is the same) at N = 50, r = 5 with both
couplings, each run for the same number of box-scale relaxation times as
the quick case: the partially saturated weight B(eps, tau) grows with tau,
and the bounce-back's wall position moves with tau (BGK's viscosity-
dependent slip). These are comparisons (the error of each coupling against
the same reference, in a table and a figure), not part of the verdict.
Also checked (consistency): the run has settled (the velocity changed by
less than 1 % over the last fifth of the run: the box-scale flow's start-up
has decayed to e^-5.9 = 0.3 % of itself), and the held hydrodynamic force
balances the effective weight (rho_p - rho_f) V g within 2 % (Fig. 12b; a
settled sphere's mean force is its effective weight, and what is left is
the residual acceleration and the staircase force's sub-cell fluctuation).
"""
import csv
import math
import os

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import common

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "decks", "in.settling")
DX, NU, RHO_F, RHO_P, G = 4e-6, 1e-6, 1000.0, 3000.0, 9.81
TAU = 0.65
NU_LAT = (TAU - 0.5) / 3
DT = NU_LAT * DX ** 2 / NU
G_LAT = G * DT ** 2 / DX
PAPER = {5: (3.557e-4, 3.488e-4), 8: (8.906e-4, 8.929e-4), 10: (1.486e-3, 1.395e-3)}  # Table II


def stokes(r):
    return 2.0 / 9.0 * (RHO_P / RHO_F - 1) * G_LAT * r ** 2 / NU_LAT


def periodic_factor(r, N):
    chi = (4.0 / 3.0 * math.pi * r ** 3 / N ** 3) ** (1.0 / 3.0)
    return 1 - 1.7601 * chi + chi ** 3 - 1.5593 * chi ** 6 + 3.9799 * chi ** 8 - 3.0734 * chi ** 10


TAU_SWEEP = (0.55, 0.65, 0.8, 1.0, 1.5, 2.0)


def run_settling(a, wd, N, r, steps, coupling, tau=TAU):
    """One run's (LBM step, u, F) series and wall seconds; raises if incomplete."""
    every = min(100, max(1, steps // 80))  # 100 for the main cases
    _, wall = common.run_lbdem(a.lbdem, DECK, wd, dict(N=N, r=r, steps=steps, every=every, tau=tau,
                               out="series.txt", method=coupling), "a2 done", a.reuse)
    data = np.loadtxt(os.path.join(wd, "series.txt"), comments="#", ndmin=2)
    if data.shape[0] < 20 or data[-1, 0] < steps or not np.all(np.isfinite(data)):
        raise RuntimeError("series incomplete or not finite")
    return data, wall


def terminal_velocity(u):
    n_end = max(1, len(u) // 20)
    return u[-n_end:].mean(), n_end


def tau_sweep(a, res, out, couplings):
    """U / U_ref at N = 50, r = 5 against tau, per coupling (comparisons)."""
    N, r, rows = 50, 5, []
    for tau in TAU_SWEEP:
        nu_lat = (tau - 0.5) / 3
        # As many relaxation times N^2 / (4 pi^2 nu) as the quick case's 8000 steps at tau = 0.65.
        steps = int(round(8000 * NU_LAT / nu_lat))
        # Stokes' law in lattice units at this tau: g_lat ~ dt^2, nu_lat ~ dt.
        g_lat = G * (nu_lat * DX ** 2 / NU) ** 2 / DX
        uref = 2.0 / 9.0 * (RHO_P / RHO_F - 1) * g_lat * r ** 2 / nu_lat * periodic_factor(r, N)
        for coupling in couplings:
            wd = os.path.join(out, "runs", "tau%g_N%d_r%d_%s" % (tau, N, r, coupling))
            try:
                data, wall = run_settling(a, wd, N, r, steps, coupling, tau)
            except Exception as e:
                res.fail("tau = %g, %s run" % (tau, coupling), str(e))
                continue
            U, _ = terminal_velocity(data[:, 1])
            rows.append((tau, coupling, steps, U / uref, wall))
            res.check("tau sweep, N = %d, r = %d, tau = %g, %s: U / U_ref" % (N, r, tau, coupling),
                      "%.4f" % (U / uref), "1", "0.10", abs(U / uref - 1) < 0.10, kind="comparison",
                      detail="U = %.4e, U_ref = %.4e (lattice), %d LBM steps" % (U, uref, steps),
                      model="the quick case's tolerance, for comparison")
    with open(os.path.join(out, "a2_tau_sweep.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["tau", "coupling", "lbm_steps", "U_over_U_ref", "wall_s"])
        for row in rows:
            w.writerow(["%.6g" % x if isinstance(x, float) else x for x in row])
    if rows:
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for coupling in couplings:
            pts = [(t, v) for t, m, _, v, _ in rows if m == coupling]
            if pts:
                ax.plot(*zip(*pts), "o-", label=coupling)
        ax.axhline(1, c="k", lw=0.8)
        ax.set_xlabel("tau"); ax.set_ylabel("U / U_ref (Stokes x periodic factor)")
        ax.set_title("Settling sphere, N = %d, r = %d: error against tau" % (N, r)); ax.legend()
        fig.tight_layout(); fig.savefig(os.path.join(out, "a2_tau_sweep.png"), dpi=110)
        res.figure("a2_settling/a2_tau_sweep.png", "Terminal velocity over its reference against the "
                   "relaxation time, both couplings (N = 50, r = 5).")
        lines = ["| tau | coupling | LBM steps | U / U_ref | run [s] |", "|---|---|---|---|---|"]
        lines += ["| %g | %s | %d | %.4f | %.0f |" % row for row in rows]
        res.note("Tau sweep (N = 50, r = 5; the same physical case, dt_LBM from tau):\n\n" + "\n".join(lines))


def main():
    a = common.parse_args()
    out = os.path.join(a.out, "a2_settling")
    res = common.Result("a2_settling", "A2 settling sphere in a periodic box (Table II, Fig. 12)", out)
    if a.mode == "quick":
        cases, steps, tol = [(50, 5)], 8000, 0.10
    else:
        cases, steps, tol = [(100, 5), (100, 8), (100, 10)], 30000, 0.07
    rows, series = [], {}
    # A2_COUPLINGS (default "mbb psm"): the couplings to run, e.g. one of
    # them alone into another report folder.
    couplings = os.environ.get("A2_COUPLINGS", "mbb psm").split()
    for (N, r), coupling in [(c, m) for c in cases for m in couplings]:
        wd = os.path.join(out, "runs", "N%d_r%d%s" % (N, r, "" if coupling == "mbb" else "_" + coupling))
        label = "N = %d, r = %d, %s" % (N, r, coupling)
        try:
            data, wall = run_settling(a, wd, N, r, steps, coupling)
        except Exception as e:
            res.fail(label + " run", str(e))
            continue
        t, u, F = data[:, 0], data[:, 1], data[:, 2]
        U, n_end = terminal_velocity(u)
        i5 = int(0.8 * len(t))
        drift = abs(u[-1] - u[i5]) / abs(u[-1])
        V = 4.0 / 3.0 * math.pi * (r * DX) ** 3
        F_eff = (RHO_P - RHO_F) * V * G
        Fr = F[-n_end:].mean() / F_eff
        kinv = periodic_factor(r, N)
        uref = stokes(r) * kinv
        ratio = U / uref
        series[(N, r, coupling)] = (t, u / uref, F / F_eff)
        re_p = U * 2 * r / NU_LAT
        rows.append((N, r, coupling, steps, U, stokes(r), kinv, uref, ratio, drift, Fr, re_p,
                     PAPER.get(r, (float("nan"),) * 2)[0] if N == 100 else float("nan"), wall))
        res.check("%s: U / U_ref (Stokes x periodic factor %.4f)" % (label, kinv),
                  "%.4f" % ratio, "1", "%g" % tol, abs(ratio - 1) < tol,
                  "U = %.4e, U_ref = %.4e (lattice), Re_p = %.3f" % (U, uref, re_p),
                  model="the staircase sphere's hydrodynamic radius, uncertain by a third of a cell: "
                        "7 % of r = 5 (full); 10 % quick (50^3, 6.3 time constants)")
        res.check("%s: settled (|du| over the last 20 %% of %d steps)" % (label, steps),
                  "%.4f" % drift, "0", "0.01", drift < 0.01, kind="consistency",
                  model="the box-scale flow's start-up left e^-5.9 = 0.3 % (full; quick e^-6.3) of itself")
        res.check("%s: held drag / (rho_p - rho_f) V g" % label, "%.4f" % Fr, "1", "0.02",
                  abs(Fr - 1) < 0.02, kind="consistency",
                  model="a settled sphere's mean hydrodynamic force is its effective weight; left: the "
                        "residual acceleration (< 1 % change over the last fifth) and the staircase "
                        "force's sub-cell fluctuation over the last 5 %")

    with open(os.path.join(out, "a2_terminal_velocity.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["N", "r", "coupling", "steps", "U_measured", "U_stokes", "periodic_factor", "U_ref",
                    "U_over_U_ref", "drift_last20pct", "F_over_F_eff", "Re_p", "U_paper_tableII",
                    "wall_s"])
        for row in rows:
            w.writerow(["%.6g" % x if isinstance(x, float) else x for x in row])
    with open(os.path.join(out, "a2_series.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["N", "r", "coupling", "lbm_step", "u_over_U_ref", "F_over_F_eff"])
        for (N, r, m), (t, un, fn) in series.items():
            for x, y, z in zip(t, un, fn):
                w.writerow([N, r, m, int(x), "%.6f" % y, "%.6f" % z])

    if series:
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for (N, r, m), (t, un, fn) in series.items():
            uref = stokes(r) * periodic_factor(r, N)
            ax[0].plot(t, un * uref * 1e4, label="r = %d, N = %d, %s" % (r, N, m))
            ax[0].axhline(uref * 1e4, ls=":", c="gray", lw=0.8)
            ax[1].plot(t * NU_LAT / r ** 2, un, label="u / U_ref, r = %d, %s" % (r, m))
            ax[1].plot(t * NU_LAT / r ** 2, fn, "--", label="F / F_eff, r = %d, %s" % (r, m))
        ax[0].set_xlabel("LBM step"); ax[0].set_ylabel("settling velocity [1e-4 lattice]")
        ax[0].set_title("(a) velocity (dotted: Stokes x periodic factor)"); ax[0].legend(fontsize=8)
        ax[1].set_xscale("log"); ax[1].axhline(1, c="k", lw=0.8)
        ax[1].set_xlabel("t nu / r^2"); ax[1].set_ylabel("normalised"); ax[1].legend(fontsize=7)
        ax[1].set_title("(b) normalised velocity and held drag")
        fig.tight_layout(); fig.savefig(os.path.join(out, "a2_settling.png"), dpi=110)
        res.figure("a2_settling/a2_settling.png", "Fig. 12 analogue: settling velocity and the "
                   "held hydrodynamic force against time.")
    lines = ["| N | r | coupling | steps | U measured | U Stokes (Eq. A3) | periodic factor | U ref | "
             "U/U_ref | drift | F/F_eff | Re_p | Table II simulation | U/Table II | run [s] |",
             "|" + "---|" * 15]
    for (N, r, m, st, U, us, k, ur, ra, dr, fr, rp, pap, wall) in rows:
        lines.append("| %d | %d | %s | %d | %.4e | %.4e | %.4f | %.4e | %.4f | %.4f | %.4f | %.3f | %s | %s | %.0f |" % (
            N, r, m, st, U, us, k, ur, ra, dr, fr, rp, "-" if math.isnan(pap) else "%.4e" % pap,
            "-" if math.isnan(pap) else "%.3f" % (U / pap), wall))
    res.note("\n".join(lines))
    res.note("Box N^3, fully periodic, dx = 4 um, water, tau = 0.65 (nu = 0.05 lattice), "
             "rho_p / rho_f = 3, g = 9.81 m/s^2 (%.4e lattice), sub-cycle 10. Table II of the "
             "paper (100^3): simulation 3.557e-4 / 8.906e-4 / 1.486e-3, unbounded Stokes "
             "3.488e-4 / 8.929e-4 / 1.395e-3 for r = 5 / 8 / 10. The box-scale flow relaxes "
             "with time constant N^2 / (4 pi^2 nu) = %s LBM steps." % (
                 G_LAT, " / ".join("%.0f" % (N ** 2 / (4 * math.pi ** 2 * NU_LAT)) for N in
                                   sorted(set(c[0] for c in cases)))))
    # A2_TAU_SWEEP=0 leaves the sweep out of a full run.
    if a.mode == "full" and os.environ.get("A2_TAU_SWEEP", "1") != "0":
        tau_sweep(a, res, out, couplings)
    return 0 if res.write() else 1


if __name__ == "__main__":
    raise SystemExit(main())
