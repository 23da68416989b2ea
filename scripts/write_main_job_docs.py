"""Writes the main job's figures into README.md and examples/dense_channel/README
from its stored summary, examples/dense_channel/main_job_summary.txt (the
summary.txt that examples/dense_channel/analyse.py wrote for the last run of
scripts/main_job.sh with its defaults, which main_job.sh stores there, with
the line "run: DATE UTC, commit C" appended):

    /usr/bin/python3 scripts/write_main_job_docs.py [--check]

--check changes nothing and exits 1 if a README differs from what this
writes (scripts/check_generated_docs.sh). Standard library only.
"""
import os
import re
import sys
import textwrap

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import generated_blocks  # noqa: E402

SUMMARY = "examples/dense_channel/main_job_summary.txt"


def read_summary(path):
    text = open(path, encoding="utf-8").read()

    def grab(pattern):
        m = re.search(pattern, text, re.M)
        if not m:
            raise SystemExit("%s: no line matching %r" % (path, pattern))
        return m.groups()
    particles, steps = grab(r"^particles: (\d+), LBM steps: (\d+)")
    yr0, yr1 = grab(r"^<\|y_r\|>: ([\d.]+) at the start -> ([\d.]+) at the end")
    pf0, pf1 = grab(r"^P_f \(fraction with \|y_r\| >= 1/2\): ([\d.]+) at the start -> ([\d.]+) at the end")
    wall, = grab(r"^wall time: ([\d.]+) s")
    run = re.search(r"^run: (.*)$", text, re.M)
    return dict(particles=int(particles), steps=int(steps), yr0=float(yr0), yr1=float(yr1),
                pf0=float(pf0), pf1=float(pf1), wall=float(wall),
                run=run.group(1) if run else "date and commit not recorded")


def files():
    return blocks(read_summary(os.path.join(ROOT, SUMMARY)))


def blocks(s):
    figures = ("P_f %.2f -> %.2f and <|y_r|> %.3f -> %.3f over %d LBM steps, %.0f s of run" % (
        s["pf0"], s["pf1"], s["yr0"], s["yr1"], s["steps"], s["wall"]))
    readme = "Its last stored run (`%s`; %s): %s." % (SUMMARY, s["run"], figures)
    example = ("The main job (scripts/main_job.sh), as its summary.txt gave it (stored as "
               "main_job_summary.txt; %s): %d disks, %s; one disk of %d crossing |y_r| = 1/2 "
               "moves P_f by %.3f." % (s["run"], s["particles"], figures, s["particles"],
                                      1.0 / s["particles"]))
    return {"README.md": {"main-job": textwrap.fill(readme, 76)},
            "examples/dense_channel/README": {"main-job": textwrap.fill(example, 76)}}


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
