"""Writes the measured figures of benchmarks/README.md from the stored
results, into the blocks marked `<!-- BEGIN generated:NAME -->` ...
`<!-- END generated:NAME -->`:

    /usr/bin/python3 benchmarks/write_readme_tables.py [--check]

Reads benchmarks/results/ (what run_all.sh, bench_skips, coupling/run_split.sh
and engines/run_engines.sh wrote there) through bench_readme_common.py; the
blocks of the section "In brief" are bench_readme_brief.py's. The READMEs of
benchmarks/stress, benchmarks/parallel and benchmarks/convergence have their
own write_readme_tables.py. The drivers call it through
scripts/write_generated_docs.py. --check changes nothing and exits 1 if the
README differs from what this writes (scripts/check_generated_docs.sh).
Standard library only.
"""
import os
import re
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts"))
sys.path.insert(0, HERE)
import generated_blocks  # noqa: E402
from generated_blocks import fmt_range, md_tables  # noqa: E402
from bench_readme_common import (error_of, error_rows, fill, fl, machine, mlups_by_case, rows,  # noqa: E402
                                 stability, stream, text)
from bench_readme_brief import (convergence_sentence, measured_bullets, recommended_table,  # noqa: E402
                                stress_sentence)


def label(case):
    """'D2Q9:4000x4000' -> 'D2Q9 4000^2', 'D3Q19:256' -> 'D3Q19 256^3', 'D2Q9:500x100' -> 'D2Q9 500 x 100'."""
    lattice, size = case.split(":")
    if "x" in size:
        a, b = size.split("x")
        return "%s %s^2" % (lattice, a) if a == b else "%s %s x %s" % (lattice, a, b)
    return "%s %s^3" % (lattice, size)


# ---------------------------------------------------------------- machine and run

def results_header():
    m = machine()
    return fill("Measured on a %s-core machine (%s; L2 %s, L3 %s as it reports it; `results/machine.txt`) by "
                "`run_all.sh`, the load average %s at the start and %s at the end of the run; %s." % (
                    m["cpus"], m["model"], m["l2"], m["l3"], m["loads"][0], m["loads"][-1],
                    ", ".join("%s %s s" % (name, s) for name, s in m["times"])))


# ---------------------------------------------------------------- bench_mlups

def stream_table():
    L = ["| threads | copy, ordinary stores | copy, streaming stores | in-place update |",
         "| ---: | ---: | ---: | ---: |"]
    for threads, r in sorted(stream().items(), key=lambda kv: int(kv[0])):
        L.append("| %s | %s | %s | %s |" % (threads, r["copy_GBs"], r["nt_GBs"], r["update_GBs"]))
    return "\n".join(L)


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
