"""Writes the measured figures of validation/README.md from the stored
results, into the blocks marked `<!-- BEGIN generated:NAME -->` ...
`<!-- END generated:NAME -->`:

    /usr/bin/python3 validation/write_readme_tables.py [--check]

Reads validation/report/*/result.json and the CSV and JSON files beside them
(what the case scripts wrote; report.py makes report.md from the same
files) through validation_readme_common.py, and validation/study/report_*/
(cases.csv, and report.md for its Summary, which run_study.py --publish
copies there); the block of "Results in brief" is
validation_readme_brief.py's. validation/study/README.md has its own
writer, validation/study/write_readme_tables.py. validation/run.sh full and
run_study.py --publish call it through scripts/write_generated_docs.py.
--check changes nothing and exits 1 if the README differs from what this
writes (scripts/check_generated_docs.sh). Standard library only.
"""
import os
import re
import sys
import textwrap

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts"))
sys.path.insert(0, HERE)
import generated_blocks  # noqa: E402
from generated_blocks import fmt_range  # noqa: E402
from validation_readme_common import (CASES, REPORT, STUDY, a2_rows, check, equilibria, f4, free,  # noqa: E402
                                      independent, joined, lift_zeros, load_results, note_table, pair,
                                      read_csv, study_summary, verdict)
from validation_readme_brief import brief  # noqa: E402

SHORT = {"a1_poiseuille": "A1", "a2_settling": "A2", "a3_lift": "A3 lift", "a3_migration": "A3 migration",
         "a3_independent": "A3 independent", "a2b_ten_cate": "A2b", "frame_lift": "Frame test"}


def cell(text):
    return str(text).replace("|", "\\|")


# ---------------------------------------------------------------- validation/README.md

def results_table(res):
    L = ["| case | result | independent checks passed | consistency | against the paper (agree) | "
         "regression bounds (within) | lbdem run time [s] | runs at commit |",
         "|---|---|---|---|---|---|---|---|"]
    for case in CASES:
        c = res[case]

        def tally(kind):
            mine = [ch for ch in c["checks"] if ch.get("kind", "independent") == kind]
            return "%d / %d" % (sum(ch["passed"] for ch in mine), len(mine)) if mine else "-"
        commits = c.get("run_commits")
        L.append("| %s | **%s** | %s | %s | %s | %s | %.0f | %s |" % (
            c["title"], verdict(res, case), tally("independent"), tally("consistency"), tally("paper"),
            tally("regression"), c.get("run_seconds", 0),
            ", ".join(commits) if commits else "not recorded (`report/provenance.md`)"))
    L += ["", textwrap.fill("The checks that decide the verdicts (independent and consistency; the "
                            "regression bounds are under \"Regression bounds\" above, the comparisons with "
                            "the paper's values in `report/report.md`):", 76), "",
          "| case | check | measured | reference | tolerance | result |", "|---|---|---|---|---|---|"]
    for case in CASES:
        groups, order = {}, []
        for ch in res[case]["checks"]:
            if ch["kind"] not in ("independent", "consistency"):
                continue
            m = re.match(r"^(E\d)(.*)$", ch["name"]) if case == "a2b_ten_cate" else None
            key = re.sub(r" at t = [\d.]+ s", "", m.group(2)) if m else ch["name"]
            if key not in groups:
                groups[key] = []
                order.append(key)
            groups[key].append((m.group(1) if m else None, ch))
        for key in order:
            members = groups[key]
            chs = [ch for _, ch in members]
            if members[0][0]:
                times = [re.search(r" at t = ([\d.]+) s", ch["name"]) for ch in chs]
                name = " / ".join(o for o, _ in members) + key + (
                    " (at t = %s s)" % " / ".join(m.group(1) for m in times) if all(times) else "")
                detail = ""
            else:
                name, detail = key, chs[0]["detail"]

            def merged(field):
                values = [str(ch[field]) for ch in chs]
                return values[0] if len(set(values)) == 1 else " / ".join(values)
            L.append("| %s | %s | %s | %s | %s | %s |" % (
                SHORT[case], cell(name + (" (" + detail + ")" if detail else "")), cell(merged("measured")),
                cell(merged("reference")), cell(merged("tolerance")),
                "PASS" if all(ch["passed"] for ch in chs) else "**FAIL**"))
    return "\n".join(L)


