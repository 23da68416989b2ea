"""Frame test: the lift on a disk held at a fixed height in channel flow, in the
laboratory frame and in the frame moving with the fluid there, by both
couplings (fix lb/mbb coupling mbb and coupling psm).

Set-up: decks/in.lift, d = 12 cells in the 100-cell channel (1.2 D long),
tau = 1.1, Re = U_mean D / nu = 40; the disk is held at y0 (free along the
flow and in rotation) at positions a quarter of a cell apart, so that its
centre samples where it sits within its cell. The lift is averaged over the
second half of the run, C_L = F' / (rho U_max^2 d).

Reference: Galilean invariance. The two frames are one flow seen by two
observers, so the lift is the same in both at every y0: an exact statement,
independent of the code. In the laboratory frame the disk crosses the lattice
at u0 = u(y0), about 0.1 cells per LBM step; the lattice Boltzmann
equation is Galilean invariant only up to terms of order Ma^2 (Ma = u0 /
c_s, 0.17 here). Tolerance, set before the runs: |C_L(lab) - C_L(co-moving)|
<= Ma^2 |C_L| (3 % here).
Within a cell (full mode, four positions): the physical lift varies smoothly
with y0, on the scale of the channel; over one cell its curvature moves it
from a straight line by about (3/4)^2 / 8 of |C_L| / 400, 2e-4 of itself, and
the time average's noise is below 1e-3. Tolerance: the co-moving values
deviate from their straight-line fit by at most 1 % of |C_L|, fifty times
what the physics allows, so what it catches is a lift that depends on where
the disk sits within its cell.

The bounce-back coupling is known to miss both (its cell transitions leave a
force that depends on the disk's position within its cell and on its speed
across the lattice, the cause of its frame dependence in the dense study):
its checks are reported against the same reference as comparisons, not as
part of the verdict, which the partially saturated cells' checks decide.
"""
import csv
import math
import os
import re

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import common

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "decks", "in.lift")
D_CELLS, DC, RE, TAU = 12, 100, 40, 1.1
NU_LAT = (TAU - 0.5) / 3
U_MAX = 1.5 * RE * NU_LAT / DC          # lattice units (decks/in.lift)
DONE = re.compile(r"lift done: .* CL (\S+) ux (\S+)")


def u_at(y0):
    y = y0 / DC
    return 4 * U_MAX * y * (1 - y)


