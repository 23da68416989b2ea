"""Writes the measured figures of benchmarks/README.md and of the READMEs of
benchmarks/stress, benchmarks/parallel and benchmarks/convergence from the
stored results, into the blocks marked `<!-- BEGIN generated:NAME -->` ...
`<!-- END generated:NAME -->`:

    /usr/bin/python3 benchmarks/write_readme_tables.py [--check]

Reads benchmarks/results/ (what run_all.sh, bench_skips, coupling/run_split.sh,
engines/run_engines.sh, stress/run_stress.sh, parallel/run_scaling.sh and the
convergence scripts wrote there; stress_paper_coupling.csv is the stress.csv
that run_stress.sh wrote with the paper's coupling, kept for the comparison),
for the A3 and A1 figures and the recommended settings validation/report/,
and examples/dense_channel/main_job_summary.txt and
validation/study/report_full/cases.csv for two run times. The
drivers call it through scripts/write_generated_docs.py. --check changes
nothing and exits 1 if a README differs from what this writes
(scripts/check_generated_docs.sh). Standard library only.
"""
import csv
import json
import math
import os
import re
import statistics
import sys
import textwrap

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import generated_blocks  # noqa: E402
from generated_blocks import fmt_range, md_tables  # noqa: E402

RESULTS = os.path.join(HERE, "results")
VALIDATION = os.path.join(ROOT, "validation", "report")


def rows(name):
    with open(os.path.join(RESULTS, name), newline="") as f:
        return list(csv.DictReader(f))


def text(name):
    return open(os.path.join(RESULTS, name), encoding="utf-8").read()


def fill(s):
    return textwrap.fill(s, 76, break_on_hyphens=False, break_long_words=False)


def bullet(s):
    return textwrap.fill(s, 76, initial_indent="- ", subsequent_indent="  ", break_on_hyphens=False,
                         break_long_words=False)


def fl(r, key):
    return float(r[key])


def label(case):
    """'D2Q9:4000x4000' -> 'D2Q9 4000^2', 'D3Q19:256' -> 'D3Q19 256^3', 'D2Q9:500x100' -> 'D2Q9 500 x 100'."""
    lattice, size = case.split(":")
    if "x" in size:
        a, b = size.split("x")
        return "%s %s^2" % (lattice, a) if a == b else "%s %s x %s" % (lattice, a, b)
    return "%s %s^3" % (lattice, size)


# ---------------------------------------------------------------- machine and run

def machine():
    t = text("machine.txt")
    model = re.search(r"Model name:\s*(.+)", t).group(1).strip()
    cpus = re.search(r"CPU\(s\):\s*(\d+)", t).group(1)
    l2 = re.search(r"L2 cache:\s*(.+)", t).group(1).strip()
    l3 = re.search(r"L3 cache:\s*(.+)", t).group(1).strip()
    loads = [float(x) for x in re.findall(r"load average: ([\d.]+)", t)]
    times = re.findall(r"\[(bench_\w+): (\d+) s\]", t)
    l3_mib = float(re.match(r"([\d.]+) MiB", l3).group(1))
    return dict(model=model, cpus=cpus, l2=l2, l3=l3, l3_mib=l3_mib, loads=loads, times=times)


def results_header():
    m = machine()
    return fill("Measured on a %s-core machine (%s; L2 %s, L3 %s as it reports it; `results/machine.txt`) by "
                "`run_all.sh`, the load average %s at the start and %s at the end of the run; %s." % (
                    m["cpus"], m["model"], m["l2"], m["l3"], m["loads"][0], m["loads"][-1],
                    ", ".join("%s %s s" % (name, s) for name, s in m["times"])))


# ---------------------------------------------------------------- bench_mlups

def stream():
    """{threads: {copy_GBs, nt_GBs, update_GBs}} as bench_mlups printed them (results/mlups.txt)."""
    keys = {"copy, ordinary stores": "copy_GBs", "copy, streaming stores": "nt_GBs", "in-place update": "update_GBs"}
    out = {}
    for threads, what, value in re.findall(r"^\s+(\d+) threads?\s+(copy, ordinary stores|copy, streaming stores|"
                                           r"in-place update)\s+([\d.]+) GB/s", text("mlups.txt"), re.M):
        out.setdefault(threads, {})[keys[what]] = value
    return out


