"""The blocks of the section "In brief" of benchmarks/README.md, which
benchmarks/write_readme_tables.py writes: bench-stress from
benchmarks/results/stress.csv, bench-convergence from convergence.csv,
mach.csv, settling_convergence.csv and mach_suspension.csv,
bench-recommended from the A3 lift and migration of validation/report/ with
convergence.csv, settling_convergence.csv and coupling_split.csv, and
bench-measured from mlups, error_vs_time and stability_map (read through
bench_readme_common.py). Standard library only.
"""
import os
import re
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from bench_readme_common import (bullet, error_of, error_rows, fill, fl, md_tables, mlups_by_case,  # noqa: E402
                                 rows, stability, stream, validation_result)


def stress_sentence():
    r = {x["case"]: x for x in rows("stress.csv")}
    done = lambda x: x["outcome"] == "completed"
    taus = [x for k, x in r.items() if k.startswith("tau")]
    low = min(fl(x, "tau") for x in taus if done(x))
    all_low = all(done(x) for x in taus)
    force = sorted([x for k, x in r.items() if k.startswith("force_")], key=lambda x: fl(x, "re0"))
    ran = [x for x in force if done(x)]
    stopped = [x for x in force if not done(x)]
    re_ran = sorted({fl(x, "re0") for x in ran})
    re_stopped = sorted({fl(x, "re0") for x in stopped})
    walls = sorted([x for k, x in r.items() if k.startswith("wall_impact")], key=lambda x: x["case"])
    walls_ok = [x["case"].split("_v")[1] for x in walls if done(x)]
    walls_stopped = [x for x in walls if not done(x)]
    nonfinite = sum(int(x["nonfinite_fields"]) for x in r.values())
    total = sum(fl(x, "wall_s") for x in r.values())
    return fill(
        "Stress tests (`bash benchmarks/stress/run_stress.sh`, %.0f s of runs; `results/stress.md`, the cases "
        "in `benchmarks/stress/README.md`): phi = 50 %% at Re_0 = 100 %s; at the lattice speed of Re_0 = 40 "
        "(flow developed from the start) the dense channel %s 5000 steps at every tau down to %s with BGK and "
        "TRT with the default coupling; at tau = 1.1, BGK and TRT, Re_0 = %s run%s (lattice speed up to %s) and "
        "Re_0 = %s %s %s; a heavy disk driven at a wall at %s lattice units is stopped by the lubrication before contact, at "
        "%s %s; a settling packed bed under the flow %s; 1e5 LBM steps drift the fluid mass by %.1e without "
        "`mass_correction` and %.0e with it. %s field file holds a non-finite value, and %s stable case trips "
        "the watchdog." % (
            total, "runs" if done(r["dense50_re100"]) else "does not run",
            "runs" if all_low else "does not run", "%g" % low,
            " and ".join("%g" % x for x in re_ran), "" if len(re_ran) > 1 else "s",
            max(x["max_lattice_speed"] for x in ran), " and ".join("%g" % x for x in re_stopped),
            "are" if len(re_stopped) > 1 else "is",
            "stopped by the watchdog at step %s" % stopped[0]["stopped_at"] if stopped and stopped[0]["stopped_at"]
            else "stopped by the watchdog", " and ".join(walls_ok),
            " and ".join(x["case"].split("_v")[1] for x in walls_stopped),
            "(Mach %.2f) by the watchdog" % (float(walls_stopped[0]["case"].split("_v")[1]) * 3 ** 0.5)
            if walls_stopped else "as well", "runs" if done(r["packed_bed"]) else "does not run",
            fl(r["long_no_correction"], "mass_drift"), fl(r["long_mass_correction"], "mass_drift"),
            "No" if nonfinite == 0 else "%d" % nonfinite,
            "no" if all(done(x) or x["outcome"].startswith("stopped") for x in r.values()) else "a"))


