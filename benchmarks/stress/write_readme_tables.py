"""Writes the measured figures of benchmarks/stress/README.md from the stored
results, into the blocks marked `<!-- BEGIN generated:NAME -->` ...
`<!-- END generated:NAME -->`:

    /usr/bin/python3 benchmarks/stress/write_readme_tables.py [--check]

Reads benchmarks/results/stress.csv, which run_stress.sh wrote, and
stress_paper_coupling.csv (the stress.csv that run_stress.sh wrote with the
paper's coupling, kept for the comparison), through
benchmarks/bench_readme_common.py. run_stress.sh calls it through
scripts/write_generated_docs.py. --check changes nothing and exits 1 if the
README differs from what this writes (scripts/check_generated_docs.sh).
Standard library only.
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))   # benchmarks/
from bench_readme_common import (ROOT, bullet, done, fill, fl, force_limits, joined, rows, sci,  # noqa: E402
                                 smallest_stable_tau, tau_runs, u_max_at, u_max_nominal)
import generated_blocks  # noqa: E402  (scripts/, which bench_readme_common puts on the path)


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


def files():
    return {"benchmarks/stress/README.md": {
        "stress-total": stress_total(),
        "stress-default": stress_table("stress.csv"),
        "stress-default-note": stress_default_note(),
        "stress-paper": stress_table("stress_paper_coupling.csv"),
        "stress-findings": stress_findings(),
    }}


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
