#!/usr/bin/env bash
# The DEM side of a coupled run under each engine: LIGGGHTS (lbdem) and
# LAMMPS (lbdem_lammps) on the same decks, the fix's end-of-run time split
# giving the fluid's time and "DEM and the rest" (the engine's integration,
# contacts, neighbour lists, communication, output) in the same run:
#   disks    the paper's channel (500 x 100 cells, d = 12, Re_0 = 40, Table I
#            with rolling friction, lambda = 150), phi = 10 % and 30 %
#   spheres  64 Hertz spheres colliding in a 40^3 D3Q19 box (in.spheres_3d,
#            lambda = 50)
# Particle-steps per second = particles x DEM steps / DEM-and-rest seconds.
# Each case runs REPEATS times per engine, the engines alternating, and the
# table gives the median. Writes benchmarks/results/engines.csv and
# engines.md.
#
#   bash benchmarks/engines/run_engines.sh [LBM_STEPS, default 1000] [REPEATS, default 3]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
steps=${1:-1000}
repeats=${2:-3}
bin=${LBDEM_BIN:-$top/build/fix_lbm_coupling}
[ -x "$bin/lbdem_lammps" ] || bash "$top/scripts/build.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
csv=$top/benchmarks/results/engines.csv
echo "case,engine,repeat,particles,dem_steps,$(/usr/bin/python3 -c "import sys; sys.path.insert(0, '$top/benchmarks/coupling'); import split_table; print(split_table.HEADER)")" > "$csv"

# run_case NAME ENGINE REPEAT PARTICLES DEM_STEPS DIR COMMAND...
run_case() {
  local name=$1 engine=$2 repeat=$3 particles=$4 dem=$5 dir=$6
  shift 6
  (cd "$dir" && "$@" -log none -screen screen.txt > /dev/null)
  echo "$name,$engine,$repeat,$particles,$dem,$(/usr/bin/python3 "$top/benchmarks/coupling/split_table.py" "$dir/screen.txt")" >> "$csv"
  echo "$name $engine $repeat: $(tail -1 "$csv")"
}

for phi in 0.1 0.3; do
  data=$work/phi$phi.data
  bash "$top/examples/dense_channel/pack_case.sh" "$data" "$phi" 12 1 > /dev/null
  particles=$(awk '/ atoms/ {print $1; exit}' "$data")
  for repeat in $(seq 1 "$repeats"); do
    for engine in liggghts lammps; do
      exe=lbdem; [ $engine = lammps ] && exe=lbdem_lammps
      dir=$work/disks_${phi}_${engine}_$repeat; mkdir -p "$dir"
      run_case "disks_phi$phi" $engine "$repeat" "$particles" $((steps * 150)) "$dir" \
        "$bin/$exe" -in "$top/examples/dense_channel/in.dense_channel" -var data "$data" -var Re0 40 \
        -var lbm_steps "$steps" -var dump_every "$steps" -var fields_every 0
    done
  done
done

for repeat in $(seq 1 "$repeats"); do
  for engine in liggghts lammps; do
    exe=lbdem; [ $engine = lammps ] && exe=lbdem_lammps
    dir=$work/spheres_${engine}_$repeat; mkdir -p "$dir"
    run_case spheres_3d $engine "$repeat" 64 $((steps * 50)) "$dir" \
      "$bin/$exe" -in "$here/in.spheres_3d" -var steps "$steps"
  done
done

/usr/bin/python3 "$here/engines_report.py" "$csv" > "$top/benchmarks/results/engines.md"
cat "$top/benchmarks/results/engines.md"
# The READMEs' generated blocks, written again from the stored results.
/usr/bin/python3 "$top/scripts/write_generated_docs.py"
