#!/usr/bin/env bash
# One dense-channel case: packing, lbdem run, analysis.
#   run_case.sh OUT_DIR PHI D_CELLS RE0 LBM_STEPS [SEED]
# Needs a build in build/ (scripts/build.sh), or LBDEM_BIN=folder holding
# lbdem and lbdem_pack (a copy, so that a long campaign keeps one version
# while build/ is rebuilt). Disks start at least
# LBDEM_PACK_GAP cells apart (default 1: every gap resolved by a fluid cell).
# LBDEM_LAUNCH prefixes the lbdem command (e.g. "mpirun -np 4"); LBDEM_TAU
# sets tau (default 1.1, Table I; the flow's lattice speed scales with tau - 1/2).
# LBDEM_EXTRA adds fix lb/mbb keywords (e.g. "lub_pairs yes lub_cutoff 2"; not
# "adaptive yes": the deck runs lbm_steps x lambda DEM steps, and an adaptive
# LBM step may take one DEM step, so the run would go on for up to lambda
# times as many LBM steps; examples/single_particle_migration runs adaptive
# in chunks), LBDEM_SKIN
# sets the neighbour skin in cells.
# LBDEM_DEVELOPED=1 starts the fluid developed (the disks take up the
# momentum of the fluid they cover).
# LBDEM_CHECKPOINT=N writes a restart pair (dense.STEP.restart + .h5) every N
# LBM steps; a case started again in the same OUT_DIR continues from one of
# its complete pairs (resume_point.py) instead of from the packing, and the
# pairs are removed once the case has finished.
# LBDEM_COUPLING sets the deck's particle coupling (unset: the deck's default;
# the paper's is "exchange standard particle_boundary halfway").
# LBDEM_FRAME sets the lattice frame's speed along the flow in units of
# U_max (the deck's `frame`; unset: its default 0.75; 0: the laboratory frame).
# LBDEM_ENGINE=lammps runs the case under LAMMPS (lbdem_lammps: pair granular
# with Mindlin tangential history and rolling/twisting resistance, see
# examples/engines/lammps/hertz.lmp) instead of LIGGGHTS (the default).
# LBDEM_STEADY_WINDOW=W (LBM steps) stops the case early once <|y_r|> has
# drifted by less than LBDEM_STEADY_TOL (default 0.003) over the last
# complete window of W (the deck's steady_window; "steady:" in screen.txt).
# A case resumed at a window's end gets the mean of the window before from
# its earlier run's screen output (resume_point.py, the deck's steady_prev).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
out=$1 phi=$2 d=$3 re0=$4 steps=$5 seed=${6:-1} collision=${LBDEM_COLLISION:-bgk}
mkdir -p "$out"
out=$(cd "$out" && pwd)
dx=4e-5 lambda=150
bin=${LBDEM_BIN:-$top/build/fix_lbm_coupling}
case ${LBDEM_ENGINE:-liggghts} in
  liggghts) executable=lbdem ;;
  lammps) executable=lbdem_lammps ;;
  *) echo "run_case.sh: LBDEM_ENGINE=${LBDEM_ENGINE} is not known (liggghts or lammps)" >&2; exit 2 ;;
esac
bash "$here/pack_case.sh" "$out/particles.data" "$phi" "$d" "$seed"
dump_every=$(( steps / 50 > 0 ? steps / 50 : 1 ))
# The restart pair an interrupted run continues from, and the mean of the
# steady-stop window before it (or -1): resume_point.py (not always the last
# pair: one at a window's end whose mean is known can stop sooner).
point=$(/usr/bin/python3 "$here/resume_point.py" "$out" "${LBDEM_STEADY_WINDOW:-0}" $lambda "$steps")
read -r resume steady_prev <<< "$point"
if [ "$resume" -gt 0 ]; then
  echo "run_case: resuming $out from DEM step $resume"
  # The earlier runs' output is kept: a second resume from the same pair
  # must not overwrite the first one's (it may hold the window before it).
  kept=until_$resume n=1
  while [ -e "$out/screen.$kept.txt" ] || [ -e "$out/log.$kept.lammps" ]; do kept=until_$resume.$n; n=$((n + 1)); done
  [ -f "$out/screen.txt" ] && mv "$out/screen.txt" "$out/screen.$kept.txt"
  [ -f "$out/log.lammps" ] && mv "$out/log.lammps" "$out/log.$kept.lammps"
fi
coupling_var=()
[ -n "${LBDEM_COUPLING:-}" ] && coupling_var=(-var coupling "$LBDEM_COUPLING")
[ -n "${LBDEM_FRAME:-}" ] && coupling_var+=(-var frame "$LBDEM_FRAME")
start=$(date +%s.%N)
(cd "$out" && ${LBDEM_LAUNCH:-} "$bin/$executable" -in "$here/in.dense_channel" -log log.lammps -screen screen.txt \
  -var data particles.data -var Re0 "$re0" -var lbm_steps "$steps" -var dump_every "$dump_every" \
  -var lambda $lambda -var collision "$collision" -var tau "${LBDEM_TAU:-1.1}" \
  -var extra "${LBDEM_EXTRA:-lub_pairs no}" -var skin "${LBDEM_SKIN:-0.1}" \
  -var checkpoint_every "${LBDEM_CHECKPOINT:-0}" -var resume_from "$resume" -var developed "${LBDEM_DEVELOPED:-0}" \
  "${coupling_var[@]}" \
  -var steady_window "${LBDEM_STEADY_WINDOW:-0}" -var steady_tol "${LBDEM_STEADY_TOL:-0.003}" -var steady_prev "$steady_prev") || { tail -20 "$out/screen.txt"; exit 1; }
end=$(date +%s.%N)
rm -f "$out"/dense.*.restart "$out"/dense.*.h5
grep "fix lb/mbb:" "$out/screen.txt" | tail -3
# U_max of the particle-free channel: G D^2 / (8 mu) with G = Re0 * 12 mu nu / D^3.
umax=$(awk "BEGIN{print 1.5*$re0*1e-6/0.004}")
/usr/bin/python3 "$here/analyse.py" "$out" --D 0.004 --umax "$umax" --lambda $lambda --dtlbm "$(awk "BEGIN{print (${LBDEM_TAU:-1.1}-0.5)*$dx*$dx/3e-6}")" \
  --wall-seconds "$(awk "BEGIN{print $end-$start}")" \
  --title "phi = $phi, d = $d cells (D/d = $(awk "BEGIN{printf \"%.1f\", 100/$d}")), Re_0 = $re0"
