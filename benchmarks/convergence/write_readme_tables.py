"""Writes the measured figures of benchmarks/convergence/README.md from the
stored results, into the blocks marked `<!-- BEGIN generated:NAME -->` ...
`<!-- END generated:NAME -->`:

    /usr/bin/python3 benchmarks/convergence/write_readme_tables.py [--check]

Reads benchmarks/results/ (convergence.csv, settling_convergence.csv,
mach.csv and mach_suspension.csv, which the scripts here wrote; for the
recommended settings mlups.csv, machine.txt, stress.csv and
stress_paper_coupling.csv), validation/report/ (the A3 lift and A1
Poiseuille), and examples/dense_channel/main_job_summary.txt and
validation/study/report_full/cases.csv for two run times, through
benchmarks/bench_readme_common.py. The scripts here call it through
scripts/write_generated_docs.py. --check changes nothing and exits 1 if the
README differs from what this writes (scripts/check_generated_docs.sh).
Standard library only.
"""
import csv
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))   # benchmarks/
from bench_readme_common import (ROOT, bullet, fill, fl, force_limits, joined, lift_check, machine,  # noqa: E402
                                 mlups_by_case, pinning_bands, rows, sci, smallest_stable_tau, u_max_at,
                                 u_max_nominal, validation_result)
import generated_blocks  # noqa: E402  (scripts/, which bench_readme_common puts on the path)
from generated_blocks import fmt_range  # noqa: E402


def convergence_table():
    c = rows("convergence.csv")
    L = ["| d | D | r/R (zero lift) | error against extrapolated | free-disk pinning band | wall time, %s lift "
         "runs |" % c[0]["lift_runs"], "|---|---|---|---|---|---|"]
    for x in c:
        L.append("| %s | %s | %.4f | %.4f | +/- %.3f | %.0f s |" % (
            x["d"], x["D_cells"], fl(x, "r_over_R"), fl(x, "abs_error"), fl(x, "pinning_band_rR"), fl(x, "wall_s")))
    band = [fl(x, "pinning_band_rR") for x in c]
    d6, d12 = lift_check(r"^resolution, D/d = 16.7")
    pins = pinning_bands()
    L += ["", fill(
        "Richardson extrapolation: r/R = %.4f, observed order %.1f. The lift's zero converges fast; the pinning "
        "band, which is what a free-particle run sees, falls by a factor %s per doubling of d (%s). The paper's "
        "D/d = 16.7 at Re = 50 (validation A3 lift, `validation/report/a3_lift/`): %.4f at d = 6 (D = 100) and "
        "%.4f at d = 12 (D = 200), bands %s and %s. The d = %s runs cost 16 times the d = %s runs in lattice "
        "updates (4 times the cells, 4 times the steps for the same physical time) and took %.0f times as "
        "long." % (
            fl(c[0], "extrapolated"), fl(c[0], "observed_order"),
            " and ".join("%.1f" % (a / b) for a, b in zip(band, band[1:])),
            ", ".join("%s -> %s" % (a["d"], b["d"]) for a, b in zip(c, c[1:])),
            d6, d12, pins[("6", "100")], pins[("12", "200")], c[-1]["d"], c[-2]["d"],
            fl(c[-1], "wall_s") / fl(c[-2], "wall_s")))]
    return "\n".join(L)