def stream_table():
    L = ["| threads | copy, ordinary stores | copy, streaming stores | in-place update |",
         "| ---: | ---: | ---: | ---: |"]
    for threads, r in sorted(stream().items(), key=lambda kv: int(kv[0])):
        L.append("| %s | %s | %s | %s |" % (threads, r["copy_GBs"], r["nt_GBs"], r["update_GBs"]))
    return "\n".join(L)


def mlups_by_case():
    out = {}
    for r in rows("mlups.csv"):
        out.setdefault((r["case"], r["precision"], r["collision"]), {})[r["threads"]] = r
    return out


def mlups_block():
    l3 = machine()["l3_mib"]
    cases = mlups_by_case()
    out_of_cache = [k for k, v in cases.items() if fl(v["1"], "pop_MiB") > l3]
    in_cache = [k for k, v in cases.items() if fl(v["1"], "pop_MiB") <= l3]
    L = ["| case | precision | collision | MLUPS 1 / 2 threads | ratio_nt 1 / 2 threads |",
         "| --- | --- | --- | ---: | ---: |"]
    for k in out_of_cache:
        v = cases[k]
        L.append("| %s | %s | %s | %.1f / %.1f | %.2f / %.2f |" % (
            label(k[0]), k[1], k[2], fl(v["1"], "MLUPS"), fl(v["2"], "MLUPS"), fl(v["1"], "ratio_nt"),
            fl(v["2"], "ratio_nt")))
    s = stream()["1"]
    updates = [fl(v[t], "ratio_update") for k in out_of_cache for v in [cases[k]] for t in ("1", "2")]
    big3d = [int(v[t]["steps"]) for k in out_of_cache if k[0].startswith("D3Q19") for v in [cases[k]]
             for t in ("1", "2")]
    L += ["", fill(
        "The in-place update moves more than a streaming-store copy (%s against %s GB/s on one core: no "
        "write-allocate and no non-temporal eviction), so ratio_nt above 1 is possible; against the in-place "
        "update bandwidth the out-of-cache ratios are %s (`ratio_update`). The %s lattices run only %d to %d "
        "steps in the timed windows, so their two-thread figures scatter." % (
            s["update_GBs"], s["nt_GBs"], fmt_range(updates, 2, " to "),
            " and ".join(sorted({label(k[0]) for k in out_of_cache if k[0].startswith("D3Q19")})),
            min(big3d), max(big3d)))]
    parts = {}
    for k in in_cache:
        parts.setdefault(k[0], []).append(k)
    sentences = []
    for case, keys in parts.items():
        v0 = cases[keys[0]]["1"]
        items = []
        for k in keys:
            if k[2] != "BGK":
                continue
            v = cases[k]
            items.append("%.0f / %.0f (%s BGK)" % (fl(v["1"], "MLUPS"), fl(v["2"], "MLUPS"), k[1]))
        sentences.append("%s (%.1f MiB): %s" % (label(case), fl(v0, "pop_MiB"), ", ".join(items)))
    L += ["", fill("In cache (MLUPS on 1 / 2 threads): %s." % "; ".join(sentences))]
    return "\n".join(L)


def kernel_variants():
    r = rows("kernel_variants.csv")
    by = {}
    for x in r:
        by.setdefault((x["case"], x["precision"], x["collision"], x["threads"]), {})[x["variant"]] = x
    ratios = [fl(v["zmm"], "MLUPS") / fl(v["library"], "MLUPS") for v in by.values() if "zmm" in v and "library" in v]

    def nt(variant):
        return fmt_range([fl(x, "ratio_nt") for x in r if x["variant"] == variant], 2, " to ")
    return fill("The two agree to %s (largest max_diff %.1e) and run at ratio_nt %s (library) and %s (`zmm`); "
                "`zmm` over library in MLUPS: %s (`results/kernel_variants.txt`)." % (
                    "the bit" if max(fl(x, "max_diff") for x in r) == 0 else "rounding",
                    max(fl(x, "max_diff") for x in r), nt("library"), nt("zmm"), fmt_range(ratios, 2, " to ")))


# ---------------------------------------------------------------- bench_error_vs_time

def error_rows():
    return rows("error_vs_time.csv")


