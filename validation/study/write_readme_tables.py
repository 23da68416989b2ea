"""Writes the measured figures of validation/study/README.md from the
published study reports, into the blocks marked
`<!-- BEGIN generated:NAME -->` ... `<!-- END generated:NAME -->`:

    /usr/bin/python3 validation/study/write_readme_tables.py [--check]

Reads validation/study/report_*/ (cases.csv and report.md, which
run_study.py --publish copies there), compared through compare_reports.py,
and the full campaign's Summary through validation/validation_readme_common.py.
run_study.py --publish and validation/run.sh full call it through
scripts/write_generated_docs.py. --check changes nothing and exits 1 if the
README differs from what this writes (scripts/check_generated_docs.sh).
Standard library only.
"""
import os
import re
import sys
import textwrap

STUDY = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, STUDY)
sys.path.insert(0, os.path.dirname(STUDY))   # validation/
import compare_reports  # noqa: E402  (standard library only)
from validation_readme_common import ROOT, study_summary  # noqa: E402
import generated_blocks  # noqa: E402  (scripts/, which validation_readme_common puts on the path)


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
    return {"validation/study/README.md": study_blocks()}


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
