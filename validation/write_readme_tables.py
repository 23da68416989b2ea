"""Writes the measured figures of validation/README.md and
validation/study/README.md from the stored results, into the blocks marked
`<!-- BEGIN generated:NAME -->` ... `<!-- END generated:NAME -->`:

    /usr/bin/python3 validation/write_readme_tables.py [--check]

Reads validation/report/*/result.json and the CSV and JSON files beside them
(what the case scripts wrote; report.py makes report.md from the same
files), and validation/study/report_*/ (cases.csv and report.md, which
run_study.py --publish copies there). validation/run.sh full and run_study.py
--publish call it through scripts/write_generated_docs.py. --check changes
nothing and exits 1 if a README differs from what this writes
(scripts/check_generated_docs.sh). Standard library only.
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
sys.path.insert(0, os.path.join(HERE, "study"))
import generated_blocks  # noqa: E402
from generated_blocks import fmt_range, md_tables  # noqa: E402
import compare_reports  # noqa: E402  (standard library only)

REPORT = os.path.join(HERE, "report")
STUDY = os.path.join(HERE, "study")
CASES = ["a1_poiseuille", "a2_settling", "a3_lift", "a3_migration", "a3_independent", "a2b_ten_cate", "frame_lift"]
SHORT = {"a1_poiseuille": "A1", "a2_settling": "A2", "a3_lift": "A3 lift", "a3_migration": "A3 migration",
         "a3_independent": "A3 independent", "a2b_ten_cate": "A2b", "frame_lift": "Frame test"}


# ---------------------------------------------------------------- reading

def load_results():
    return {c: json.load(open(os.path.join(REPORT, c, "result.json"))) for c in CASES}


def read_csv(*parts):
    with open(os.path.join(*parts), newline="") as f:
        return list(csv.DictReader(f))


def check(res, case, pattern):
    """The one check of `case` whose name matches the regular expression."""
    found = [c for c in res[case]["checks"] if re.search(pattern, c["name"])]
    if len(found) != 1:
        raise SystemExit("write_readme_tables: %d checks of %s match %r" % (len(found), case, pattern))
    return found[0]


def numbers(text):
    return [float(x) for x in re.findall(r"[-+]?\d*\.?\d+(?:e[-+]?\d+)?", text)]


def pair(res, case, pattern):
    """The two numbers of a check measured as 'a / b'."""
    a, b = numbers(check(res, case, pattern)["measured"])[:2]
    return a, b


def note_table(res, case, header):
    """The note table of `case` that has a column `header`."""
    for note in res[case]["notes"]:
        for rows in md_tables(note):
            if rows and header in rows[0]:
                return rows
    raise SystemExit("write_readme_tables: no note table of %s with column %r" % (case, header))


def lift_zeros():
    return {(z["d"], z["Re"]): z["r_over_R"]
            for z in json.load(open(os.path.join(REPORT, "a3_lift", "lift_zeros.json")))}


def equilibria(res=None):
    """The A3 migration runs as report.md shows them (its note table, 4 digits)."""
    res = res or load_results()
    return [dict(coupling=r["coupling"], d=r["d"], Re=r["Re"], y0=r["y0"],
                 variant="" if r["variant"] == "-" else r["variant"],
                 converged="1" if r["plateau"] == "yes" else "0", r_over_R=r["r/R"], lbm_steps=r["steps"],
                 crossing_over_umax=r["across the lattice [U_max]"], wall_s=r["run [s]"])
            for r in note_table(res, "a3_migration", "across the lattice [U_max]")]


def independent(res):
    """The A3 independent runs as report.md shows them."""
    return note_table(res, "a3_independent", "Pan & Glowinski")


def free(rows, coupling, d, Re, y0=None, variant=""):
    found = [r for r in rows if r["coupling"] == coupling and int(r["d"]) == d and int(r["Re"]) == Re
             and r["variant"] == variant and (y0 is None or int(r["y0"]) == y0)]
    if not found:
        raise SystemExit("write_readme_tables: no A3 migration run %s d %s Re %s y0 %s %s" % (
            coupling, d, Re, y0, variant))
    return found


def f3(x):
    return "%.3f" % x


def f4(x):
    return "%.4f" % x


def joined(values, fmt=f3, sep=", "):
    return sep.join(fmt(v) for v in values)


def verdict(res, case):
    return "PASS" if res[case]["passed"] else "FAIL"


def bullet(text):
    return textwrap.fill(text, 76, initial_indent="- ", subsequent_indent="  ",
                         break_on_hyphens=False, break_long_words=False)


def cell(text):
    return str(text).replace("|", "\\|")


# ---------------------------------------------------------------- validation/README.md

def a2_rows(coupling):
    """A2's main cases of one coupling (rows without a coupling column are the bounce-back's)."""
    return [r for r in read_csv(REPORT, "a2_settling", "a2_terminal_velocity.csv")
            if r.get("coupling", "mbb") == coupling]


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


def study_summary():
    """The Summary bullets of the full campaign's report, as study_report.py wrote them."""
    text = open(os.path.join(STUDY, "report_full", "report.md"), encoding="utf-8").read()
    m = re.search(r"^## Summary\n\n(.*?)\n\n## ", text, re.S | re.M)
    if not m:
        raise SystemExit("write_readme_tables: no Summary in validation/study/report_full/report.md")
    bullets = re.split(r"\n(?=- )", m.group(1).strip())
    # the report's own sections are "below" in the report, not here
    return "\n".join(bullet(b[2:].replace("\n", " ").replace('" below)', '" in the report)'))
                     for b in bullets)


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


# ---------------------------------------------------------------- validation/study/README.md

def status_paragraph(folder):
    """The report's paragraph on how its cases ended (study_report.py)."""
    text = open(os.path.join(STUDY, folder, "report.md"), encoding="utf-8").read()
    m = re.search(r"^(\d+ cases analysed.*)$", text, re.M)
    fit = re.search(r"^(RMS residual of the fit:.*)$", text, re.M)
    return textwrap.fill("`%s/report.md`: %s%s" % (folder, m.group(1), " " + fit.group(1) if fit else ""), 76)


def study_blocks():
    first = compare_reports.read_cases(os.path.join(STUDY, "report_full_frame075"))
    second = compare_reports.read_cases(os.path.join(STUDY, "report_full_lab"))
    third = compare_reports.read_cases(os.path.join(STUDY, "report_full"))
    return {
        "study-summary": study_summary(),
        "study-lab-status": status_paragraph("report_full_lab"),
        "study-frame075-status": status_paragraph("report_full_frame075"),
        "study-frame075-vs-lab": "\n".join(compare_reports.comparison(first, second, ("frame 0.75", "laboratory"))),
        "study-frames": "\n".join(compare_reports.co_moving_frames(first, second)),
        "study-third": "\n".join(compare_reports.interpolated_in_frame(first, second, third)),
        "study-reduced-status": status_paragraph("report_reduced"),
        "study-methods": "\n".join(compare_reports.methods(
            second, first, *(compare_reports.read_cases(os.path.join(STUDY, "report_" + p))
                             if os.path.exists(os.path.join(STUDY, "report_" + p, "cases.csv")) else {}
                             for p in ("psm_lab", "psm_frame075")))),
    }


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
        "validation/study/README.md": study_blocks(),
    }


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
