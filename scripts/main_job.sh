#!/usr/bin/env bash
# Builds everything and runs the main job; results go to results/main/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=results/main
mkdir -p "$out"
build/examples/poiseuille_channel --out "$out"
/usr/bin/python3 examples/poiseuille/plot_profile.py "$out/poiseuille_profile.csv" "$out/poiseuille_profile.png"
echo "main job: summary in $out/summary.txt, picture in $out/poiseuille_profile.png"
cat "$out/summary.txt"
