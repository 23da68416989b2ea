"""Compares two study reports case by case: P_f and <|y_r|> of each case of
the first report beside the same case of the second (blank where the second
has none), then the range of the differences (second minus first) per Re_0.
With --frames, for two reports whose cases ran on lattices moving at
different speeds (cases.csv's frame), also the frame at which the disks'
mean streamwise speed would equal the lattice's, per case: the speed is
taken as linear in the frame between the two runs of the case (the
spurious lift of a disk crossing the lattice is linear in its speed, and it
moves the disks across the channel, so it changes their speed). With
--third REPORT, the cases of a third report (run at yet other frames)
against the straight line through the first two at their frame.

    compare_reports.py validation/study/report_full_frame075 validation/study/report_full_lab \
        --labels "frame 0.75" laboratory --frames

Reads each report's cases.csv (study_analysis.py writes it); prints Markdown.
"""
import argparse
import csv
import os


def read_cases(folder):
    with open(os.path.join(folder, "cases.csv"), newline="") as f:
        return {row["case"]: row for row in csv.DictReader(f)}


def comparison(first, second, labels):
    """Markdown lines: the case table, then the difference ranges per Re_0."""
    a, b = labels
    lines = [f"| phi | Re_0 | d | P_f ({a}) | P_f ({b}) | <\\|y_r\\|> ({a}) | <\\|y_r\\|> ({b}) |",
             "|---|---|---|---|---|---|---|"]
    differences = {}
    for name, row in first.items():
        other = second.get(name)
        cell = lambda key, digits: f"{float(other[key]):.{digits}f}" if other else ""
        lines.append(f"| {100 * float(row['phi']):g} % | {row['re0']} | {row['d']} | {float(row['P_f']):.2f} | "
                     f"{cell('P_f', 2)} | {float(row['mean_abs_yr']):.3f} | {cell('mean_abs_yr', 3)} |")
        if other:
            differences.setdefault(row["re0"], []).append(
                (float(other["P_f"]) - float(row["P_f"]), float(other["mean_abs_yr"]) - float(row["mean_abs_yr"])))
    lines += ["", f"| Re_0 | cases in both | P_f ({b} - {a}) | <\\|y_r\\|> ({b} - {a}) |", "|---|---|---|---|"]
    for re0 in sorted(differences, key=float):
        dpf, dyr = zip(*differences[re0])
        lines.append(f"| {re0} | {len(dpf)} | {min(dpf):+.2f} to {max(dpf):+.2f} | "
                     f"{min(dyr):+.3f} to {max(dyr):+.3f} |")
    return lines


def straight_line(x1, y1, x2, y2):
    """(slope, value at x = 0) of the line through (x1, y1) and (x2, y2), x1 != x2."""
    slope = (y2 - y1) / (x2 - x1)
    return slope, y1 - slope * x1


def co_moving_frames(first, second):
    """Markdown lines: per phi (rows) and Re_0 (columns), the frame F at which
    the mean disk speed u(F) = u0 + s F, the line through the two runs
    (F1, u1), (F2, u2) of a case, equals F: F = u0 / (1 - s).
    Speeds and frames in U_max,0."""
    found = {}
    for name, row in first.items():
        other = second.get(name)
        if not other or "vx_mean_over_umax0" not in row or "vx_mean_over_umax0" not in other:
            continue
        f1, f2 = float(row["frame"]), float(other["frame"])
        u1, u2 = float(row["vx_mean_over_umax0"]), float(other["vx_mean_over_umax0"])
        if f1 == f2:
            continue
        slope, at_rest = straight_line(f1, u1, f2, u2)
        found[(float(row["phi"]), float(row["re0"]))] = (at_rest / (1.0 - slope), u1, u2)
    re0s = sorted({re0 for _, re0 in found})
    lines = ["| phi | " + " | ".join(f"Re_0 = {re0:g}: F (u_p {row_label(first)} / {row_label(second)})"
                                     for re0 in re0s) + " |", "|---|" + "---|" * len(re0s)]
    for phi in sorted({phi for phi, _ in found}):
        cells = [f"{found[(phi, re0)][0]:.2f} ({found[(phi, re0)][1]:.2f} / {found[(phi, re0)][2]:.2f})"
                 if (phi, re0) in found else "" for re0 in re0s]
        lines.append(f"| {100 * phi:g} % | " + " | ".join(cells) + " |")
    return lines