def poiseuille_table():
    r = [x for x in error_rows() if x["case"] == "poiseuille"]
    res = sorted({int(x["resolution"]) for x in r})
    cols = [("BGK", "double"), ("BGK", "single"), ("TRT", "double"), ("TRT", "single")]
    L = ["| D | BGK double | BGK single | TRT double | TRT single |", "| ---: | ---: | ---: | ---: | ---: |"]
    for n in res:
        cells = []
        for coll, prec in cols:
            x = [y for y in r if int(y["resolution"]) == n and y["collision"] == coll and y["precision"] == prec][0]
            status = "" if x["status"] == "converged" else " " + x["status"]
            cells.append("%.2e%s (%s s)" % (fl(x, "error"), status, "%.2g" % fl(x, "wall_seconds")))
        L.append("| %d | %s |" % (n, " | ".join(cells)))
    return "\n".join(L)


def shear_table():
    r = [x for x in error_rows() if x["case"] == "shear_wave"]
    res = sorted({int(x["resolution"]) for x in r})
    cols = [("BGK", "double"), ("BGK", "single"), ("TRT", "double"), ("TRT", "single")]
    L = ["| N | BGK double | BGK single | TRT double | TRT single |", "| ---: | ---: | ---: | ---: | ---: |"]
    for n in res:
        cells = []
        for coll, prec in cols:
            x = [y for y in r if int(y["resolution"]) == n and y["collision"] == coll and y["precision"] == prec][0]
            cells.append("%.2e / %.2e" % (fl(x, "error"), fl(x, "decay_rate_error")))
        L.append("| %d | %s |" % (n, " | ".join(cells)))
    return "\n".join(L)


def error_of(case, coll, prec, n, key="error"):
    return fl([x for x in error_rows() if x["case"] == case and x["collision"] == coll and x["precision"] == prec
               and int(x["resolution"]) == n][0], key)


def poiseuille_sentence():
    res = sorted({int(x["resolution"]) for x in error_rows() if x["case"] == "poiseuille"})
    top = res[-1]
    single = [error_of("poiseuille", c, "single", top) for c in ("BGK", "TRT")]
    return fill("At D = %d single precision's error is %.0f times BGK double's discretisation error (TRT "
                "single against BGK double)." % (top, single[1] / error_of("poiseuille", "BGK", "double", top)))


def shear_sentence():
    res = sorted({int(x["resolution"]) for x in error_rows() if x["case"] == "shear_wave"})
    prof = [error_of("shear_wave", "TRT", "double", n) / error_of("shear_wave", "BGK", "double", n) for n in res]
    rate = [error_of("shear_wave", "TRT", "double", n, "decay_rate_error") /
            error_of("shear_wave", "BGK", "double", n, "decay_rate_error") for n in res]
    top = res[-1]
    x = [y for y in error_rows() if y["case"] == "shear_wave" and int(y["resolution"]) == top]
    return fill(
        "TRT's errors (double) are %s (profile) and %s (decay rate) of BGK's. At N = %d single precision's "
        "decay-rate error is %.1f times double's for TRT, with the %s sign. Run times at N = %d (%d cells, "
        "%s steps): %s s." % (
            fmt_range(prof, 2), fmt_range(rate, 2), top,
            abs(error_of("shear_wave", "TRT", "single", top, "decay_rate_error") /
                error_of("shear_wave", "TRT", "double", top, "decay_rate_error")),
            "opposite" if error_of("shear_wave", "TRT", "single", top, "decay_rate_error") *
            error_of("shear_wave", "TRT", "double", top, "decay_rate_error") < 0 else "same",
            top, top * top, x[0]["steps"], fmt_range([fl(y, "wall_seconds") for y in x], 2, " to ")))


# ---------------------------------------------------------------- bench_stability_map

def stability():
    out = {}
    for x in rows("stability_map.csv"):
        out[(x["flow"], x["collision"], "%.3f" % fl(x, "tau"))] = x
    return out


def u_cell(x):
    return ">= 1" if not x["u_unstable"] else "%.3f" % fl(x, "u_stable")


def stability_table():
    s = stability()
    taus = sorted({k[2] for k in s}, key=float)
    L = ["| tau | shear layer BGK | shear layer TRT | shear wave BGK | shear wave TRT |",
         "| ---: | ---: | ---: | ---: | ---: |"]
    for tau in taus:
        L.append("| %s | %s |" % (tau, " | ".join(u_cell(s[(f, c, tau)]) for f in ("shear_layer", "shear_wave")
                                                  for c in ("BGK", "TRT"))))
    return "\n".join(L)


