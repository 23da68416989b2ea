"""Readers of the stored results and the formatting that the writers of the
benchmark READMEs share: benchmarks/write_readme_tables.py with
bench_readme_brief.py, and the write_readme_tables.py of benchmarks/stress,
benchmarks/parallel and benchmarks/convergence; scripts/write_running_docs.py
reads the results through it too.

Reads benchmarks/results/ (machine.txt, mlups.txt and mlups.csv,
error_vs_time.csv, stability_map.csv, stress.csv and
stress_paper_coupling.csv, any CSV by name) and validation/report/ (a case's
result.json; the A3 lift's checks and note tables). Writes nothing.
Standard library only.
"""
import csv
import json
import os
import re
import sys
import textwrap

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from generated_blocks import md_tables  # noqa: E402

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


# ---------------------------------------------------------------- machine and kernels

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


def stream():
    """{threads: {copy_GBs, nt_GBs, update_GBs}} as bench_mlups printed them (results/mlups.txt)."""
    keys = {"copy, ordinary stores": "copy_GBs", "copy, streaming stores": "nt_GBs", "in-place update": "update_GBs"}
    out = {}
    for threads, what, value in re.findall(r"^\s+(\d+) threads?\s+(copy, ordinary stores|copy, streaming stores|"
                                           r"in-place update)\s+([\d.]+) GB/s", text("mlups.txt"), re.M):
        out.setdefault(threads, {})[keys[what]] = value
    return out


def mlups_by_case():
    out = {}
    for r in rows("mlups.csv"):
        out.setdefault((r["case"], r["precision"], r["collision"]), {})[r["threads"]] = r
    return out


def error_rows():
    return rows("error_vs_time.csv")


def error_of(case, coll, prec, n, key="error"):
    return fl([x for x in error_rows() if x["case"] == case and x["collision"] == coll and x["precision"] == prec
               and int(x["resolution"]) == n][0], key)


def stability():
    out = {}
    for x in rows("stability_map.csv"):
        out[(x["flow"], x["collision"], "%.3f" % fl(x, "tau"))] = x
    return out


# ---------------------------------------------------------------- validation/report/

def validation_result(case):
    return json.load(open(os.path.join(VALIDATION, case, "result.json")))


def lift_notes(key):
    """The rows of the A3 lift's note table that has the column `key`."""
    return [r for n in validation_result("a3_lift")["notes"] for t in md_tables(n) for r in t if key in r]


def lift_check(pattern):
    found = [c for c in validation_result("a3_lift")["checks"] if re.search(pattern, c["name"])]
    return [float(x) for x in re.findall(r"\d+\.\d+", found[0]["measured"])]


def pinning_bands():
    """{(d, D): '+/- 0.050'} of the A3 lift (the paper's D/d = 16.7 at Re = 50)."""
    return {(r["d"], r["D"]): r["pinning band in r/R"] for r in lift_notes("pinning band in r/R")}


# ---------------------------------------------------------------- the stress tests

STRESS_D = 100   # run_stress.sh's channel: the paper's 500 x 100 cells


def done(x):
    return x["outcome"] == "completed"


def u_max_at(re0, tau):
    """U_max of the particle-free channel: 1.5 Re_0 nu / D, nu = (tau - 1/2) / 3."""
    return 1.5 * re0 * (tau - 0.5) / 3 / STRESS_D


def u_max_nominal(x):
    return u_max_at(fl(x, "re0"), fl(x, "tau"))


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


def force_limits(name):
    """(largest Re_0 both collisions complete, smallest Re_0 one of them does not, its stop step)."""
    force = [x for x in rows(name) if x["case"].startswith("force_re")]
    res = sorted({fl(x, "re0") for x in force})
    ok = [re0 for re0 in res if all(done(x) for x in force if fl(x, "re0") == re0)]
    bad = [x for x in force if not done(x)]
    first = min(bad, key=lambda x: fl(x, "re0")) if bad else None
    return (max(ok) if ok else None), first
