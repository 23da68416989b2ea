#!/usr/bin/env bash
# Runs the validation cases through lbdem and writes the report:
#
#   bash validation/run.sh [quick|full] [CASE...]
#
# CASE: a1_poiseuille a2_settling a3_lift a3_migration a3_independent frame_lift (both modes),
# a2b_ten_cate (full).
#
# quick (default, about 1 min on one core) writes validation/report_quick/,
# full (about an hour) writes validation/report/. Environment:
#   LBDEM=path             the executable (default build/fix_lbm_coupling/lbdem)
#   VALIDATION_OUT=dir     the report folder
#   VALIDATION_REUSE=1     analyse the runs already in the report folder again
#                          (a run whose log lacks its completion line is rerun)
#   VALIDATION_REGRESSION_FAILS=1  a regression bound outside sets the exit status too
# Prints PASS/FAIL per check and per case; exits 1 if anything failed. A full
# run into validation/report/ then writes the READMEs' generated blocks from
# the stored results (scripts/write_generated_docs.py).
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
mode="${1:-quick}"
case "$mode" in quick|full) ;; *) echo "usage: $0 [quick|full] [case...]" >&2; exit 2;; esac
shift || true
cases=("$@")
if [ ${#cases[@]} -eq 0 ]; then
  cases=(a1_poiseuille a2_settling a3_lift a3_migration a3_independent frame_lift)
  [ "$mode" = full ] && cases+=(a2b_ten_cate)     # full only: four runs of a closed box
fi
lbdem="${LBDEM:-$root/build/fix_lbm_coupling/lbdem}"
if [ "$mode" = full ]; then out="${VALIDATION_OUT:-$here/report}"; else out="${VALIDATION_OUT:-$here/report_quick}"; fi
# Debian's interpreter: numpy, scipy, matplotlib and h5py are installed for it.
py=/usr/bin/python3
if [ ! -x "$lbdem" ]; then echo "validation: no lbdem executable at $lbdem (build first, or set LBDEM)" >&2; exit 1; fi
mkdir -p "$out"
start=$(date +%s)
for c in "${cases[@]}"; do
  echo "== $c ($mode)"
  rm -f "$out/$c/result.json"       # a crashed case must not leave an old result behind
  "$py" "$here/$c.py" --mode "$mode" --lbdem "$lbdem" --out "$out" || echo "== $c: FAIL"
done
"$py" "$here/report.py" "$out" "$mode" "$(( $(date +%s) - start ))" "${cases[@]}"
rc=$?
echo "report: $out/report.md"
# The stored report's figures in validation/README.md (and the other READMEs'
# generated blocks), written again from the stored results.
if [ "$out" = "$here/report" ]; then
  "$py" "$root/scripts/write_generated_docs.py" || echo "validation: the READMEs' generated blocks could not be written" >&2
fi
exit $rc
