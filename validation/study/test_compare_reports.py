"""compare_reports.comparison on two made-up reports: every case of the
first appears once, the second's values sit beside it (blank where it has
no such case), and the difference ranges per Re_0 are second minus first;
the co-moving frame of a case whose disks move at 0.3 U_max on a lattice at
0.75 and at 0.15 on one at rest is 0.1875 (u(F) = 0.15 + 0.2 F = F), and
a third run at 0.25 is set beside that straight line (u = 0.2 there)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_check import check, exit_status  # noqa: E402
from compare_reports import co_moving_frames, comparison, interpolated_in_frame, methods  # noqa: E402


def row(name, phi, re0, pf, yr):
    return name, {"case": name, "phi": str(phi), "re0": str(re0), "d": "12", "P_f": str(pf), "mean_abs_yr": str(yr)}


first = dict([row("a", 0.05, 4, 0.40, 0.450), row("b", 0.20, 4, 0.30, 0.420), row("c", 0.20, 100, 0.50, 0.480)])
second = dict([row("a", 0.05, 4, 0.45, 0.440), row("b", 0.20, 4, 0.50, 0.470)])
lines = comparison(first, second, ("one", "two"))
check("one line per case of the first report", sum(line.startswith("| 5 %") or line.startswith("| 20 %")
                                                   for line in lines) == 3)
check("the second's values beside the first's", "| 5 % | 4 | 12 | 0.40 | 0.45 | 0.450 | 0.440 |" in lines)
check("blank where the second has no such case", "| 20 % | 100 | 12 | 0.50 |  | 0.480 |  |" in lines)
check("difference ranges per Re_0, second minus first", "| 4 | 2 | +0.05 to +0.20 | -0.010 to +0.050 |" in lines)
check("no range for a Re_0 without shared cases", not any(line.startswith("| 100 |") for line in lines))
moving = {"a": dict(first["a"], frame="0.75", vx_mean_over_umax0="0.3")}
resting = {"a": dict(first["a"], frame="0.0", vx_mean_over_umax0="0.15")}
frames = co_moving_frames(moving, resting)
check("co-moving frame 0.1875 from speeds 0.3 at F = 0.75 and 0.15 at F = 0",
      any(line.startswith("| 5 % | 0.19 (0.30 / 0.15) |") for line in frames))
check("no frame for a case run twice at the same frame",
      len(co_moving_frames(moving, {"a": dict(moving["a"])})) == 2)
for r, yr in ((moving, "0.5"), (resting, "0.4")):
    r["a"]["mean_abs_yr"] = yr
third = {"a": dict(moving["a"], frame="0.25", mean_abs_yr="0.44", vx_mean_over_umax0="0.2")}
lines = interpolated_in_frame(moving, resting, third)
check("a third run at frame 0.25 beside the straight line: <|y_r|> 0.4333, u_p 0.2",
      "| 5 % | 4 | 12 | 0.25 | 0.440 | 0.433 | 0.20 | 0.20 |" in lines)
# The two couplings side by side: only the cases a psm report holds, the
# frame differences 0.75 minus laboratory per coupling, blank where missing.
psm_lab = dict([row("b", 0.20, 4, 0.33, 0.430)])
psm_frame = dict([row("b", 0.20, 4, 0.34, 0.436), row("c", 0.20, 100, 0.45, 0.440)])
lines = methods(second, first, psm_lab, psm_frame)
check("one line per case of the psm reports", len(lines) == 4)
check("both couplings, both frames, and each frame difference",
      "| 20 % | 4 | 12 | 0.500 | 0.300 | 0.330 | 0.340 | 0.470 | 0.420 | 0.430 | 0.436 | -0.050 | +0.006 |" in lines)
check("blank where a report lacks the case",
      "| 20 % | 100 | 12 |  | 0.500 |  | 0.450 |  | 0.480 |  | 0.440 |  |  |" in lines)

sys.exit(exit_status())