def stability_sentence():
    s = stability()
    taus = sorted({k[2] for k in s}, key=float)
    low, top = taus[0], taus[-1]
    u = lambda f, c, t: fl(s[(f, c, t)], "u_stable")
    mach = lambda f, c, t: fl(s[(f, c, t)], "mach_stable")
    others = [(f, c) for f in ("shear_layer", "shear_wave") for c in ("BGK", "TRT") if (f, c) != ("shear_layer", "TRT")]
    agree = [abs(u("shear_layer", "TRT", t) / u("shear_layer", "BGK", t) - 1) for t in taus if float(t) >= 0.54]
    return fill(
        "At tau = %s the limit is U = %s (Mach %s) except for TRT on the shear layer (%.2f against BGK's %.2f); "
        "at tau = %s it is the top of the search, U = 1 (Mach %.2f), or just below. On the smooth shear wave TRT "
        "is the more stable near tau = 1/2 (%.0f %% at %s). From tau = 0.54 on, the two agree within %.0f %% on "
        "the shear layer." % (
            low, fmt_range([u(f, c, low) for f, c in others], 2, " to "),
            fmt_range([mach(f, c, low) for f, c in others], 2, " to "),
            u("shear_layer", "TRT", low), u("shear_layer", "BGK", low), top,
            max(mach(f, c, top) for f in ("shear_layer", "shear_wave") for c in ("BGK", "TRT")),
            100 * (u("shear_wave", "TRT", low) / u("shear_wave", "BGK", low) - 1), low,
            100 * max(agree) + 0.5))


# ---------------------------------------------------------------- bench_skips, coupling, engines

def skips_rows():
    """skips.csv, whose skip names carry unquoted commas: the fields beyond the header's count belong
    to the skip's name."""
    lines = text("skips.csv").strip().splitlines()
    head = lines[0].split(",")
    out = []
    for line in lines[1:]:
        f = line.split(",")
        extra = len(f) - len(head)
        out.append(dict(zip(head, [f[0], ",".join(f[1:2 + extra])] + f[2 + extra:])))
    return out


def skips_block():
    r = skips_rows()
    L = ["| lattice | skip | ratio (with / without) | kernel alone | expected |", "|---|---|---|---|---|"]
    for x in r:
        L.append("| %s | %s | %.2f | %s | %s |" % (
            label(x["case"]), x["skip"], fl(x, "ratio"),
            x["kernel_ratio"] if x["kernel_ratio"] != "-" else "-", x["expected"] if x["expected"] != "-" else "-"))
    by = {(x["case"], x["skip"].split(" (")[0]): x for x in r}

    def saved(skip):
        return [100 * (1 - fl(x, "ratio")) for (case, s), x in by.items() if s == skip]

    def cost(skip):   # what the skipped pass costs, in steps with the skip
        return [fl(x, "without_s_per_step") / fl(x, "with_s_per_step") - 1 for (case, s), x in by.items() if s == skip]
    L += ["", fill("The unforced variant saves %s %%, the watchdog's full pass every step costs %s steps' "
                   "worth, and rebuilding the geometry before every step %s steps' worth (the ratios above)." % (
                       fmt_range(saved("unforced kernel"), 0), fmt_range(cost("watchdog every 100 steps"), 1),
                       fmt_range(cost("cached geometry"), 1)))]
    return "\n".join(L)


def coupling_block():
    r = rows("coupling_split.csv")

    def per_step(case, adaptive):
        xs = [x for x in r if x["case"] == case and x["adaptive"] == adaptive]
        return statistics.mean(fl(x, "wall_s") / fl(x, "lbm_step") for x in xs)
    lone = per_step("lone_disk", "0") / per_step("lone_disk", "1")
    dense = [per_step(c, "0") / per_step(c, "1") for c in ("main_job", "phi0.10", "phi0.30")]
    kernel = [fl(a, "kernel_s") / fl(b, "kernel_s") for a in r for b in r
              if b["case"] == a["case"] + "_threads2" and a["seed"] == b["seed"] and a["adaptive"] == "0"]
    links = [fl(a, "links_s") / fl(b, "links_s") for a in r for b in r
             if b["case"] == a["case"] + "_threads2" and a["seed"] == b["seed"] and a["adaptive"] == "0"]
    whole = [per_step(c, "0") / per_step(c + "_threads2", "0") for c in ("main_job", "phi0.30")]
    date = re.search(r"on (\d{4}-\d\d-\d\d)", text("coupling_split.md")).group(1)
    return fill("Measured (`results/coupling_split.md`, %s; per LBM step, means over the seeds): the adaptive "
                "sub-cycle makes the lone disk %.2f times as fast and the dense channel %s times; on 2 threads "
                "the kernel runs %s times as fast and the links %s times, the whole run %s times." % (
                    date, lone, fmt_range(dense, 2), fmt_range(kernel, 1), fmt_range(links, 1),
                    fmt_range(whole, 2)))


