#!/usr/bin/env bash
# Builds everything and runs the main job: a dense-suspension channel of the
# reference paper (500 x 100 cells, phi = 10 %, d = 12 cells, Re_0 = 40, BGK,
# Table I parameters), 150000 LBM steps (22.5 million DEM steps, 15 % of the
# paper's runs: long enough for the disks to gather in two bands). Writes
# results/main/migration.png (particles over the velocity field, <|y_r|>(t),
# P_f(t)), results/main/summary.txt and the raw run files; with the defaults
# it stores the summary in examples/dense_channel/main_job_summary.txt and
# writes the READMEs' figures from it. The lattice moves
# with the disks at 0.55 U_max, as the full study runs this phi and Re_0
# (validation/study/README.md, "The disks' speed, and the frame per phi").
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=results/main
rm -rf "$out"
LBDEM_FRAME=${LBDEM_FRAME:-0.55} bash examples/dense_channel/run_case.sh "$out" 0.1 12 40 "${LBDEM_MAIN_STEPS:-150000}" 1
echo "main job: picture $out/migration.png, summary $out/summary.txt"
# The main job with its defaults: its summary is stored and every README
# figure of it is written from that (scripts/write_generated_docs.py: the
# main job's own blocks and the other READMEs that quote it).
if [ -z "${LBDEM_MAIN_STEPS:-}${LBDEM_FRAME:-}" ] && [ "${LBDEM_ENGINE:-liggghts}" = liggghts ]; then
  stored=examples/dense_channel/main_job_summary.txt
  commit=$(git rev-parse --short HEAD 2>/dev/null || echo "not recorded")
  if [ -n "$(git status --porcelain -- lbm_solver fix_lbm_coupling examples/dense_channel/in.dense_channel \
             examples/dense_channel/run_case.sh 2>/dev/null)" ]; then
    commit="$commit with local changes"
  fi
  { cat "$out/summary.txt"; echo "run: $(date -u '+%Y-%m-%d %H:%M') UTC, commit $commit"; } > "$stored"
  /usr/bin/python3 scripts/write_generated_docs.py > /dev/null
  echo "main job: summary stored in $stored, README figures written from it"
fi
