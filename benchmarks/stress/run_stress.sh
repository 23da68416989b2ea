#!/usr/bin/env bash
# Stress tests of the coupled solver: each case runs to its end or until the
# stability watchdog stops it, and the table records the outcome, the step
# and message of a stop, the largest lattice speed reached, the deepest
# particle overlap, the fluid mass drift, whether any field file holds a
# non-finite value, and the wall time. Writes benchmarks/results/stress.csv
# and stress.md (README.md describes the cases).
#
#   bash benchmarks/stress/run_stress.sh [long-run LBM steps, default 100000]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
long=${1:-100000}
bin=${LBDEM_BIN:-$top/build/fix_lbm_coupling}
[ -x "$bin/lbdem" ] || bash "$top/scripts/build.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
csv=$top/benchmarks/results/stress.csv
echo "case,phi,re0,tau,collision,lbm_steps,outcome,stopped_at,max_lattice_speed,max_overlap,mass_drift,nonfinite_fields,wall_s" > "$csv"

row() {   # row NAME FOLDER START "phi,re0,tau,collision,steps"
  local end; end=$(date +%s.%N)
  /usr/bin/python3 "$here/stress_row.py" "$2" "$1,$4" "$(awk "BEGIN{print $end-$3}")" >> "$csv"
  tail -1 "$csv"
}

# channel NAME PHI RE0 TAU COLLISION STEPS [PACK_GAP] [EXTRA] [DEVELOPED]: the
# paper's 500 x 100 channel with disks of d = 12 (examples/dense_channel);
# DEVELOPED 1 starts the flow developed (init_flow poiseuille); the first
# mapping hands each disk the momentum of the fluid it covers.
channel() {
  local name=$1 phi=$2 re0=$3 tau=$4 coll=$5 steps=$6 gap=${7:-1.0} extra=${8:-} developed=${9:-0}
  local out=$work/$name start; start=$(date +%s.%N)
  LBDEM_TAU=$tau LBDEM_COLLISION=$coll LBDEM_PACK_GAP=$gap LBDEM_EXTRA="lub_pairs no $extra" \
  LBDEM_DEVELOPED=$developed \
    bash "$top/examples/dense_channel/run_case.sh" "$out" "$phi" 12 "$re0" "$steps" 1 > "$out.log" 2>&1 || true
  row "$name" "$out" "$start" "$phi,$re0,$tau,$coll,$steps"
}

# deck NAME DECK "phi,re0,tau,collision,steps" [-var ...]: a deck of this folder.
deck() {
  local name=$1 file=$2 fields=$3; shift 3
  local out=$work/$name start; mkdir -p "$out"; start=$(date +%s.%N)
  (cd "$out" && "$bin/lbdem" -in "$here/$file" -log none -screen screen.txt "$@" > /dev/null 2>&1) || true
  row "$name" "$out" "$start" "$fields"
}

# Dense: phi = 50 % at the paper's largest Re_0, disks packed 0.2 cells apart.
channel dense50_re100 0.50 100 1.1 bgk 5000 0.2
# Smallest tau: the flow developed from the start (the disks moving with
# it after the first mapping) at the lattice speed of Re_0 = 40 at
# tau = 1.1 (U_max = 0.12): Re_0 = 24 / (tau - 1/2) grows as tau falls.
for tau in 0.8 0.6 0.55 0.52 0.51; do
  re0=$(awk "BEGIN{printf \"%.0f\", 24/($tau-0.5)}")
  for coll in bgk trt; do channel "tau${tau}_$coll" 0.10 "$re0" "$tau" "$coll" 5000 1.0 "" 1; done
done
# Largest body force at tau = 1.1, developed as above: U_max = 0.3, 0.36,
# 0.45, 0.6 (Mach 0.52 - 1.04; the deck's mach_limit is 0.8).
for re0 in 100 120 150 200; do
  for coll in bgk trt; do channel "force_re${re0}_$coll" 0.10 "$re0" 1.1 "$coll" 5000 1.0 "" 1; done
done
# A heavy disk (10 rho_f) driven into a wall at 0.1, 0.3 and 0.5 lattice units.
for v in 0.1 0.3 0.5; do deck "wall_impact_v$v" in.wall_impact "0,0,1.1,bgk,1000" -var speed "$v"; done
# Disks (10 rho_f, 30 %) settling into a bed on the bottom wall under a channel flow.
mkdir -p "$work/packed_bed"
"$bin/lbdem_pack" --length 200 --height 100 --diameter 12 --phi 0.3 --dx 4e-5 --density 0.4 --seed 1 \
  --out "$work/packed_bed/bed.data" > /dev/null
deck packed_bed in.packed_bed "0.30,40,1.1,bgk,20000" -var data bed.data
# The mass drift of a long run, without and with mass_correction (default every 100 LBM steps).
channel long_no_correction 0.10 40 1.1 bgk "$long" 1.0 "mass_correction 0"
channel long_mass_correction 0.10 40 1.1 bgk "$long"
/usr/bin/python3 "$here/stress_table.py" "$csv" > "$top/benchmarks/results/stress.md"
cat "$top/benchmarks/results/stress.md"
# The READMEs' generated blocks, written again from the stored results.
/usr/bin/python3 "$top/scripts/write_generated_docs.py"