def engines_block():
    table = md_tables(text("engines.md"))[0]
    ratios = {x["case"]: x["DEM time, LAMMPS / LIGGGHTS"] for x in table if x["DEM time, LAMMPS / LIGGGHTS"]}
    channel = [float(v.split()[0]) for k, v in ratios.items() if k.startswith("disks")]
    spheres = [v for k, v in ratios.items() if k.startswith("spheres")]
    share = [float(x["DEM and rest [s]"]) / float(x["wall [s]"]) for x in table]
    date = re.search(r"on (\d{4}-\d\d-\d\d)", text("engines.md")).group(1)
    return fill("Measured (`results/engines.md`, %s; medians over the repeats): in the 2D channel LIGGGHTS' DEM "
                "is %s times faster (LAMMPS' pair granular carries rolling and twisting resistance and "
                "Mindlin's history); with 3D spheres the ratio is %s; the DEM and the rest take at most %.0f %% "
                "of a coupled run, the fluid and the coupling the rest." % (
                    date, fmt_range(channel, 2), ", ".join(spheres), 100 * max(share)))


# ---------------------------------------------------------------- in brief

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


def validation_result(case):
    return json.load(open(os.path.join(VALIDATION, case, "result.json")))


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


# ---------------------------------------------------------------- shared by the READMEs of the benchmark folders

def sci(x, digits=1, sign=False):
    """1.5e-2 rather than 1.5e-02 (the style of the READMEs)."""
    mantissa, exponent = (("%+.*e" if sign else "%.*e") % (digits, x)).split("e")
    return "%se%d" % (mantissa, int(exponent))


def joined(values, sep=" / "):
    """The values once if they are all the same, else side by side."""
    return values[0] if len(set(values)) == 1 else sep.join(values)


def written_on(name):
    """'2026-12-21, vm, x86_64' from a results file's line 'Written by ... on DATE (MACHINE).'"""
    m = re.search(r"on (\d{4}-\d\d-\d\d) \(([^)]*)\)", text(name))
    return "%s, %s" % (m.group(1), m.group(2)) if m else "date not recorded"


def lift_notes(key):
    """The rows of the A3 lift's note table that has the column `key`."""
    return [r for n in validation_result("a3_lift")["notes"] for t in md_tables(n) for r in t if key in r]


def lift_check(pattern):
    found = [c for c in validation_result("a3_lift")["checks"] if re.search(pattern, c["name"])]
    return [float(x) for x in re.findall(r"\d+\.\d+", found[0]["measured"])]


def pinning_bands():
    """{(d, D): '+/- 0.050'} of the A3 lift (the paper's D/d = 16.7 at Re = 50)."""
    return {(r["d"], r["D"]): r["pinning band in r/R"] for r in lift_notes("pinning band in r/R")}


# ---------------------------------------------------------------- benchmarks/stress/README.md

STRESS_D = 100   # run_stress.sh's channel: the paper's 500 x 100 cells


def done(x):
    return x["outcome"] == "completed"


def u_max_at(re0, tau):
    """U_max of the particle-free channel: 1.5 Re_0 nu / D, nu = (tau - 1/2) / 3."""
    return 1.5 * re0 * (tau - 0.5) / 3 / STRESS_D


def u_max_nominal(x):
    return u_max_at(fl(x, "re0"), fl(x, "tau"))


def has_speed(x):
    v = fl(x, "max_lattice_speed")
    return v == v


def stress_cells(x):
    """outcome, max lattice speed, deepest overlap / r, mass drift of one run."""
    return ["completed" if done(x) else "stopped at LBM step %s" % x["stopped_at"],
            "%.3g" % fl(x, "max_lattice_speed") if has_speed(x) else "-",
            sci(fl(x, "max_overlap")) if has_speed(x) and fl(x, "max_overlap") >= 0 else "-",
            sci(fl(x, "mass_drift")) if x["mass_drift"] else "-"]