def convergence_sentence():
    c = rows("convergence.csv")
    m = rows("mach.csv")
    s = rows("settling_convergence.csv")
    ms = rows("mach_suspension.csv")

    def settle(boundary):
        return " / ".join("%.1f" % (100 * fl(x, "error")) for x in s if x["boundary"] == boundary)
    radii = " / ".join(x["r_cells"] for x in s if x["boundary"] == "halfway")
    base = {x["re0"]: x for x in ms if x["tau"] == "1.1"}
    slow = [x for x in ms if x["tau"] != "1.1"]
    return fill(
        "Accuracy against cost (`benchmarks/convergence/README.md`, `results/convergence.md`, `mach.md`, "
        "`settling_convergence.md`, `mach_suspension.md`): the single-disk equilibrium of validation A3 from its "
        "lift converges with order %.1f in the resolution (D/d = %s, Re = %s: r/R %s at d = %s, extrapolated "
        "%.4f), while the band in which the spurious force of a disk crossing the lattice can hold a free disk "
        "shrinks from +/- %s; the Mach number (tau 1.1 against 0.8 and 0.65 at the same Re) moves it by at most "
        "%.3f. The settling sphere's terminal velocity (a/L = 0.1) converges at first order with the staircase, "
        "%s %% below the corrected Stokes velocity at r = %s cells, and with `particle_boundary linear` %s %% "
        "(`benchmarks/convergence/run_settling.sh`). In the suspension (the main job's channel, the same "
        "physical time), a %s times lower lattice speed changes P_f by %s and <|y_r|> by %s at %s times the cost "
        "(`run_mach_suspension.sh`, not yet steady)." % (
            fl(c[0], "observed_order"), c[0]["D_over_d"], c[0]["Re"],
            " / ".join("%.4f" % fl(x, "r_over_R") for x in c), " / ".join(x["d"] for x in c),
            fl(c[0], "extrapolated"), " to +/- ".join("%.3f" % fl(x, "pinning_band_rR") for x in c),
            max(abs(fl(x, "change_from_lowest_Mach")) for x in m), settle("halfway"), radii, settle("linear"),
            " or ".join("%.0f" % (fl(base[x["re0"]], "U_max_lattice") / fl(x, "U_max_lattice")) for x in slow),
            " / ".join("%+.2f" % (fl(x, "P_f_end") - fl(base[x["re0"]], "P_f_end")) for x in slow),
            " / ".join("%+.3f" % (fl(x, "yr_end") - fl(base[x["re0"]], "yr_end")) for x in slow),
            " / ".join("%.1f" % (fl(x, "wall_s") / fl(base[x["re0"]], "wall_s")) for x in slow)))


def recommended_table():
    lift = validation_result("a3_lift")
    mig = validation_result("a3_migration")

    def measured(res, pattern):
        found = [c for c in res["checks"] if re.search(pattern, c["name"])]
        return [float(x) for x in re.findall(r"\d+\.\d+", found[0]["measured"])]
    d6, d12 = measured(lift, r"^resolution, D/d = 16.7")
    eq = {(r["coupling"], r["d"], r["Re"], r["y0"], r["variant"]): r for n in mig["notes"]
          for t in md_tables(n) for r in t if "across the lattice [U_max]" in r}
    moving = float(eq[("galilean, linear, frame 0.7", "6", "50", "40", "-")]["r/R"])
    lab = float(eq[("galilean, linear", "6", "50", "40", "-")]["r/R"])
    fine = float(eq[("galilean, linear", "12", "50", "40", "Dc=200")]["r/R"])
    labco = [r for n in lift["notes"] for t in md_tables(n) for r in t if "lab r/R" in r]
    lab08 = [r for r in labco if r["tau"] == "0.8"][0]["lab r/R"]
    pins = {(r["d"], r["D"]): r["pinning band in r/R"] for n in lift["notes"] for t in md_tables(n) for r in t
            if "pinning band in r/R" in r}
    band12 = [x for x in rows("convergence.csv") if x["d"] == "12" and x["D_cells"] == "100"][0]
    settle = {(x["boundary"], x["r_cells"]): fl(x, "error") for x in rows("settling_convergence.csv")}
    split = [x for x in rows("coupling_split.csv") if x["case"] == "main_job" and x["adaptive"] == "0"]
    per_step = statistics.mean(fl(x, "wall_s") / fl(x, "lbm_step") for x in split)
    return "\n".join([
        "| use | settings | single-disk equilibrium | free particles held within | cost |", "|---|---|---|---|---|",
        "| quick look | the paper's channel, d = 6 (D = 100), tau 1.1, BGK, `subcycle 150`, `exchange galilean "
        "particle_boundary linear`, the lattice moving with the particles (`frame_velocity`: 0.7 U_max for a "
        "single disk, as validation A3 runs it; a suspension's mean particle speed for a dense one, "
        "validation/study/README.md) | %.3f "
        "(free disk %.4f on the lattice at 0.7 U_max against the zero lift %.4f-%.4f at d = 6 and 12; in the "
        "laboratory frame %.4f) | not pinned | the main job's channel (d = 12): %.1e s per LBM step "
        "(`results/coupling_split.md`) |" % (abs(moving - d6), moving, d6, d12, lab, per_step),
        "| paper's method | the same with `exchange standard particle_boundary halfway` (Ladd's staircase) | "
        "%.3f (zero lift, d = 6 against 12) | %s in r/R (d = 6), %s (d = 12, D/d = 8.3) | not measured apart |" % (
            abs(d12 - d6), pins[("6", "100")], "+/- %.3f" % fl(band12, "pinning_band_rR")),
        "| publication accuracy | >= 12 cells per diameter at the channel's D/d (D = 200 for D/d = 16.7), TRT, "
        "tau <= 0.8 (lattice speed of the disks <= 0.06), `exchange galilean particle_boundary linear` "
        "(settling: %.1f %% at r = 5 instead of %.1f %%) | %.3f (free disk at d = 12, D = 200: %.4f; laboratory "
        "zero at tau 0.8: %s) | not pinned | 16 times the lattice updates of d = 6 per physical time |" % (
            100 * settle[("linear", "5")], 100 * settle[("halfway", "5")], abs(fine - d12), fine, lab08)])


