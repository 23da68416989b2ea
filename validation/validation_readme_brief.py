"""The block validation-brief of validation/README.md ("Results in brief"),
which validation/write_readme_tables.py writes: one bullet per case and on
the verdicts, from validation/report/ (result.json of every case,
a2_settling/a2_terminal_velocity.csv and a2_tau_sweep.csv,
a2b_ten_cate/a2b_ten_cate.csv, a3_lift/lift_zeros.json), read through
validation_readme_common.py. Standard library only.
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts"))
sys.path.insert(0, HERE)
from generated_blocks import fmt_range  # noqa: E402
from validation_readme_common import (CASES, REPORT, a2_rows, bullet, check, equilibria, f3, f4, free,  # noqa: E402
                                      independent, joined, lift_zeros, note_table, numbers, pair, read_csv,
                                      verdict)


def tau_sweep_text():
    """The A2 tau sweep in one clause, or "" where it did not run."""
    path = os.path.join(REPORT, "a2_settling", "a2_tau_sweep.csv")
    if not os.path.exists(path):
        return ""
    rows = read_csv(REPORT, "a2_settling", "a2_tau_sweep.csv")
    by = {m: [(float(r["tau"]), float(r["U_over_U_ref"])) for r in rows if r["coupling"] == m] for m in ("mbb", "psm")}
    return ("; against tau (N = 50, r = 5, tau %s): mbb %s, psm %s (`a2_tau_sweep.csv`)" % (
        " / ".join("%g" % t for t, _ in by["mbb"]), " / ".join("%.3f" % v for _, v in by["mbb"]),
        " / ".join("%.3f" % v for _, v in by["psm"])))


def brief(res):
    a2, a2_psm = a2_rows("mbb"), a2_rows("psm")
    b = read_csv(REPORT, "a2b_ten_cate", "a2b_ten_cate.csv")
    zeros, eq = lift_zeros(), equilibria(res)

    def variant(v):
        return [r for r in b if r["variant"] == v]
    d75, d15, nolub = variant("d = 7.5 cells"), variant("d = 15 cells"), variant("d = 7.5 cells, no lubrication")

    def peak(name):
        return numbers(re.search(r"raw peak at the impact ([\d.]+)", check(res, "a2b_ten_cate", name)["detail"])
                       .group(1))[0]
    oils = [r["oil"] for r in d75]
    peaks = [peak("^%s, d = 7.5 cells, no lubrication: u_max" % o) / peak("^%s, d = 7.5 cells: u_max" % o)
             for o in oils]
    same = all(abs(float(x["u_max"]) - float(y["u_max"])) < 5e-5 for x, y in zip(d75, nolub))
    galilean = numbers(check(res, "a3_lift", r"^Galilean invariance, d = 6")["measured"])[0]
    r6, r12 = pair(res, "a3_lift", r"^resolution, D/d = 16.7")
    r12b, r24 = pair(res, "a3_lift", r"^resolution, D/d = 8.3")
    t08, t11 = pair(res, "a3_lift", r"^Re = 100, d = 6: r/R at tau = 0.8 ")
    t065, _ = pair(res, "a3_lift", r"^Re = 100, d = 6: r/R at tau = 0.65 ")
    ch24, ch48 = pair(res, "a3_lift", r"^Re = 100, d = 6: r/R in channels")
    re50_24 = pair(res, "a3_lift", r"r/R falls from Re = 50 to 100 in the 2.4 D")[0]
    ind = independent(res)
    main12 = [float(r["r/R"]) for r in ind if r["run"] == "main" and r["d"] == "12"]
    main24 = [float(r["r/R"]) for r in ind if r["run"] == "main" and r["d"] == "24"]
    ind_diff = max(abs(numbers(c["detail"])[0]) for c in res["a3_independent"]["checks"]
                   if "against Pan & Glowinski" in c["name"])
    ind_lift = max(abs(a - b) for a, b in (pair(res, "a3_independent", r"Re = %s: free disk against" % re)
                                           for re in ("13.91", "30.25", "106.14")))
    failed = [c for c in res["a3_migration"]["checks"] if c["kind"] in ("independent", "consistency")
              and not c["passed"]]
    regression = [c for case in CASES for c in res[case]["checks"] if c["kind"] == "regression"]
    std = free(eq, "standard", 6, 50)
    std_r = [float(r["r_over_R"]) for r in std]
    pin = note_table(res, "a3_lift", "pinning band in r/R")
    labco = {r["tau"]: r for r in note_table(res, "a3_lift", "lab r/R")}
    gl = float(free(eq, "galilean, linear", 6, 50)[0]["r_over_R"])
    moving = [r for r in eq if r["coupling"] == "galilean, linear, frame 0.7" and r["variant"] == ""
              and r["converged"] == "1"]
    crossing = [abs(float(r["crossing_over_umax"])) for r in moving]
    largest = numbers(check(res, "a3_migration", r"\[galilean, linear, frame 0.7\] free disk")["measured"])[0]
    held = free(eq, "galilean, linear, frame 0.7", 12, 10, variant="frame=0.75")[0]
    held_zero = zeros[(12, 10)]
    sweep6 = [zeros[(6, re)] for re in (10, 25, 50, 100)]
    L = [
        bullet("A1 Poiseuille (Fig. 11): max error against Eq. A2 %s of U_max with BGK, %s with TRT, Re = "
               "4-100 at D = 100." % (check(res, "a1_poiseuille", "^bgk")["measured"],
                                      check(res, "a1_poiseuille", "^trt")["measured"])),
        bullet("A2 settling sphere (Table II, 100^3, tau 0.65): %s of Stokes' velocity corrected for the "
               "periodic images (Hasimoto 1959; Sangani & Acrivos 1982) for r = %s, tolerance 7 %% (the "
               "paper's Table II is compared with unbounded Stokes and lies %s %% above ours)%s%s." % (
                   joined([float(r["U_over_U_ref"]) for r in a2], sep=" / "),
                   " / ".join(r["r"] for r in a2),
                   fmt_range([100 * (float(r["U_paper_tableII"]) / float(r["U_measured"]) - 1) for r in a2],
                             0),
                   "; the partially saturated cells %s for r = %s" % (
                       joined([float(r["U_over_U_ref"]) for r in a2_psm], sep=" / "),
                       " / ".join(r["r"] for r in a2_psm)) if a2_psm else "",
                   tau_sweep_text())),
        bullet("A2b ten Cate et al. (2002), a sphere settling onto the bottom of a closed box, against the "
               "maximum velocity measured in the box (ten Cate's Table 2 u_max, %s m/s, as waLBerla's "
               "benchmark carries it; Table 1's unbounded terminal velocity u_inf, %s m/s, beside it): "
               "%s of it at the paper's d = 7.5 cells (%s of u_inf) and %s at d = 15 cells, within "
               "tolerances of %s %% and %s %% from a stated error model (the d = 7.5 / 15 resolution "
               "study, the spread between the two renderings of the measured maxima, the velocity noise); "
               "the time curves lie beside ten Cate's, digitised by others "
               "(`reference/ten_cate_2002_digitised.csv`, with sources); lubrication off %s and raises "
               "the speed at impact %s times%s." % (
                   " / ".join("%.3f" % float(r["u_max_measured"]) for r in d75),
                   fmt_range([float(r["u_inf"]) for r in d75], 3),
                   joined([float(r["ratio"]) for r in d75], sep=" / "),
                   fmt_range([float(r["ratio_u_inf"]) for r in d75], 3),
                   joined([float(r["ratio"]) for r in d15], sep=" / "),
                   fmt_range([100 * float(r["tolerance"]) for r in d75], 1),
                   fmt_range([100 * float(r["tolerance"]) for r in d15], 1),
                   "leaves u_max unchanged (to 4 digits)" if same else "changes u_max", fmt_range(peaks, 1),
                   psm_a2b_text(b))),
        bullet("A3 single-disk migration (Fig. 14-15), from the lift on a held disk (`a3_lift.py`) and from "
               "free disks (`a3_migration.py`): the lift is Galilean invariant (laboratory over co-moving "
               "frame %.2f, in CI; its 30 %% is a regression bound, set after the measurement) and its zero, "
               "the lateral equilibrium, is converged in resolution (Re = 50: r/R = %s at d = 6, %s at "
               "d = 12 with D = 200; %s / %s for D/d = 8.3) and Mach number; but it moves towards the "
               "centre as Re grows (d = 6: %s at Re = 10, 25, 50, 100 in the paper's 1.2 D channel), where "
               "the paper has 0.55 rising to 0.88 (0.6 at Re = 50): the paper's values differ. The fall is "
               "neither a Mach effect (%s / %s at Re = 100 with 1/2 and 1/4 of the lattice speed, against "
               "%s) nor the short channel's (in channels of 2.4 and 4.8 D the Re = 100 zero is %s / %s, "
               "Re = 50's %s)." % (galilean, f4(r6), f4(r12), f4(r12b), f4(r24), joined(sweep6), f4(t08),
                                   f4(t065), f4(t11), f4(ch24), f4(ch48), f4(re50_24))),
        bullet("A3 against an independent DNS (`a3_independent.py`): one neutrally buoyant circular "
               "cylinder in plane Poiseuille flow at D/d = 4, channel period L = D, Re 13.9 / 30.3 / 106 "
               "(Pan & Glowinski 2002, fictitious-domain finite elements: y_eq / D = 0.2732 / 0.2725 / "
               "0.2722, r/R 0.454-0.456, independent of Re to 0.002). Free disks at the reference's set-up "
               "end at r/R %s (d = 12) and %s (d = 24), at most %s from the reference, tolerance 0.02 from "
               "a stated error model (%s); the held disk's lift vanishes at the same heights (within %s). "
               "The one independent 2D result found for this problem thus has no rise of r/R with Re; the "
               "paper's rise from 0.55 to 0.88 (its Fig. 15, D/d = 8.3 and 16.7) is not what 2D DNS of a "
               "single disk gives at D/d = 4, and no 2D DNS at the paper's D/d was found." % (
                   joined(main12, f4, " / "), joined(main24, f4, " / "), f4(ind_diff),
                   verdict(res, "a3_independent"), f4(ind_lift))),
        bullet("Verdicts: with the tolerances set after a measurement made regression bounds (listed "
               "apart, \"Regression bounds\" below: they catch changes and validate nothing) and the rise "
               "of r/R with Re labelled as the paper's trend it is, the A3 lift case %s on what decides it "
               "(the Segre-Silberberg sign; the Re = 100 zero against lower lattice speeds, with an "
               "O(Ma^2) error model), and the A3 migration case %s%s. %s" % (
                   "passes" if res["a3_lift"]["passed"] else "fails",
                   "passes" if res["a3_migration"]["passed"] else "fails",
                   "" if not failed else " on %s" % "; ".join(
                       "the %s check %s (%s against %s)" % (c["kind"], c["name"], c["measured"], c["tolerance"])
                       for c in failed),
                   "Every regression bound is within its bound." if all(c["passed"] for c in regression)
                   else "Regression bounds outside: %s." % "; ".join(
                       c["name"] for c in regression if not c["passed"]))),
        bullet("Free disks with the paper's coupling stop at start-dependent positions (r/R %s to %s at "
               "d = 6, Re = 50): a disk crossing the lattice feels a spurious lateral force from the cells "
               "it covers and uncovers, which depends on where it sits within its cell and can hold it "
               "within %s in r/R of the equilibrium at d = 6 (%s at d = 12). Measuring the transitions in "
               "the frame of the moving surface, as the Galilean-invariant links are (`exchange galilean "
               "particle_boundary linear`), removes it: every release ends at r/R = %s, %s off the "
               "co-moving lift's zero because of a laboratory-frame error, a lateral force proportional to "
               "the disk's speed across the lattice (\"Frame of the lattice\" below)." % (
                   f3(min(std_r)), f3(max(std_r)), pin[0]["pinning band in r/R"],
                   pin[1]["pinning band in r/R"], f4(gl), f3(gl - float(labco["1.1"]["co-moving r/R"])))),
        bullet("`fix lb/mbb frame_velocity vx vy vz` runs the lattice in a frame moving along a periodic "
               "axis while the deck stays in its own: the fix shifts the particles, slides the walls, "
               "starts the fluid and writes the fields in the deck's frame (the same computation as "
               "sliding the walls under a moving LIGGGHTS frame: test `lbdem_lattice_frame`; restarts and "
               "rank grids split across the other axes agree: `lbdem_restart_frame_*`, "
               "`lbdem_mpi_dense_channel_frame_y`). With the lattice at 0.7 U_max, which a disk near its "
               "equilibrium crosses at %s U_max, free disks end within %s of the lift's zeros (%s). Not at "
               "the disk's own speed: a disk that keeps to the same cells can be held by their sub-cell "
               "force where its lift is weak (d = 12, Re = 10 with the lattice at 0.75 U_max crosses it at "
               "%s U_max and stops at r/R %s, %s short of the zero; \"Why not at the disk's own speed\" "
               "below). The dense-channel deck moves its lattice at 0.75 U_max, the particle-free speed at "
               "|y_r| = 1/2, by default." % (
                   fmt_range(crossing, 2), f4(largest),
                   "PASS" if check(res, "a3_migration", r"\[galilean, linear, frame 0.7\] free disk")["passed"]
                   else "FAIL", "%.1g" % abs(float(held["crossing_over_umax"])), f3(float(held["r_over_R"])),
                   f3(held_zero - float(held["r_over_R"])))),
    ]
    return "\n".join(L)


def psm_a2b_text(b):
    """A2b's partially saturated runs in one clause, or "" where they did not run."""
    d75 = [r for r in b if r["variant"] == "d = 7.5 cells, weightless fluid, long dt_LBM, psm"]
    d15 = [r for r in b if r["variant"] == "d = 15 cells, weightless fluid, long dt_LBM, psm"]
    if not d75:
        return ""
    return ("; the partially saturated cells (the fast configuration: a weightless fluid, which psm needs) "
            "give %s at d = 7.5 cells%s, tolerances %s %% from their own resolution pair" % (
                joined([float(r["ratio"]) for r in d75], sep=" / "),
                " and %s at d = 15" % joined([float(r["ratio"]) for r in d15], sep=" / ") if d15 else "",
                fmt_range([100 * float(r["tolerance"]) for r in d75], 1)))
