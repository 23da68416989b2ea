#!/usr/bin/env bash
# Strong scaling on this machine: the same case on 1 rank, 2 MPI ranks and
# 1 rank with 2 OpenMP threads, with each run's time split (fluid kernel,
# ghost exchange, link passes, particle coupling, DEM) from fix lb/mbb's
# end-of-run report. Cases: the paper's 2D channel (500 x 100, phi = 10 %,
# d = 12 cells, the main job's case) and a 3D channel (128 x 64 x 64, 64
# spheres of r = 6). Writes benchmarks/results/scaling.csv and scaling.md,
# then the READMEs' generated blocks (scripts/write_generated_docs.py).
# Timings: run it on an otherwise quiet machine.
#
#   bash benchmarks/parallel/run_scaling.sh [LBM steps 2D] [LBM steps 3D]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
steps2d=${1:-3000} steps3d=${2:-200}
lbdem=$top/build/fix_lbm_coupling/lbdem
[ -x "$lbdem" ] || bash "$top/scripts/build.sh"
out=$top/benchmarks/results
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# One core per rank; a rank with threads gets as many cores (binding it to one
# core would put all its threads there).
mpirun=(mpirun --allow-run-as-root --oversubscribe)
csv=$out/scaling.csv
echo "case,ranks,threads,wall_s,mlups,kernel_pct,exchange_pct,links_pct,coupling_pct,dem_pct" > "$csv"

"$top/build/fix_lbm_coupling/lbdem_pack" --length 500 --height 100 --diameter 12 --phi 0.1 --dx 4e-5 \
  --density 0.04 --seed 1 --gap 1 --out "$work/particles.data" > /dev/null

# run CASE RANKS THREADS lbdem-args...
run() {
  local name=$1 ranks=$2 threads=$3
  shift 3
  local log=$work/$name.$ranks.$threads.txt
  local bind=(--bind-to core)
  [ "$threads" -gt 1 ] && bind=(--map-by "slot:PE=$threads" --bind-to core)
  (cd "$work" && OMP_NUM_THREADS=$threads OMP_PROC_BIND=close OMP_PLACES=cores \
     "${mpirun[@]}" "${bind[@]}" -np "$ranks" "$lbdem" -log none "$@" -var threads "$threads") > "$log" 2>&1 \
    || { tail -20 "$log"; exit 1; }
  local split mlups
  split=$(grep "time split:" "$log" | tail -1)
  mlups=$(grep "run done:" "$log" | tail -1 | sed -E 's/.* ([0-9.e+-]+) MLUPS/\1/')
  # The CSV keeps the particle coupling (mapping + forces) as one column and
  # counts the lubrication (every DEM step) with the DEM.
  /usr/bin/python3 "$here/../time_split.py" "$log" | awk -F, -v head="$name,$ranks,$threads" -v mlups="$mlups" \
    '{printf "%s,%s,%s,%s,%s,%s,%.1f,%.1f\n", head, $1, mlups, $2, $3, $4, $5 + $6, $7 + $8}' >> "$csv"
  echo "$name ranks $ranks threads $threads: $split"
}

deck2d=(-in "$top/examples/dense_channel/in.dense_channel" -var data particles.data -var Re0 40
        -var lbm_steps "$steps2d" -var dump_every "$steps2d" -var lambda 150 -var collision bgk -var frame 0)
deck3d=(-in "$here/in.channel_3d" -var steps "$steps3d")
for deck in 2d 3d; do
  if [ $deck = 2d ]; then args=("${deck2d[@]}"); name=channel_2d_500x100; else args=("${deck3d[@]}"); name=channel_3d_128x64x64; fi
  run $name 1 1 "${args[@]}"
  run $name 2 1 "${args[@]}"
  run $name 1 2 "${args[@]}"
done
/usr/bin/python3 "$here/scaling_table.py" "$csv" > "$out/scaling.md"
cat "$out/scaling.md"
# The READMEs' generated blocks, written again from the stored results.
/usr/bin/python3 "$top/scripts/write_generated_docs.py"