def stress_table(name):
    r = rows(name)
    by = {x["case"]: x for x in r}
    shown = set()
    out = []

    def row(label, runs):
        shown.update(x["case"] for x in runs)
        cells = [stress_cells(x) for x in runs]
        out.append([label] + [joined([c[i] for c in cells]) for i in range(4)])

    x = by["dense50_re100"]
    row("phi %.0f %%, Re_0 %g, %s, %s steps" % (100 * fl(x, "phi"), fl(x, "re0"), x["collision"].upper(),
                                                x["lbm_steps"]), [x])

    def family(prefix, label):
        keys = list(dict.fromkeys(m.group(1) for m in (re.match(prefix + r"(.+)_(bgk|trt)$", x["case"]) for x in r)
                                  if m))
        groups = []   # consecutive pairs that the watchdog stopped at the same step before any progress line
        for k in keys:
            pair = [by[prefix + k + "_bgk"], by[prefix + k + "_trt"]]
            dead = not any(done(x) or has_speed(x) for x in pair) and pair[0]["stopped_at"] == pair[1]["stopped_at"]
            if dead and groups and groups[-1][0] and groups[-1][1][0][0]["stopped_at"] == pair[0]["stopped_at"]:
                groups[-1][1].append(pair)
            else:
                groups.append((dead, [pair]))
        for dead, pairs in groups:
            first = [p[0] for p in pairs]
            if dead and len(pairs) > 1:
                shown.update(x["case"] for p in pairs for x in p)
                out.append([label(first) + ", BGK and TRT", "stopped at LBM step %s" % first[0]["stopped_at"],
                            "-", "-", "-"])
            else:
                row(label(first) + ", BGK / TRT", pairs[0])
    family("tau", lambda xs: "tau %s (Re_0 %s)" % (", ".join("%g" % fl(x, "tau") for x in xs),
                                                  ", ".join("%g" % fl(x, "re0") for x in xs)))
    family("force_re", lambda xs: "Re_0 %s (U_max %s)" % (", ".join("%g" % fl(x, "re0") for x in xs),
                                                          ", ".join("%.2f" % u_max_nominal(x) for x in xs)))
    walls = [x for x in r if x["case"].startswith("wall_impact_v")]
    speed = lambda x: x["case"].split("_v")[1]
    ok = [x for x in walls if done(x)]
    if ok:
        shown.update(x["case"] for x in ok)
        cells = [stress_cells(x) for x in ok]
        out.append(["wall impact %s lattice units" % " / ".join(speed(x) for x in ok),
                    "completed, stopped by lubrication %s from the wall" % " / ".join(
                        "%.2g r" % -fl(x, "max_overlap") for x in ok if fl(x, "max_overlap") < 0),
                    joined([c[1] for c in cells]),
                    "none" if all(fl(x, "max_overlap") < 0 for x in ok) else joined([c[2] for c in cells]),
                    joined([c[3] for c in cells])])
    for x in walls:
        if not done(x):
            row("wall impact %s (Mach %.2f; the fix's default mach_limit 0.5)" % (speed(x), float(speed(x)) * 3 ** 0.5),
                [x])
    x = by["packed_bed"]
    row("packed bed, %s steps" % x["lbm_steps"], [x])
    for case, what in (("long_no_correction", "no mass_correction"), ("long_mass_correction", "mass_correction")):
        row("%s steps, %s" % (by[case]["lbm_steps"], what), [by[case]])
    left = [x["case"] for x in r if x["case"] not in shown]
    if left:
        raise SystemExit("write_readme_tables: %s: cases the stress table does not show: %s" % (name, ", ".join(left)))
    return "\n".join(["| case | outcome | max lattice speed | deepest overlap / r | mass drift |",
                      "|---|---|---|---|---|"] + ["| %s |" % " | ".join(c) for c in out])


def stress_by(name):
    return {x["case"]: x for x in rows(name)}


def tau_runs(name, coll):
    """The smallest-tau runs of one collision operator, from the largest tau down."""
    return sorted([x for x in rows(name) if x["case"].startswith("tau") and x["collision"] == coll],
                  key=lambda x: -fl(x, "tau"))


def smallest_stable_tau(name, coll):
    """The smallest tau that completes with every larger tau completing too (None if the largest fails)."""
    last = None
    for x in tau_runs(name, coll):
        if not done(x):
            break
        last = fl(x, "tau")
    return last


def first_stop_tau(name, coll):
    return next((fl(x, "tau") for x in tau_runs(name, coll) if not done(x)), None)


def stress_tau_sentence(name):
    runs = tau_runs(name, "bgk") + tau_runs(name, "trt")
    what = "the %s steps at U_max = %.2f" % (runs[0]["lbm_steps"], u_max_nominal(runs[0]))
    if all(done(x) for x in runs):
        return "every tau down to %g runs %s with BGK and with TRT" % (min(fl(x, "tau") for x in runs), what)
    return "BGK runs %s down to tau = %g and TRT down to %g" % (what, smallest_stable_tau(name, "bgk"),
                                                               smallest_stable_tau(name, "trt"))