def settling_table():
    s = rows("settling_convergence.csv")
    L = ["| boundary | r [cells] | box | LBM steps | U / U_ref | error | wall [s] |", "|---|---|---|---|---|---|---|"]
    for x in s:
        L.append("| %s | %s | %s^3 | %s | %.3f | %.1f %% | %.3g |" % (
            x["boundary"], x["r_cells"], x["N_cells"], x["lbm_steps"], fl(x, "U_over_Uref"), 100 * fl(x, "error"),
            fl(x, "wall_s")))
    by = {(x["boundary"], x["r_cells"]): x for x in s}
    half = [x for x in s if x["boundary"] == "halfway"]
    lin = [x for x in s if x["boundary"] == "linear"]
    orders = [math.log(fl(a, "error") / fl(b, "error")) / math.log(fl(b, "r_cells") / fl(a, "r_cells"))
              for a, b in zip(half, half[1:])]
    share = [fl(by[("linear", x["r_cells"])], "error") / fl(x, "error") for x in half]
    mid, top = lin[len(lin) // 2], half[-1]
    L += ["", fill(
        "The staircase sphere converges with observed orders %s between the resolutions (its hydrodynamic radius "
        "is off by a fraction of a cell); the interpolated boundary (`particle_boundary linear`) has %s of its "
        "error at each resolution (%s %%), and at r = %s is %s accurate than the staircase at r = %s, in 1/%.0f "
        "of the time." % (
            " and ".join("%.2f" % o for o in orders), fmt_range(share, 2, " to "),
            " / ".join("%.1f" % (100 * fl(x, "error")) for x in lin), mid["r_cells"],
            "more" if fl(mid, "error") < fl(top, "error") else "less", top["r_cells"],
            fl(top, "wall_s") / fl(mid, "wall_s")))]
    return "\n".join(L)


def mach_table():
    m = rows("mach.csv")
    L = ["| Re | tau | U_max [lattice] | Mach | r/R (zero lift) | wall [s] |", "|---|---|---|---|---|---|"]
    for x in m:
        L.append("| %s | %g | %.3f | %.2g | %.4f | %.0f |" % (
            x["Re"], fl(x, "tau"), fl(x, "U_max_lattice"), fl(x, "Mach"), fl(x, "r_over_R"), fl(x, "wall_s")))
    low = min(fl(x, "tau") for x in m)
    changes = [abs(fl(x, "change_from_lowest_Mach")) for x in m if fl(x, "tau") != low]
    L += ["", fill("Against tau = %g at the same Re the zero moves by %s in r/R." % (low, fmt_range(changes, 3)))]
    return "\n".join(L)


def main_job_particles():
    t = open(os.path.join(ROOT, "examples", "dense_channel", "main_job_summary.txt"), encoding="utf-8").read()
    m = re.search(r"^particles: (\d+), LBM steps: (\d+)", t, re.M)
    w = re.search(r"^wall time: ([\d.]+) s", t, re.M)
    return int(m.group(1)), int(m.group(2)), float(w.group(1))


def mach_suspension_table():
    ms = rows("mach_suspension.csv")
    L = ["| Re_0 | tau | U_max [lattice] | LBM steps | P_f | <\\|y_r\\|> | wall [s] |", "|---|---|---|---|---|---|---|"]
    for x in ms:
        L.append("| %s | %s | %.3f | %s | %.3f | %.3f | %.0f |" % (
            x["re0"], x["tau"], fl(x, "U_max_lattice"), x["lbm_steps"], fl(x, "P_f_end"), fl(x, "yr_end"),
            fl(x, "wall_s")))
    base = {x["re0"]: x for x in ms if x["tau"] == "1.1"}
    slow = [x for x in ms if x["tau"] != "1.1"]
    n = main_job_particles()[0]
    dpf = [fl(x, "P_f_end") - fl(base[x["re0"]], "P_f_end") for x in slow]
    mach = [abs(fl(x, "change_from_lowest_Mach")) for x in rows("mach.csv")]
    L += ["", fill(
        "A %s times lower lattice speed changes P_f by %s (%s of %d disks) and <|y_r|> by %s at %s times the cost. "
        "These runs are at %.0f %% of the paper's length (1e6 LBM steps) and not steady, so the differences are an "
        "upper bound of the Mach effect mixed with the spread between two trajectories of the same suspension; the "
        "single-disk equilibrium above bounds the Mach effect on the lift itself to %.3f." % (
            " or ".join("%.0f" % (fl(base[x["re0"]], "U_max_lattice") / fl(x, "U_max_lattice")) for x in slow),
            " and ".join("%+.2f" % d for d in dpf), " and ".join("%.0f" % abs(d * n) for d in dpf), n,
            joined(["%+.3f" % (fl(x, "yr_end") - fl(base[x["re0"]], "yr_end")) for x in slow], " and "),
            " and ".join("%.1f" % (fl(x, "wall_s") / fl(base[x["re0"]], "wall_s")) for x in slow),
            100 * int(list(base.values())[0]["lbm_steps"]) / 1e6, max(mach)))]
    return "\n".join(L)


def study_case(case):
    with open(os.path.join(ROOT, "validation", "study", "report_full", "cases.csv"), newline="") as f:
        return [x for x in csv.DictReader(f) if x["case"] == case][0]


def a1_errors():
    a1 = validation_result("a1_poiseuille")
    return {coll: float(re.findall(r"[\d.]+e[-+]\d+|[\d.]+", c["measured"])[0]) for coll in ("bgk", "trt")
            for c in a1["checks"] if c["name"].startswith(coll + ":")}


def convergence_recommended():
    d6, d12 = lift_check(r"^resolution, D/d = 16.7")
    pins = pinning_bands()
    n, steps, wall = main_job_particles()
    study = study_case("phi0.01_Re4_d6_s1")
    a1 = a1_errors()
    cases = mlups_by_case()
    l3 = machine()["l3_mib"]
    trt_bgk = [fl(cases[(c, p, "TRT")][t], "MLUPS") / fl(cases[(c, p, "BGK")][t], "MLUPS")
               for (c, p, coll) in cases if coll == "BGK" and (c, p, "TRT") in cases
               and fl(cases[(c, p, "BGK")]["1"], "pop_MiB") > l3 for t in ("1",)]
    ok, first = force_limits("stress.csv")
    p_tau = [smallest_stable_tau("stress_paper_coupling.csv", c) for c in ("bgk", "trt")]
    return "\n".join([
        bullet("quick look: the paper's channel at d = 6 (D = 100), tau = 1.1, BGK, `subcycle 150` (Table I), "
               "defaults otherwise. The zero of the lift within %.3f in r/R of d = 12's (D/d = 16.7, validation "
               "A3), but with the paper's coupling a free particle can be held %s in r/R away from it; the main "
               "job (d = 12, %d LBM steps) took %.0f s (`examples/dense_channel/main_job_summary.txt`)." % (
                   abs(d12 - d6), pins[("6", "100")], steps, wall)),
        bullet("paper-equivalent: the same, with the paper's d = 6 and 12 and up to 1e6 LBM steps per case "
               "(`validation/study/run_study.py --preset full`; its case phi = 1 %%, d = 6, Re_0 = 4 ran %s LBM "
               "steps in %.1f min, `validation/study/report_full/cases.csv`)." % (
                   study["lbm_steps"], fl(study, "wall_s") / 60)),
        bullet("publication accuracy: at least 12 cells per diameter for free particles (pinning band %s at "
               "D/d = 16.7, D = 200, validation A3; 16 times the cost of d = 6), TRT (validation A1's Poiseuille "
               "error %s against BGK's %s, at %s times BGK's MLUPS out of cache, `results/mlups.csv`), "
               "tau <= 0.8 when the channel's U_max exceeds 0.3 (Re_0 >= 100 at D = 100: at tau = 1.1 the "
               "stress tests run U_max %.2f and stop at %.2f), and the defaults `gauge_pressure yes` and "
               "`mass_correction 100`. With the paper's coupling TRT runs the dense channel down to tau = %g "
               "only, BGK down to %g (stress tests)." % (
                   pins[("12", "200")], sci(a1["trt"]), sci(a1["bgk"]), fmt_range(trt_bgk, 2, " to "),
                   u_max_at(ok, 1.1), u_max_nominal(first), p_tau[1], p_tau[0]))])


def files():
    return {"benchmarks/convergence/README.md": {
        "convergence-resolution": convergence_table(),
        "convergence-settling": settling_table(),
        "convergence-mach": mach_table(),
        "convergence-mach-suspension": mach_suspension_table(),
        "convergence-recommended": convergence_recommended(),
    }}


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