def regression_table(res):
    L = ["| case | bound | measured | reference | tolerance (how it was set) | result |",
         "|---|---|---|---|---|---|"]
    for case in CASES:
        for ch in res[case]["checks"]:
            if ch["kind"] == "regression":
                L.append("| %s | %s | %s | %s | %s | %s |" % (
                    SHORT[case], cell(ch["name"]), cell(ch["measured"]), cell(ch["reference"]),
                    cell(str(ch["tolerance"]) + (" (" + ch["model"] + ")" if ch.get("model") else "")),
                    "within" if ch["passed"] else "**outside**"))
    return "\n".join(L)


def a2_sentence(res):
    a2, every = a2_rows("mbb"), a2_rows("mbb") + a2_rows("psm")
    return textwrap.fill(
        "Every A2 run (both couplings) had settled (velocity change %s %% over the last fifth of the run) and "
        "its held drag balanced the effective weight to %s %%. The paper's Table II lies %s %% above our "
        "bounce-back values (ours / Table II = %s)." % (
            fmt_range([100 * float(r["drift_last20pct"]) for r in every], 2),
            fmt_range([100 * abs(1 - float(r["F_over_F_eff"])) for r in every], 1),
            fmt_range([100 * (float(r["U_paper_tableII"]) / float(r["U_measured"]) - 1) for r in a2], 0),
            joined([float(r["U_measured"]) / float(r["U_paper_tableII"]) for r in a2])), 76)