def stress_default_note():
    r, p = stress_by("stress.csv"), stress_by("stress_paper_coupling.csv")
    taus = tau_runs("stress.csv", "bgk") + tau_runs("stress.csv", "trt")
    drifts = [fl(x, "mass_drift") for x in taus if x["mass_drift"]]
    stops = [first_stop_tau("stress_paper_coupling.csv", c) for c in ("bgk", "trt")]
    paper = ("where the paper's coupling (below) stops at %s (BGK) and %s (TRT)" % tuple(
        "%g" % s if s is not None else "none" for s in stops)) if any(s is not None for s in stops) else \
        "as the paper's coupling (below) does"
    return fill(
        "With this coupling %s, %s. The tau cases, started developed, drift by %s between the first LBM step "
        "and the end. Without `mass_correction` the fluid mass drifts by %s in %s LBM steps, where the paper's "
        "coupling (the staircase with absolute transitions) drifted by %s." % (
            stress_tau_sentence("stress.csv"), paper,
            joined([sci(x) for x in sorted(set(drifts))], " to "),
            sci(fl(r["long_no_correction"], "mass_drift"), sign=True), r["long_no_correction"]["lbm_steps"],
            sci(fl(p["long_no_correction"], "mass_drift"), sign=True)))


def force_limits(name):
    """(largest Re_0 both collisions complete, smallest Re_0 one of them does not, its stop step)."""
    force = [x for x in rows(name) if x["case"].startswith("force_re")]
    res = sorted({fl(x, "re0") for x in force})
    ok = [re0 for re0 in res if all(done(x) for x in force if fl(x, "re0") == re0)]
    bad = [x for x in force if not done(x)]
    first = min(bad, key=lambda x: fl(x, "re0")) if bad else None
    return (max(ok) if ok else None), first


def stress_findings():
    files = ("stress.csv", "stress_paper_coupling.csv")
    default, paper = stress_by(files[0]), stress_by(files[1])
    d_tau = [smallest_stable_tau(files[0], c) for c in ("bgk", "trt")]
    p_tau = [smallest_stable_tau(files[1], c) for c in ("bgk", "trt")]
    both_stop = max((fl(x, "tau") for x in tau_runs(files[1], "bgk") if not done(x)
                     and not done(paper[x["case"].replace("_bgk", "_trt")])), default=None)
    u = u_max_nominal(tau_runs(files[0], "bgk")[0])
    lines = [bullet(
        "Smallest stable tau at U_max = %.2f in the dense channel (%s steps): with the default coupling %s; "
        "with the paper's, %g for BGK and %g for TRT (with its default magic parameter 3/16)%s." % (
            u, tau_runs(files[0], "bgk")[0]["lbm_steps"],
            "%g with both" % d_tau[0] if d_tau[0] == d_tau[1] else "%g for BGK and %g for TRT" % tuple(d_tau),
            p_tau[0], p_tau[1], "; both stop at %g" % both_stop if both_stop is not None else ""))]
    parts = []
    for ok, first in [force_limits(f) for f in files]:
        s = "Re_0 = %g (U_max %.2f) runs" % (ok, u_max_at(ok, 1.1))
        if first:
            s += " and Re_0 = %g (U_max %.2f) is stopped by the watchdog at LBM step %s" % (
                fl(first, "re0"), u_max_nominal(first), first["stopped_at"])
        parts.append(s)
    lines.append(bullet("Largest body force at tau = 1.1, BGK and TRT: %s." % (
        "with both couplings " + parts[0] if parts[0] == parts[1] else
        "with the default coupling %s; with the paper's %s" % tuple(parts))))
    lines.append(bullet(
        "The cell transitions do not conserve the fluid mass: without the correction it drifts by %s over %s LBM "
        "steps with the default coupling and by %s with the paper's, which changes Re_0 by about as much; with "
        "`mass_correction` by %s and %s." % (
            sci(fl(default["long_no_correction"], "mass_drift"), sign=True),
            default["long_no_correction"]["lbm_steps"],
            sci(fl(paper["long_no_correction"], "mass_drift"), sign=True),
            sci(fl(default["long_mass_correction"], "mass_drift"), sign=True),
            sci(fl(paper["long_mass_correction"], "mass_drift"), sign=True))))
    nonfinite = sum(int(x["nonfinite_fields"]) for f in files for x in rows(f))
    lines.append(bullet("%s with either coupling (the `nonfinite_fields` column)." % (
        "No field file of any case holds a non-finite value" if nonfinite == 0
        else "%d field files hold a non-finite value" % nonfinite)))
    return "\n".join(lines)


