#!/usr/bin/env bash
# Convergence in resolution of the settling sphere's terminal velocity
# (examples/settling_sphere/in.settling: rho_p / rho_f = 3, tau = 0.65,
# fully periodic box, a/L = 0.1): r = 2.5, 5, 10 cells in boxes of 25, 50,
# 100 cells, the steps growing as N^2 (the box's relaxation time), for the
# half-way (staircase) and the linear (interpolated) particle boundary. The
# reference is Stokes' velocity times the periodic-array factor of
# Hasimoto / Sangani & Acrivos (the deck's own). Writes
# benchmarks/results/settling_convergence.{csv,md}.
#
#   bash benchmarks/convergence/run_settling.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
bin=${LBDEM_BIN:-$top/build/fix_lbm_coupling}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
csv=$top/benchmarks/results/settling_convergence.csv
echo "boundary,r_cells,N_cells,lbm_steps,U_over_Uref,error,wall_s" > "$csv"
for boundary in halfway linear; do
  for spec in "2.5 25 1500" "5 50 6000" "10 100 24000"; do
    set -- $spec
    r=$1 N=$2 steps=$3
    start=$(date +%s.%N)
    (cd "$work" && "$bin/lbdem" -in "$top/examples/settling_sphere/in.settling" -log none -var N "$N" -var r "$r" \
       -var steps "$steps" -var boundary "$boundary" > "$work/run.log" 2>&1)
    end=$(date +%s.%N)
    ratio=$(grep "periodic correction" "$work/run.log" | tail -1 | sed -E "s/.*ratio ([0-9.e+-]+).*/\\1/")
    awk -v b="$boundary" -v r="$r" -v N="$N" -v s="$steps" -v q="$ratio" -v w="$(awk "BEGIN{print $end-$start}")" \
      'BEGIN{e = q - 1; if (e < 0) e = -e; printf "%s,%s,%s,%s,%.4f,%.4f,%.1f\n", b, r, N, s, q, e, w}' >> "$csv"
    tail -1 "$csv"
  done
done
/usr/bin/python3 - "$csv" > "$top/benchmarks/results/settling_convergence.md" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("| boundary | r [cells] | box [cells] | LBM steps | U / U_ref | error | wall [s] |")
print("|---|---|---|---|---|---|---|")
for r in rows:
    print("| %s | %s | %s | %s | %s | %s | %s |" % (r["boundary"], r["r_cells"], r["N_cells"], r["lbm_steps"],
                                              r["U_over_Uref"], r["error"], r["wall_s"]))
PY
cat "$top/benchmarks/results/settling_convergence.md"
# The READMEs' generated blocks, written again from the stored results.
/usr/bin/python3 "$top/scripts/write_generated_docs.py"