def a2b_block(res):
    b = read_csv(REPORT, "a2b_ten_cate", "a2b_ten_cate.csv")
    curves = {(r["oil"], r["variant"]): r for r in note_table(res, "a2b_ten_cate", "points")}
    L = ["| oil | variant | u_max [m/s] | / measured maximum | / u_inf | tolerance | final gap [m] | "
         "raw impact peak [m/s] | rms difference from the digitised speed / u_max | "
         "time at gap = d, ours / digitised [s] | run [s] |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in b:
        c = curves.get((r["oil"], r["variant"]), {})
        peak = re.search(r"raw peak at the impact ([\d.]+ m/s)", check(
            res, "a2b_ten_cate", "^%s, %s: u_max" % (r["oil"], re.escape(r["variant"])))["detail"]).group(1)
        L.append("| %s | %s | %.4f | %.3f | %.3f | %.1f %% | %.1e | %s | %s | %s | %.0f |" % (
            r["oil"], r["variant"], float(r["u_max"]), float(r["ratio"]), float(r["ratio_u_inf"]),
            100 * float(r["tolerance"]), float(r["final_gap_m"]), peak[:-4],
            c.get("rms difference over the steady fall / u_max", "-"),
            c.get("time at gap = d (ours / digitised) [s]", "-"), float(r["wall_s"])))

    def of(variant):
        return [r for r in b if r["variant"] == variant]
    d75, d15 = of("d = 7.5 cells"), of("d = 15 cells")
    lub = [check(res, "a2b_ten_cate", r"^%s: lubrication slows" % r["oil"]) for r in d75]
    steady = [float(c["rms difference over the steady fall / u_max"]) for k, c in curves.items()
              if k[1] == "d = 7.5 cells"]
    early = [float(c["time at gap = d (ours / digitised) [s]"].split("/")[1]) -
             float(c["time at gap = d (ours / digitised) [s]"].split("/")[0])
             for k, c in curves.items() if k[1] == "d = 7.5 cells"]
    past = [r["oil"] for r in d15 if float(r["ratio"]) > 1]
    L += ["", textwrap.fill(
        "At d = 7.5 cells u_max is within %.0f %% of the measured maximum for every oil; doubling the "
        "resolution moves it up by %s %%%s. Over the steady fall the 0.05 s mean speed at d = 7.5 cells "
        "differs from the digitised speed by %s %% of u_max rms (no time shift), and the sphere reaches "
        "gap = d %s s earlier than the digitised trajectories. Lubrication slows the approach at gap "
        "dx / 4 to %s of the speed without (E1-E4)." % (
            100 * max(abs(float(r["ratio"]) - 1) for r in d75),
            fmt_range([100 * (float(y["u_max"]) / float(x["u_max"]) - 1) for x, y in zip(d75, d15)], 0),
            ", past the measured maxima of %s by %s %%" % (
                "-".join([past[0], past[-1]]) if len(past) > 1 else past[0],
                fmt_range([100 * (float(r["ratio"]) - 1) for r in d15 if float(r["ratio"]) > 1], 0))
            if past else "",
            fmt_range([100 * s for s in steady], 0), fmt_range(early, 1),
            " / ".join(c["measured"] for c in lub)), 76)]
    return "\n".join(L)


def a3_figures(res):
    zeros, eq = lift_zeros(), equilibria(res)
    pin = note_table(res, "a3_lift", "pinning band in r/R")
    labco = note_table(res, "a3_lift", "lab r/R")
    ind = independent(res)
    gal = check(res, "a3_lift", r"^Galilean invariance, d = 6")
    rows = []

    def row(what, value, source):
        rows.append("| %s | %s | %s |" % (what, cell(value), source))

    def rr(coupling, d, Re, **kw):
        return float(free(eq, coupling, d, Re, **kw)[0]["r_over_R"])
    res_ = "`report/a3_lift`"
    row("co-moving lift zero r/R, Re = 50, D/d = 16.7: d = 6 (D = 100) / d = 12 (D = 200)",
        " / ".join(f4(x) for x in pair(res, "a3_lift", r"^resolution, D/d = 16.7")), res_)
    row("the same, D/d = 8.3: d = 12 (D = 100) / d = 24 (D = 200)",
        " / ".join(f4(x) for x in pair(res, "a3_lift", r"^resolution, D/d = 8.3")), res_)
    row("the same from 20000 / 60000 LBM steps of averaging, Re = 50: d = 6; d = 12",
        "%s; %s" % (" / ".join(f4(x) for x in pair(res, "a3_lift", r"^averaging time, d = 6,")),
                    " / ".join(f4(x) for x in pair(res, "a3_lift", r"^averaging time, d = 12,"))), res_)
    for d in (6, 12):
        row("co-moving lift zero r/R at Re = 10, 25, 50, 100 (60000 LBM steps), d = %d" % d,
            joined([zeros[(d, re)] for re in (10, 25, 50, 100)]), res_ + " (`lift_zeros.json`)")
    row("Re = 100, d = 6: zero at tau = 0.8 / 0.65 (1/2, 1/4 of the lattice speed) against tau = 1.1",
        "%s / %s against %s" % (f4(pair(res, "a3_lift", r"tau = 0.8 ")[0]),
                                f4(pair(res, "a3_lift", r"tau = 0.65 ")[0]),
                                f4(pair(res, "a3_lift", r"tau = 0.8 ")[1])), res_)
    row("Re = 100, d = 6: zero in channels of 2.4 D / 4.8 D (the paper's 1.2 D: %s)" % f4(zeros[(6, 100)]),
        " / ".join(f4(x) for x in pair(res, "a3_lift", r"in channels of 2.4 D")), res_)
    row("d = 6: zero from Re = 50 to 100 in the 2.4 D channel (1.2 D: %s -> %s)" % (
        f4(zeros[(6, 50)]), f4(zeros[(6, 100)])), check(res, "a3_lift", r"falls from Re = 50")["measured"], res_)
    row("laboratory / co-moving lift, standard coupling, d = 6, Re = 50, y = 39 (20 positions)",
        "%s (%s)" % (gal["measured"], gal["detail"]), res_)
    row("the same for `exchange galilean particle_boundary linear` at tau = 0.8 (10 positions)",
        check(res, "a3_lift", r"^galilean / linear, tau = 0.8: Galilean")["measured"], res_)
    row("laboratory-frame lift spread over 10 positions, galilean / linear against standard",
        check(res, "a3_lift", r"lift spread over the same 10")["measured"], res_)
    for r in labco:
        row("galilean / linear, d = 6, Re = 50, tau = %s: laboratory / co-moving zero" % r["tau"],
            "%s / %s (%s)" % (r["lab r/R"], r["co-moving r/R"], r["difference"]), res_)
    for r in pin:
        row("laboratory frame, d = %s, D = %s: spread of the lift over positions within a cell; co-moving "
            "slope per cell; band that can hold a free disk" % (r["d"], r["D"]),
            "%s; %s; %s" % (r["spread (max - min)"], r["co-moving slope dC_L/dy at y_eq"],
                            r["pinning band in r/R"]), res_)
    std = free(eq, "standard", 6, 50)
    row("free disks, standard coupling, d = 6, Re = 50, r/R by y0 (%s)" % ", ".join(r["y0"] for r in std),
        joined([float(r["r_over_R"]) for r in std]), "`report/a3_migration`")
    for coupling in ("standard", "galilean, linear", "galilean, linear, frame 0.7"):
        for d in (6, 12):
            runs = [r for r in eq if r["coupling"] == coupling and int(r["d"]) == d and r["variant"] == ""
                    and r["y0"] == "40"]
            runs.sort(key=lambda r: int(r["Re"]))
            row("free disk from y0 = 40, %s, d = %d: r/R at Re = %s" % (
                coupling, d, ", ".join(r["Re"] for r in runs)),
                ", ".join(f4(float(r["r_over_R"])) + ("" if r["converged"] == "1" else " (not settled after "
                                                      "%s LBM steps)" % r["lbm_steps"]) for r in runs),
                "`report/a3_migration`")
    for coupling in ("galilean, linear", "galilean, linear, frame 0.7"):
        runs = free(eq, coupling, 6, 50)
        row("free disks, %s, d = 6, Re = 50, r/R by y0 (%s)" % (coupling, ", ".join(r["y0"] for r in runs)),
            joined([float(r["r_over_R"]) for r in runs], f4), "`report/a3_migration`")
    row("free disk, galilean / linear, d = 12 in D = 200 (Re = 50)",
        f4(rr("galilean, linear", 12, 50, y0=40, variant="Dc=200")), "`report/a3_migration`")
    moving = [r for r in eq if r["coupling"] == "galilean, linear, frame 0.7" and r["variant"] == ""
              and r["converged"] == "1"]
    row("lattice at 0.7 U_max: the settled disks' speed across the lattice [U_max]",
        fmt_range([float(r["crossing_over_umax"]) for r in moving], 4, " to "), "`report/a3_migration`")
    row("lattice at 0.7 U_max: free disk against the co-moving lift's zero",
        "%s (%s)" % (check(res, "a3_migration", r"frame 0.7\] free disk")["measured"],
                     check(res, "a3_migration", r"frame 0.7\] free disk")["detail"]), "`report/a3_migration`")
    held = free(eq, "galilean, linear, frame 0.7", 12, 10, variant="frame=0.75")[0]
    row("lattice at 0.75 U_max, d = 12, Re = 10: r/R after %s LBM steps; speed across the lattice [U_max]; "
        "the lift's zero" % held["lbm_steps"],
        "%s; %s; %s" % (f4(float(held["r_over_R"])), held["crossing_over_umax"], f4(zeros[(12, 10)])),
        "`report/a3_migration`, `lift_zeros.json`")
    for r in ind:
        if r["run"] in ("main", "mirror") or r["run"].startswith("lift"):
            continue
        row("A3 independent, d = 12, Re %s: %s (speed across the lattice %s U_max)" % (
            r["Re"], r["run"], r["across the lattice [U_max]"]), r["r/R"], "`report/a3_independent`")
    row("the paper's Fig. 15 (0.55 at Re = 10, 0.88 at Re = 100) above the d = 6 zero",
        "%+.2f at Re = 10, %+.2f at Re = 100" % (0.55 - zeros[(6, 10)], 0.88 - zeros[(6, 100)]), res_)
    return "\n".join(["| quantity | value | from |", "|---|---|---|"] + rows)


def frame_table(res):
    rows = note_table(res, "a3_lift", "disk's lattice speed / u(y0)")
    note = [n for n in res["a3_lift"]["notes"] if "disk's lattice speed / u(y0)" in n][0]
    u = re.search(r"u\(y0\) = ([\d.]+) lattice units", note).group(1)
    line = check(res, "a3_lift", r"lift error is proportional")
    labco = {r["tau"]: r for r in note_table(res, "a3_lift", "lab r/R")}
    L = ["| `frame` | disk's lattice speed / u(y0) | C_L (10 heights) | minus co-moving |", "|---|---|---|---|"]
    for r in rows:
        label = {"1": "1 (co-moving)", "0": "0 (laboratory)"}.get(r["frame"], r["frame"])
        L.append("| %s | %s | %s | %s |" % (label, r["disk's lattice speed / u(y0)"], r["C_L (10 heights)"],
                                           r["minus co-moving"]))
    lab = [r for r in rows if r["frame"] == "0"][0]
    L += ["", textwrap.fill(
        "u(y0) = %s lattice units; %s. The laboratory frame's %s moves the zero by %s in r/R (%s against %s "
        "co-moving at tau = 1.1; at tau = 0.8, half the lattice speed: %s)." % (
            u, line["measured"], lab["minus co-moving"], labco["1.1"]["difference"], labco["1.1"]["lab r/R"],
            labco["1.1"]["co-moving r/R"], labco["0.8"]["difference"]), 76)]
    return "\n".join(L)


def frame_methods(res):
    """The frame test's table (frame_lift.py's first note) and its verdict."""
    c = res["frame_lift"]
    smooth = [ch for ch in c["checks"] if "straight line" in ch["name"]]
    L = [c["notes"][0], ""]
    for ch in smooth:
        if ch["kind"] == "comparison":
            word = "agrees" if ch["passed"] else "differs"
        else:
            word = "PASS" if ch["passed"] else "**FAIL**"
        L.append("- %s, largest deviation of the co-moving C_L from a straight line over the cell, / |C_L|: "
                 "%s (tolerance %s): %s" % (ch["name"].split(",")[0], ch["measured"], ch["tolerance"], word))
    L.append("- verdict (decided by the partially saturated cells): %s" % verdict(res, "frame_lift"))
    return "\n".join(L)


def study_row(folder, name):
    return {r["case"]: r for r in read_csv(STUDY, folder, "cases.csv")}[name]


def frame_suspension():
    name = "phi0.01_Re100_d12_s1"
    lab, moving = study_row("report_full_lab", name), study_row("report_full", name)
    return textwrap.fill(
        "Four d = 12 disks at phi = 1 %%, Re_0 = 100 settle at <|y_r|> = %.3f in the laboratory frame "
        "(`study/report_full_lab`) and at %.3f with the lattice at %s U_max (`study/report_full`); the "
        "co-moving single-disk zero is %.3f (above)." % (
            float(lab["mean_abs_yr"]), float(moving["mean_abs_yr"]), moving["frame"], lift_zeros()[(12, 100)]),
        76)


def runtimes(res):
    def runs(case, table_header="run [s]"):
        return [float(r[table_header]) for r in note_table(res, case, table_header)]
    a2 = read_csv(REPORT, "a2_settling", "a2_terminal_velocity.csv")
    eq = equilibria(res)
    b = read_csv(REPORT, "a2b_ten_cate", "a2b_ten_cate.csv")
    ind = independent(res)
    d15 = [float(r["wall_s"]) for r in b if r["variant"] == "d = 15 cells"]
    total = sum(res[c].get("run_seconds", 0) for c in CASES)
    return textwrap.fill(
        "Run times of the stored full report (the lbdem runs' own, each as measured when it ran, on 2 cores "
        "shared with other jobs): A1 %.0f s (%d runs), A2 %.0f s (%s s for r = %s), A3 lift %.0f s (its held-"
        "disk runs: a3_lift/a3_lift.csv), A3 migration %.0f s (%d runs, %s s each), A2b %.0f s (%d runs; d = 15 cells: %s s), "
        "A3 independent %.0f s (%d free-disk runs, %s s each, and its lifts); %.1f h of lbdem runs in all, "
        "%.1f h without A2b's d = 15 runs." % (
            res["a1_poiseuille"]["run_seconds"], len(runs("a1_poiseuille")),
            res["a2_settling"]["run_seconds"], " / ".join("%.0f" % float(r["wall_s"]) for r in a2),
            " / ".join(r["r"] + ("" if r.get("coupling", "mbb") == "mbb" else " " + r["coupling"]) for r in a2),
            res["a3_lift"]["run_seconds"],
            res["a3_migration"]["run_seconds"], len(eq), fmt_range([float(r["wall_s"]) for r in eq], 0),
            res["a2b_ten_cate"]["run_seconds"], len(b), " / ".join("%.0f" % x for x in d15),
            res["a3_independent"]["run_seconds"], len(ind), fmt_range([float(r["run [s]"]) for r in ind], 0),
            total / 3600, (total - sum(d15)) / 3600), 76)


def files():
    res = load_results()
    return {
        "validation/README.md": {
            "validation-brief": brief(res),
            "validation-study-summary": study_summary(),
            "validation-a2": a2_sentence(res),
            "validation-a2b": a2b_block(res),
            "validation-a3-figures": a3_figures(res),
            "validation-frame": frame_table(res),
            "validation-frame-methods": frame_methods(res),
            "validation-frame-suspension": frame_suspension(),
            "validation-regression": regression_table(res),
            "validation-results": results_table(res),
            "validation-runtimes": runtimes(res),
        },
    }


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