def interpolated_in_frame(first, second, third):
    """Markdown lines: for each case of `third` also in `first` and `second`
    (run at other frames), its <|y_r|> and mean disk speed u_p against their
    straight-line interpolation between the two other runs at its frame: if
    the frame acts through a lateral force linear in the crossing speed, and
    the response is linear too, the two agree."""
    keys = (("mean_abs_yr", "<\\|y_r\\|>", 3), ("vx_mean_over_umax0", "u_p / U_max,0", 2))
    lines = ["| phi | Re_0 | d | frame | " + " | ".join(f"{label} measured | interpolated" for _, label, _ in keys)
             + " |", "|---|---|---|---|" + "---|---|" * len(keys)]
    for name, row in third.items():
        a, b = first.get(name), second.get(name)
        if not a or not b or any(key not in r for key, _, _ in keys for r in (a, b, row)):
            continue
        fa, fb, f = float(a["frame"]), float(b["frame"]), float(row["frame"])
        if fa == fb or f in (fa, fb):  # no line, or the third run repeats one of its ends
            continue
        cells = []
        for key, _, digits in keys:
            slope, at_rest = straight_line(fa, float(a[key]), fb, float(b[key]))
            cells.append(f"{float(row[key]):.{digits}f} | {at_rest + slope * f:.{digits}f}")
        lines.append(f"| {100 * float(row['phi']):g} % | {row['re0']} | {row['d']} | {f:g} | " + " | ".join(cells) + " |")
    return lines


def row_label(cases):
    """'F = x' for a report whose cases all ran at one frame x."""
    frames = {row.get("frame", "?") for row in cases.values()}
    return f"F = {frames.pop()}" if len(frames) == 1 else "F mixed"


def methods(mbb_lab, mbb_frame, psm_lab, psm_frame):
    """Markdown lines: each case that a partially saturated report holds,
    P_f and <|y_r|> by both couplings in both frames (laboratory, 0.75
    U_max), and each coupling's frame difference of <|y_r|> (frame 0.75
    minus laboratory). A blank: that report has no finished case."""
    names = [n for n in dict.fromkeys(list(psm_lab) + list(psm_frame))]
    lines = ["| phi | Re_0 | d | P_f mbb lab | P_f mbb 0.75 | P_f psm lab | P_f psm 0.75 | <\\|y_r\\|> mbb lab | "
             "<\\|y_r\\|> mbb 0.75 | <\\|y_r\\|> psm lab | <\\|y_r\\|> psm 0.75 | frame difference mbb | "
             "frame difference psm |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name in sorted(names, key=lambda n: (float((psm_lab.get(n) or psm_frame.get(n))["re0"]),
                                            float((psm_lab.get(n) or psm_frame.get(n))["phi"]))):
        rows = [r.get(name) for r in (mbb_lab, mbb_frame, psm_lab, psm_frame)]
        any_row = next(r for r in rows if r)
        val = lambda r, key, digits: f"{float(r[key]):.{digits}f}" if r else ""
        diff = lambda a, b: f"{float(b['mean_abs_yr']) - float(a['mean_abs_yr']):+.3f}" if a and b else ""
        lines.append(f"| {100 * float(any_row['phi']):g} % | {any_row['re0']} | {any_row['d']} | " +
                     " | ".join(val(r, "P_f", 3) for r in rows) + " | " +
                     " | ".join(val(r, "mean_abs_yr", 3) for r in rows) +
                     f" | {diff(rows[0], rows[1])} | {diff(rows[2], rows[3])} |")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("first", help="report folder (its cases.csv)")
    ap.add_argument("second", help="report folder to compare with")
    ap.add_argument("--labels", nargs=2, default=("first", "second"), metavar=("FIRST", "SECOND"))
    ap.add_argument("--frames", action="store_true", help="also the co-moving frame per case (see above)")
    ap.add_argument("--third", metavar="REPORT", help="a report of the same cases at other frames: its "
                    "<|y_r|> and u_p against the straight line through the first two")
    args = ap.parse_args()
    first, second = read_cases(args.first), read_cases(args.second)
    print("\n".join(comparison(first, second, args.labels)))
    if args.frames:
        print("\nFrame F [U_max,0] at which the disks' mean speed equals the lattice's:\n")
        print("\n".join(co_moving_frames(first, second)))
    if args.third:
        print(f"\n{args.third} against the straight line through the two reports' runs at its frames:\n")
        print("\n".join(interpolated_in_frame(first, second, read_cases(args.third))))


if __name__ == "__main__":
    main()
