#!/usr/bin/env bash
# Mach number in the suspension: the main job's channel (phi = 10 %, d = 12,
# 500 x 100) at Re_0 = 40 and 100, run for the same physical time
# (30000 LBM steps at tau = 1.1) at the paper's tau = 1.1 and at a smaller
# tau (0.8 for Re_0 = 40, 0.65 for Re_0 = 100), whose lattice speed is 2 and
# 4 times lower and whose step count 2 and 4 times higher. Reports P_f and
# <|y_r|> at the end, their change, and the wall times. Writes
# benchmarks/results/mach_suspension.{csv,md}.
#
#   bash benchmarks/convergence/run_mach_suspension.sh [LBM steps at tau 1.1, default 30000]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
base=${1:-30000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
csv=$top/benchmarks/results/mach_suspension.csv
echo "re0,tau,U_max_lattice,lbm_steps,P_f_end,yr_end,wall_s" > "$csv"
for spec in "40 1.1" "40 0.8" "100 1.1" "100 0.65"; do
  set -- $spec
  re0=$1 tau=$2
  steps=$(awk "BEGIN{printf \"%d\", $base*0.6/($tau-0.5)+0.5}")
  umax=$(awk "BEGIN{printf \"%.4f\", 1.5*$re0*($tau-0.5)/3/100}")
  out=$work/re${re0}_tau$tau
  LBDEM_TAU=$tau bash "$top/examples/dense_channel/run_case.sh" "$out" 0.1 12 "$re0" "$steps" 1 > "$out.log" 2>&1 || true
  pf=$(grep "P_f (fraction" "$out.log" | sed -E 's/.*-> ([0-9.]+) at the end/\1/')
  yr=$(grep "<|y_r|>:" "$out.log" | sed -E 's/.*-> ([0-9.]+) at the end/\1/')
  wall=$(grep "wall time:" "$out.log" | sed -E 's/wall time: ([0-9.]+) s/\1/')
  echo "$re0,$tau,$umax,$steps,${pf:-nan},${yr:-nan},${wall:-nan}" >> "$csv"
  tail -1 "$csv"
done
/usr/bin/python3 - "$csv" > "$top/benchmarks/results/mach_suspension.md" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("| Re_0 | tau | U_max [lattice] | LBM steps | P_f | <\\|y_r\\|> | wall [s] |")
print("|---|---|---|---|---|---|---|")
for r in rows:
    print("| %s | %s | %s | %s | %s | %s | %s |" % (r["re0"], r["tau"], r["U_max_lattice"], r["lbm_steps"],
                                              r["P_f_end"], r["yr_end"], r["wall_s"]))
PY
cat "$top/benchmarks/results/mach_suspension.md"
# The READMEs' generated blocks, written again from the stored results.
/usr/bin/python3 "$top/scripts/write_generated_docs.py"
