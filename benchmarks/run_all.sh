#!/usr/bin/env bash
# Builds the benchmarks (if needed) and runs each with its default full
# settings, writing tables (.txt), CSV and PNG files into benchmarks/results/.
# Takes about 10 minutes on a 2-core machine; run it on an otherwise quiet
# machine, since the figures are timings.
#
#   benchmarks/run_all.sh                 # build dir: build-bench next to benchmarks/
#   BUILD_DIR=/path/to/build RESULTS_DIR=/tmp/results benchmarks/run_all.sh
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
build="${BUILD_DIR:-$root/build-bench}"
out="${RESULTS_DIR:-$here/results}"
python=/usr/bin/python3  # Debian's, which has matplotlib and numpy

if [ ! -f "$build/CMakeCache.txt" ]; then
  generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DLBDEM_WITH_LIGGGHTS=OFF
fi
cmake --build "$build" --target bench_mlups bench_kernel_variants bench_error_vs_time bench_stability_map

# One thread per core, not moved between cores while it runs.
export OMP_PROC_BIND="${OMP_PROC_BIND:-close}" OMP_PLACES="${OMP_PLACES:-cores}"
mkdir -p "$out"
bin="$build/benchmarks"
{ uname -a; lscpu | grep -E 'Model name|^CPU\(s\)|L2|L3'; uptime; } > "$out/machine.txt"

# Runs one benchmark, its table to the screen and to NAME.txt.
run() {
  local name="$1"
  shift
  local start=$SECONDS
  "$bin/$name" "$@" | tee "$out/${name#bench_}.txt"
  echo "[$name: $((SECONDS - start)) s]" | tee -a "$out/machine.txt"
}

run bench_mlups --csv "$out/mlups.csv"
run bench_kernel_variants --csv "$out/kernel_variants.csv"
run bench_error_vs_time --csv "$out/error_vs_time.csv"
"$python" "$here/plot_error_vs_time.py" "$out/error_vs_time.csv" "$out/error_vs_time.png"
run bench_stability_map --csv "$out/stability_map.csv"
"$python" "$here/plot_stability_map.py" "$out/stability_map.csv" "$out/stability_map.png"
uptime >> "$out/machine.txt"  # load during the run: these are timings
echo "results in $out"
# benchmarks/README.md's figures (and the other READMEs' generated blocks) from the stored results
if [ "$out" = "$here/results" ]; then
  "$python" "$root/scripts/write_generated_docs.py"
fi
