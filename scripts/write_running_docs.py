"""Writes the measured figures of fix_lbm_coupling/doc/running.md from the
stored results, into the blocks marked `<!-- BEGIN generated:NAME -->` ...
`<!-- END generated:NAME -->`:

    /usr/bin/python3 scripts/write_running_docs.py [--check]

Reads benchmarks/results/ (coupling_split.csv and .md from
benchmarks/coupling/run_split.sh, settling_convergence.csv from
benchmarks/convergence/run_settling.sh, stress.csv and
stress_paper_coupling.csv from benchmarks/stress/run_stress.sh) and
validation/report/ (the A3 lift and migration cases), through the readers of
benchmarks/bench_readme_common.py. scripts/write_generated_docs.py calls it
with the other writers. --check changes nothing and exits 1 if the page
differs from what this writes (scripts/check_generated_docs.sh). Standard
library only.
"""
import os
import re
import statistics
import sys
import textwrap

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))
import generated_blocks  # noqa: E402
import bench_readme_common  # noqa: E402  (the readers of the results)

PAGE = "fix_lbm_coupling/doc/running.md"


def fill(s, indent=""):
    """Wrapped to 76 columns with the block's indent (generated_blocks adds the indent)."""
    return textwrap.fill(s, 76 - len(indent), break_on_hyphens=False, break_long_words=False)


def adaptive(b):
    r = b.rows("coupling_split.csv")
    fl = b.fl

    def per_step(case, flag):
        return statistics.mean(fl(x, "wall_s") / fl(x, "lbm_step") for x in r
                               if x["case"] == case and x["adaptive"] == flag)

    def seed1(case):
        return [x for x in r if x["case"] == case and x["adaptive"] == "1" and x["seed"] == "1"][0]
    main, dense = seed1("main_job"), seed1("phi0.30")
    seeds = len({x["seed"] for x in r if x["case"] == "main_job"})
    return fill(
        "Measured (`benchmarks/results/coupling_split.md`, %s; `benchmarks/coupling/run_split.sh`): in the main "
        "job's channel (phi = 10 %%, %s LBM steps, seed 1) the adaptive sub-cycle ran %s of the LBM steps as one "
        "DEM step and sub-cycled the other %s, at phi = 30 %% %s and %s. Per LBM step, over %d packings, it runs "
        "%.2f times as fast as the fixed sub-cycle at phi = 10 %% and %.2f times at 30 %%; the lone disk, every "
        "LBM step one DEM step, %.2f times." % (
            b.written_on("coupling_split.md"), main["lbm_step"], main["single_steps"], main["subcycled_steps"],
            dense["single_steps"], dense["subcycled_steps"], seeds,
            per_step("main_job", "0") / per_step("main_job", "1"), per_step("phi0.30", "0") / per_step("phi0.30", "1"),
            per_step("lone_disk", "0") / per_step("lone_disk", "1")))


def mass(b):
    default = {x["case"]: x for x in b.rows("stress.csv")}
    paper = {x["case"]: x for x in b.rows("stress_paper_coupling.csv")}
    drift = lambda rows, case: b.sci(b.fl(rows[case], "mass_drift"), sign=True)
    return fill(
        "Over %s LBM steps of the main job's case the fluid mass drifts by %s without `mass_correction` and by "
        "%s with it (`benchmarks/results/stress.csv`, the dense-channel deck's default coupling); with the "
        "paper's coupling by %s and %s (`stress_paper_coupling.csv`; `benchmarks/stress/README.md`)." % (
            default["long_no_correction"]["lbm_steps"], drift(default, "long_no_correction"),
            drift(default, "long_mass_correction"), drift(paper, "long_no_correction"),
            drift(paper, "long_mass_correction")), "  ")


def a3(b):
    pins = b.pinning_bands()
    lab = {r["tau"]: r for r in b.lift_notes("lab r/R")}
    mig = b.validation_result("a3_migration")
    eq = {(r["coupling"], r["d"], r["Re"], r["y0"], r["variant"]): r for n in mig["notes"]
          for t in b.md_tables(n) for r in t if "across the lattice [U_max]" in r}
    free = float(eq[("galilean, linear", "6", "50", "40", "-")]["r/R"])
    moving = [c for c in mig["checks"] if c["name"].startswith("[galilean, linear, frame 0.7] free disk")][0]
    largest = float(moving["measured"].split()[-1])
    return fill(
        "Validation A3 (`validation/report/a3_lift/`, `a3_migration/`; validation/README.md): the pinning band is %s in "
        "r/R at d = 6 (D = 100) and %s at d = 12 (D = 200); the free galilean disk (d = 6, Re = 50, y0 = 40) "
        "ends %.3f off the co-moving zero at tau 1.1 in the laboratory frame (at tau 0.8 the laboratory-frame "
        "zero of the lift lies %.3f off it), and with the lattice moving at 0.7 U_max the free disks (y0 = 40) "
        "end within %.3f of the zeros at all %s pairs (d, Re)." % (
            pins[("6", "100")], pins[("12", "200")], abs(free - float(lab["1.1"]["co-moving r/R"])),
            abs(float(lab["0.8"]["difference"])), largest, re.search(r"(\d+) \(d, Re\)", moving["name"]).group(1)),
        "  ")


def settling(b):
    s = {(x["boundary"], x["r_cells"]): x for x in b.rows("settling_convergence.csv")}
    lin, half = s[("linear", "5")], s[("halfway", "5")]
    return fill(
        "Settling sphere of r = %s cells in a %s^3 box: %.3f of the corrected Stokes velocity against the "
        "staircase's %.3f (`benchmarks/results/settling_convergence.md`; test `lbdem_settling_sphere_linear`)." % (
            lin["r_cells"], lin["N_cells"], b.fl(lin, "U_over_Uref"), b.fl(half, "U_over_Uref")), "  ")


def files():
    b = bench_readme_common
    return {PAGE: {"running-adaptive": adaptive(b), "running-mass": mass(b), "running-a3": a3(b),
                   "running-settling": settling(b)}}


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
