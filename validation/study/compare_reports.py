"""Compares two study reports case by case: P_f and <|y_r|> of each case of
the first report beside the same case of the second (blank where the second
has none), then the range of the differences (second minus first) per Re_0.

    compare_reports.py validation/study/report_full validation/study/report_full_lab \
        --labels frame laboratory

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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("first", help="report folder (its cases.csv)")
    ap.add_argument("second", help="report folder to compare with")
    ap.add_argument("--labels", nargs=2, default=("first", "second"), metavar=("FIRST", "SECOND"))
    args = ap.parse_args()
    print("\n".join(comparison(read_cases(args.first), read_cases(args.second), args.labels)))


if __name__ == "__main__":
    main()
