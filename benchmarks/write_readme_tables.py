"""Writes the measured figures of benchmarks/README.md from the stored results,
into the blocks marked `<!-- BEGIN generated:NAME -->` ... `<!-- END generated:NAME -->`:

    /usr/bin/python3 benchmarks/write_readme_tables.py [--check]

Reads benchmarks/results/ (what run_all.sh, bench_skips, coupling/run_split.sh,
engines/run_engines.sh, stress/run_stress.sh and the convergence scripts
wrote there) and, for the recommended settings, validation/report/. The
drivers call it through scripts/write_generated_docs.py. --check changes
nothing and exits 1 if the README differs from what this writes
(scripts/check_generated_docs.sh). Standard library only.
"""
import csv
import json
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
    }}


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
