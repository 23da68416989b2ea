#!/usr/bin/env bash
# Where a coupled LBM step's time goes, against the fluid kernel of the same
# run, on the paper's channel (500 x 100 cells, d = 12, Re_0 = 40, Table I,
# lambda = 150, examples/dense_channel/in.dense_channel), with the fixed
# sub-cycle and with the adaptive one (one DEM step per LBM step unless a
# Hertz contact can start within it):
#   main job   phi = 10 %, lattice frame 0.55 U_max (scripts/main_job.sh)
#   phi0.10    phi = 10 %, the deck's frame (0.75 U_max)
#   phi0.30    phi = 30 %, the deck's frame
# Each case runs STEPS LBM steps from its packing (seed 1); the fix's
# end-of-run time split is summed over the run's chunks
# (split_table.py). Ratios are taken within one run: wall time over the
# fluid kernel's time of that run. Then the two sub-cycles against each
# other over SEEDS packings (<|y_r|> and P_f after STEPS LBM steps): the
# dense suspension is chaotic, so the comparison is of their spread, not
# of single runs; and the disks' final positions, fixed against adaptive,
# beside the change another lattice frame makes. And the lone disk of examples/single_particle_migration
# (d = 12, 20000 LBM steps), with and without the adaptive sub-cycle. The
# fixed cases run on 2 OpenMP threads as well (case names ending in
# _threads2).
# Writes benchmarks/results/coupling_split.csv, coupling_positions.csv and
# coupling_split.md.
#
#   bash benchmarks/coupling/run_split.sh [STEPS, default 3000] [SEEDS, default 3]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
steps=${1:-3000}
seeds=${2:-3}
bin=${LBDEM_BIN:-$top/build/fix_lbm_coupling}
[ -x "$bin/lbdem" ] || bash "$top/scripts/build.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
deck=$top/examples/dense_channel/in.dense_channel
csv=$top/benchmarks/results/coupling_split.csv
echo "case,phi,frame,adaptive,seed,lbm_steps_asked,$(/usr/bin/python3 -c "import sys; sys.path.insert(0, '$here'); import split_table; print(split_table.HEADER)")" > "$csv"

# run_dense NAME PHI FRAME ADAPTIVE SEED [THREADS, default 1]
run_dense() {
  local name=$1 phi=$2 frame=$3 adaptive=$4 seed=$5 threads=${6:-1}
  local dir=$work/${name}_a${adaptive}_s${seed}
  mkdir -p "$dir"
  bash "$top/examples/dense_channel/pack_case.sh" "$dir/particles.data" "$phi" 12 "$seed" > /dev/null
  (cd "$dir" && "$bin/lbdem" -in "$deck" -log none -screen screen.txt -var data particles.data -var Re0 40 \
     -var lbm_steps "$steps" -var dump_every "$steps" -var fields_every 0 -var frame "$frame" \
     -var adaptive "$adaptive" -var threads "$threads" > /dev/null)
  echo "$name,$phi,$frame,$adaptive,$seed,$steps,$(/usr/bin/python3 "$here/split_table.py" "$dir/screen.txt")" >> "$csv"
  echo "$name adaptive $adaptive seed $seed: $(tail -1 "$csv")"
}
for seed in $(seq 1 "$seeds"); do
  for adaptive in 0 1; do
    run_dense main_job 0.1 0.55 $adaptive "$seed"
    run_dense phi0.10 0.1 0.75 $adaptive "$seed"
    run_dense phi0.30 0.3 0.75 $adaptive "$seed"
  done
done

# The same fixed-sub-cycle cases on 2 OpenMP threads (fix lb/mbb threads:
# the fluid kernel, the links and their loads; the mapping's cover and the
# DEM stay on one), after the runs on one, so that the pairs compare.
for seed in $(seq 1 "$seeds"); do
  run_dense main_job_threads2 0.1 0.55 0 "$seed" 2
  run_dense phi0.30_threads2 0.3 0.75 0 "$seed" 2
done

# How far the adaptive sub-cycle moves the disks, against how far another
# lattice frame moves them (a change of the discretisation, not of the
# physics): RMS of the difference in y / D between the final positions.
positions=$top/benchmarks/results/coupling_positions.csv
echo "seed,comparison,rms_dy_over_D" > "$positions"
for seed in $(seq 1 "$seeds"); do
  for case in main_job phi0.10 phi0.30; do
    echo "$seed,$case fixed vs adaptive,$(/usr/bin/python3 "$here/position_change.py" "$work/${case}_a0_s$seed/final.dump" "$work/${case}_a1_s$seed/final.dump")" >> "$positions"
  done
  echo "$seed,frame 0.55 vs 0.75 (fixed),$(/usr/bin/python3 "$here/position_change.py" "$work/main_job_a0_s$seed/final.dump" "$work/phi0.10_a0_s$seed/final.dump")" >> "$positions"
done

# The lone disk, in chunks of 1500 DEM steps (an adaptive LBM step may take
# one DEM step or lambda).
for adaptive in no yes; do
  dir=$work/lone_disk_$adaptive
  mkdir -p "$dir"
  (cd "$dir" && "$bin/lbdem" -in "$top/examples/single_particle_migration/in.migration" -log none \
     -screen screen.txt -var d 12 -var y0 40 -var lambda 150 -var adaptive "$adaptive" -var chunk 1500 \
     -var lbm_steps 20000 -var every 1000 > /dev/null)
  a=$([ "$adaptive" = yes ] && echo 1 || echo 0)
  echo "lone_disk,0,0,$a,1,20000,$(/usr/bin/python3 "$here/split_table.py" "$dir/screen.txt")" >> "$csv"
  echo "lone disk adaptive $adaptive: $(tail -1 "$csv")"
done

/usr/bin/python3 "$here/split_report.py" "$csv" "$positions" > "$top/benchmarks/results/coupling_split.md"
cat "$top/benchmarks/results/coupling_split.md"
# The READMEs' generated blocks, written again from the stored results.
/usr/bin/python3 "$top/scripts/write_generated_docs.py"
