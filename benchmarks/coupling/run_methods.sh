#!/usr/bin/env bash
# The two couplings' cost per LBM step on the paper's channel (500 x 100
# cells, d = 12, Re_0 = 40, lambda = 150, examples/dense_channel/in.dense_channel,
# the deck's frame 0.75 U_max, fixed sub-cycle, one thread): the deck's
# bounce-back coupling (exchange galilean particle_boundary linear) and the
# partially saturated cells (coupling psm), at phi = 10 % and 30 %, from the
# same packing (seed 1), each for STEPS LBM steps. The fix's end-of-run time
# split gives each part; the ratios are taken within one run (wall over the
# fluid kernel of plain fluid cells is not available for psm, whose kernel
# share includes its partially saturated cells), and between the two
# couplings' runs made one after the other.
# Writes benchmarks/results/coupling_methods.csv and coupling_methods.md.
#
#   bash benchmarks/coupling/run_methods.sh [STEPS, default 2000]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
steps=${1:-2000}
bin=${LBDEM_BIN:-$top/build/fix_lbm_coupling}
[ -x "$bin/lbdem" ] || bash "$top/scripts/build.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
deck=$top/examples/dense_channel/in.dense_channel
csv=$top/benchmarks/results/coupling_methods.csv
echo "coupling,phi,lbm_steps_asked,$(/usr/bin/python3 -c "import sys; sys.path.insert(0, '$here'); import split_table; print(split_table.HEADER)")" > "$csv"
for phi in 0.1 0.3; do
  bash "$top/examples/dense_channel/pack_case.sh" "$work/p$phi.data" "$phi" 12 1 > /dev/null
  for coupling in mbb psm; do
    dir=$work/${coupling}_$phi
    mkdir -p "$dir"
    if [ "$coupling" = psm ]; then keywords="coupling psm"; else keywords="exchange galilean particle_boundary linear"; fi
    (cd "$dir" && "$bin/lbdem" -in "$deck" -log none -screen screen.txt -var data "$work/p$phi.data" -var Re0 40 \
       -var lbm_steps "$steps" -var dump_every "$steps" -var fields_every 0 -var adaptive 0 \
       -var coupling "$keywords" > /dev/null)
    echo "$coupling,$phi,$steps,$(/usr/bin/python3 "$here/split_table.py" "$dir/screen.txt")" >> "$csv"
    echo "$coupling phi $phi: $(tail -1 "$csv")"
  done
done
/usr/bin/python3 "$here/methods_report.py" "$csv" "$top/benchmarks/results/coupling_methods.md" "$(uname -n)"