def measured_bullets():
    s = stream()
    cases = mlups_by_case()
    g = cases[("D2Q9:4000x4000", "double", "BGK")]
    g3 = cases[("D3Q19:256", "double", "BGK")]
    gs = cases[("D2Q9:4000x4000", "single", "BGK")]
    small = cases[("D2Q9:500x100", "double", "BGK")]
    res = sorted({int(x["resolution"]) for x in error_rows() if x["case"] == "poiseuille"})
    trt = max(error_of("poiseuille", "TRT", "double", n) for n in res)
    single = [error_of("poiseuille", c, "single", n) for c in ("BGK", "TRT") for n in res if n >= 64]
    st = stability()
    taus = sorted({k[2] for k in st}, key=float)
    u = lambda f, c, t: fl(st[(f, c, t)], "u_stable")
    near = [t for t in taus if float(t) < 2][-1]
    return "\n".join([
        bullet("STREAM copy %s GB/s (ordinary stores) and %s GB/s (streaming stores) on one core, %s / %s "
               "on two; in-place update %s / %s." % (
                   s["1"]["copy_GBs"], s["1"]["nt_GBs"], s["2"]["copy_GBs"], s["2"]["nt_GBs"],
                   s["1"]["update_GBs"], s["2"]["update_GBs"])),
        bullet("D2Q9 4000^2 double BGK: %.1f / %.1f MLUPS (1 / 2 threads), %.2f / %.2f of the streaming-store "
               "limit; D3Q19 256^3 double BGK: %.1f / %.1f MLUPS (%.2f / %.2f); single precision D2Q9: %.0f / %.0f. "
               "The paper's 500 x 100 channel (in cache): %.0f / %.0f MLUPS." % (
                   fl(g["1"], "MLUPS"), fl(g["2"], "MLUPS"), fl(g["1"], "ratio_nt"), fl(g["2"], "ratio_nt"),
                   fl(g3["1"], "MLUPS"), fl(g3["2"], "MLUPS"), fl(g3["1"], "ratio_nt"), fl(g3["2"], "ratio_nt"),
                   fl(gs["1"], "MLUPS"), fl(gs["2"], "MLUPS"), fl(small["1"], "MLUPS"), fl(small["2"], "MLUPS"))),
        bullet("Error against run time (`error_vs_time.png`): Poiseuille BGK %.1e -> %.1e from D = %d to %d "
               "(%.2g s at D = %d), TRT at most %.1e; single precision storage ends at %.0e .. %.0e "
               "at D >= 64 (it freezes once per-step changes fall below its rounding)." % (
                   error_of("poiseuille", "BGK", "double", res[0]), error_of("poiseuille", "BGK", "double", res[-1]),
                   res[0], res[-1], error_of("poiseuille", "BGK", "double", res[-1], "wall_seconds"), res[-1],
                   trt, min(single), max(single))),
        bullet("Stability map (`stability_map.png`): largest stable lattice velocity on a thin periodic shear "
               "layer from %.2f (BGK) / %.2f (TRT) at tau = %s to %.2f / %.2f at tau = %s; on a smooth shear "
               "wave TRT is the more stable (%.2f against %.2f at tau = %s)." % (
                   u("shear_layer", "BGK", taus[0]), u("shear_layer", "TRT", taus[0]), taus[0],
                   u("shear_layer", "BGK", near), u("shear_layer", "TRT", near), near,
                   u("shear_wave", "TRT", taus[0]), u("shear_wave", "BGK", taus[0]), taus[0])),
    ])