def stress_total():
    return fill("The stored run took %.0f s in all (the `wall_s` column of `benchmarks/results/stress.csv`)." % sum(
        fl(x, "wall_s") for x in rows("stress.csv")))


# ---------------------------------------------------------------- benchmarks/parallel/README.md

def scaling_block():
    r = rows("scaling.csv")
    names = {"channel_2d_500x100": "2D channel", "channel_3d_128x64x64": "3D channel"}
    cases = list(dict.fromkeys(x["case"] for x in r))
    run = {(x["case"], x["ranks"], x["threads"]): x for x in r}
    L = ["| case | 1 rank | 2 ranks | 1 rank x 2 threads |", "|---|---|---|---|"]
    speedup = {}
    for c in cases:
        base = fl(run[(c, "1", "1")], "wall_s")
        cells = ["%.3g s (%.0f MLUPS)" % (base, fl(run[(c, "1", "1")], "mlups"))]
        for key in (("2", "1"), ("1", "2")):
            x = run[(c,) + key]
            speedup[(c,) + key] = base / fl(x, "wall_s")
            cells.append("%.3g s: x %.2f (%.0f MLUPS)" % (fl(x, "wall_s"), speedup[(c,) + key], fl(x, "mlups")))
        L.append("| %s | %s |" % (names.get(c, c), " | ".join(cells)))
    two_d, three_d = [c for c in cases if "2d" in c][0], [c for c in cases if "3d" in c][0]
    ranks_better = all(speedup[(c, "2", "1")] > speedup[(c, "1", "2")] for c in cases)
    pct = lambda c, ranks, key: "%.0f %%" % fl(run[(c, ranks, "1")], key)
    L += ["", fill(
        "Threads speed up the fluid kernel only; the particle coupling (%s and %s of the one-rank runs, 2D and "
        "3D) and LIGGGHTS' DEM (%s in 2D) stay serial in a rank, so ranks, which split them too, %s. The ghost "
        "exchange takes %s (2D) and %s (3D, including the wait for the slower rank) of the two-rank runs. The "
        "3D case's link passes (%s of its one-rank run) are bound by memory latency: every link touches two "
        "population arrays at scattered places." % (
            pct(two_d, "1", "coupling_pct"), pct(three_d, "1", "coupling_pct"), pct(two_d, "1", "dem_pct"),
            "scale better" if ranks_better else "do not always scale better here",
            pct(two_d, "2", "exchange_pct"), pct(three_d, "2", "exchange_pct"), pct(three_d, "1", "links_pct")))]
    return "\n".join(L)


# ---------------------------------------------------------------- benchmarks/convergence/README.md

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
    return {"benchmarks/README.md": {
        "bench-skips": skips_block(),
        "bench-coupling": coupling_block(),
        "bench-engines": engines_block(),
        "bench-results-header": results_header(),
        "bench-stream": stream_table(),
        "bench-mlups": mlups_block(),
        "bench-kernel-variants": kernel_variants(),
        "bench-poiseuille": poiseuille_table(),
        "bench-poiseuille-note": poiseuille_sentence(),
        "bench-shear": shear_table(),
        "bench-shear-note": shear_sentence(),
        "bench-stability": stability_table(),
        "bench-stability-note": stability_sentence(),
        "bench-stress": stress_sentence(),
        "bench-convergence": convergence_sentence(),
        "bench-recommended": recommended_table(),
        "bench-measured": measured_bullets(),
    }, "benchmarks/stress/README.md": {
        "stress-total": stress_total(),
        "stress-default": stress_table("stress.csv"),
        "stress-default-note": stress_default_note(),
        "stress-paper": stress_table("stress_paper_coupling.csv"),
        "stress-findings": stress_findings(),
    }, "benchmarks/parallel/README.md": {
        "parallel-scaling": scaling_block(),
    }, "benchmarks/convergence/README.md": {
        "convergence-resolution": convergence_table(),
        "convergence-settling": settling_table(),
        "convergence-mach": mach_table(),
        "convergence-mach-suspension": mach_suspension_table(),
        "convergence-recommended": convergence_recommended(),
    }}


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
