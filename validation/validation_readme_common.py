"""Readers of the stored validation results and the formatting that the
writers of validation/README.md (validation/write_readme_tables.py with
validation_readme_brief.py) and validation/study/README.md
(validation/study/write_readme_tables.py) share.

Reads validation/report/*/result.json and the CSV and JSON files beside them
(what the case scripts wrote; report.py makes report.md from the same
files), and validation/study/report_full/report.md for its Summary. Writes
nothing. Standard library only.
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

REPORT = os.path.join(HERE, "report")
STUDY = os.path.join(HERE, "study")
CASES = ["a1_poiseuille", "a2_settling", "a3_lift", "a3_migration", "a3_independent", "a2b_ten_cate", "frame_lift"]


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


def a2_rows(coupling):
    """A2's main cases of one coupling (rows without a coupling column are the bounce-back's)."""
    return [r for r in read_csv(REPORT, "a2_settling", "a2_terminal_velocity.csv")
            if r.get("coupling", "mbb") == coupling]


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


# ---------------------------------------------------------------- formatting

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