def main():
    a = common.parse_args()
    out = os.path.join(a.out, "frame_lift")
    res = common.Result("frame_lift", "Frame test: lift on a held disk, laboratory against co-moving frame, "
                        "both couplings", out)
    if a.mode == "quick":
        positions, steps = [30.0, 30.5], 12000
    else:
        positions, steps = [30.0, 30.25, 30.5, 30.75], 20000
    cl, wall = {}, {}
    for method in ("mbb", "psm"):
        for frame in (0, 1):
            for y0 in positions:
                wd = os.path.join(out, "runs", "%s_frame%d_y%.2f" % (method, frame, y0))
                try:
                    text, w = common.run_lbdem(a.lbdem, DECK, wd, dict(d=D_CELLS, Dc=DC, y0=y0, Re=RE, steps=steps,
                                                                       frame=frame, method=method),
                                               "lift done", a.reuse)
                    m = DONE.findall(text)
                    cl[(method, frame, y0)] = float(m[-1][0])
                    wall[(method, frame, y0)] = w
                except Exception as e:
                    res.fail("%s frame %d y0 = %.2f run" % (method, frame, y0), str(e))
    for method in ("mbb", "psm"):
        kind = "independent" if method == "psm" else "comparison"
        for y0 in positions:
            if (method, 0, y0) not in cl or (method, 1, y0) not in cl:
                continue
            lab, com = cl[(method, 0, y0)], cl[(method, 1, y0)]
            ma2 = u_at(y0) ** 2 * 3
            rel = abs(lab - com) / abs(com)
            res.check("%s, y0 = %.2f cells: |C_L(lab) - C_L(co-moving)| / |C_L|" % (method, y0), "%.4f" % rel,
                      "0 (Galilean invariance)", "%.4f" % ma2, rel <= ma2,
                      "C_L lab %.4e, co-moving %.4e; disk speed across the lab lattice %.3f (Ma %.3f)" % (
                          lab, com, u_at(y0), math.sqrt(ma2)), kind=kind,
                      model="the lattice Boltzmann equation's Galilean error, order Ma^2 of the disk's "
                            "lattice speed in the laboratory frame")
        if len(positions) >= 3 and all((method, 1, y) in cl for y in positions):
            ys = np.array(positions)
            c = np.array([cl[(method, 1, y)] for y in positions])
            fit = np.polyval(np.polyfit(ys, c, 1), ys)
            dev = float(np.max(np.abs(c - fit)) / np.mean(np.abs(c)))
            res.check("%s, co-moving frame: largest deviation of C_L from a straight line over one cell, "
                      "/ |C_L|" % method, "%.4f" % dev, "0 (smooth in y0)", "0.01", dev <= 0.01,
                      "C_L at y0 = %s: %s" % (", ".join("%.2f" % y for y in positions),
                                              ", ".join("%.4e" % v for v in c)), kind=kind,
                      model="the physical lift's curvature over one cell (2e-4 of it) and the average's "
                            "noise (< 1e-3), times ten and more")

    with open(os.path.join(out, "frame_lift.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["coupling", "frame", "y0_cells", "C_L", "disk_lattice_speed_lab", "run_s"])
        for (m, fr, y0), v in sorted(cl.items()):
            w.writerow([m, "lab" if fr == 0 else "co-moving", "%.2f" % y0, "%.6e" % v, "%.4f" % u_at(y0),
                        "%.1f" % wall[(m, fr, y0)]])
    if cl:
        fig, ax = plt.subplots(figsize=(6, 4))
        for m, colour in (("mbb", "C0"), ("psm", "C3")):
            for fr, style in ((0, "o-"), (1, "s--")):
                ys = [y for y in positions if (m, fr, y) in cl]
                ax.plot(ys, [cl[(m, fr, y)] * 1e3 for y in ys], style, color=colour,
                        label="%s, %s frame" % (m, "laboratory" if fr == 0 else "co-moving"))
        ax.set_xlabel("y0 [cells of the 100-cell channel]")
        ax.set_ylabel("C_L [1e-3]")
        ax.set_title("Held disk, d = 12, Re = 40: lift in two frames")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "frame_lift.png"), dpi=110)
        res.figure("frame_lift/frame_lift.png", "Lift on the held disk against its height within one cell, "
                   "both frames, both couplings: the frames agree where the lines of one colour coincide.")
    lines = ["| coupling | y0 [cells] | C_L laboratory | C_L co-moving | difference / C_L | run [s] (lab, co-moving) |",
             "|---|---|---|---|---|---|"]
    for m in ("mbb", "psm"):
        for y0 in positions:
            if (m, 0, y0) in cl and (m, 1, y0) in cl:
                lab, com = cl[(m, 0, y0)], cl[(m, 1, y0)]
                lines.append("| %s | %.2f | %.4e | %.4e | %.4f | %.0f, %.0f |" % (
                    m, y0, lab, com, (lab - com) / abs(com), wall[(m, 0, y0)], wall[(m, 1, y0)]))
    res.note("\n".join(lines))
    res.note("d = %d cells, channel %d cells (1.2 D long), tau = %.1f, Re = %d, %d LBM steps (lift averaged over "
             "the second half). mbb: the deck's default bounce-back coupling (half-way surface, standard exchange, "
             "refill eq); psm: partially saturated cells." % (D_CELLS, DC, TAU, RE, steps))
    return 0 if res.write() else 1


if __name__ == "__main__":
    raise SystemExit(main())
