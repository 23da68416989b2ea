"""study_report.paper_statements on made-up cases: each statement holds
for P_f values that follow the paper, fails for values that do not, and says
"not enough cases" when a group it needs is missing."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_check import check, exit_status  # noqa: E402
from study_report import paper_statements  # noqa: E402

def cases(values, d=12):
    return [dict(d=d, re0=re0, phi=phi, pf=pf) for (re0, phi), pf in values.items()]


def verdicts(values):
    return [row[3] for row in paper_statements(cases(values))]


paper_like = {(4, 0.01): 1.0, (4, 0.05): 0.95, (4, 0.10): 0.55, (4, 0.30): 0.48,
              (100, 0.05): 1.0, (100, 0.10): 0.97, (100, 0.20): 0.7}
check("paper-like P_f: both statements hold", verdicts(paper_like) == ["holds", "holds"])
check("Re_0 = 4 not near 1 at 5 %: the first fails",
      verdicts({**paper_like, (4, 0.05): 0.41}) == ["does not hold", "holds"])
check("Re_0 = 4 at 30 % far from 0.5: the first fails",
      verdicts({**paper_like, (4, 0.30): 0.75}) == ["does not hold", "holds"])
check("Re_0 = 100 below 20 % not near 1: the second fails",
      verdicts({**paper_like, (100, 0.10): 0.6}) == ["holds", "does not hold"])
check("phi = 20 % itself does not count for the second", verdicts({**paper_like, (100, 0.20): 0.1})[1] == "holds")
check("no dilute Re_0 = 4 case: not enough cases",
      verdicts({k: v for k, v in paper_like.items() if k[0] != 4 or k[1] > 0.05})[0] == "not enough cases")
check("no Re_0 = 100 case: not enough cases",
      verdicts({k: v for k, v in paper_like.items() if k[0] != 100})[1] == "not enough cases")
rows = paper_statements(cases(paper_like) + cases(paper_like, d=6))
check("one pair of rows per d", [r[1] for r in rows] == [6, 6, 12, 12])
sys.exit(exit_status())
