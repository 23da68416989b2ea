"""Writes the measured figures of benchmarks/parallel/README.md from the
stored results, into the block marked `<!-- BEGIN generated:parallel-scaling -->`
... `<!-- END generated:parallel-scaling -->`:

    /usr/bin/python3 benchmarks/parallel/write_readme_tables.py [--check]

Reads benchmarks/results/scaling.csv, which run_scaling.sh wrote, through
benchmarks/bench_readme_common.py. run_scaling.sh calls it through
scripts/write_generated_docs.py. --check changes nothing and exits 1 if the
README differs from what this writes (scripts/check_generated_docs.sh).
Standard library only.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))   # benchmarks/
from bench_readme_common import ROOT, fill, fl, rows  # noqa: E402
import generated_blocks  # noqa: E402  (scripts/, which bench_readme_common puts on the path)


def scaling_block():
    r = rows("scaling.csv")
    names = {"channel_2d_500x100": "2D channel", "channel_3d_128x64x64": "3D channel"}
    cases = list(dict.fromkeys(x["case"] for x in r))
    run = {(x["case"], x["ranks"], x["threads"]): x for x in r}
    L = ["| case | 1 rank | 2 ranks | 1 rank x 2 threads |", "|---|---|---|---|"]
    speedup = {}
    for c in cases:
        base = fl(run[(c, "1", "1")], "wall_s")
        cells = ["%.3g s (%.0f MLUPS)" % (base, fl(run[(c, "1", "1")], "mlups"))]
        for key in (("2", "1"), ("1", "2")):
            x = run[(c,) + key]
            speedup[(c,) + key] = base / fl(x, "wall_s")
            cells.append("%.3g s: x %.2f (%.0f MLUPS)" % (fl(x, "wall_s"), speedup[(c,) + key], fl(x, "mlups")))
        L.append("| %s | %s |" % (names.get(c, c), " | ".join(cells)))
    two_d, three_d = [c for c in cases if "2d" in c][0], [c for c in cases if "3d" in c][0]
    ranks_better = all(speedup[(c, "2", "1")] > speedup[(c, "1", "2")] for c in cases)
    pct = lambda c, ranks, key: "%.0f %%" % fl(run[(c, ranks, "1")], key)
    L += ["", fill(
        "Threads speed up the fluid kernel only; the particle coupling (%s and %s of the one-rank runs, 2D and "
        "3D) and LIGGGHTS' DEM (%s in 2D) stay serial in a rank, so ranks, which split them too, %s. The ghost "
        "exchange takes %s (2D) and %s (3D, including the wait for the slower rank) of the two-rank runs. The "
        "3D case's link passes (%s of its one-rank run) are bound by memory latency: every link touches two "
        "population arrays at scattered places." % (
            pct(two_d, "1", "coupling_pct"), pct(three_d, "1", "coupling_pct"), pct(two_d, "1", "dem_pct"),
            "scale better" if ranks_better else "do not always scale better here",
            pct(two_d, "2", "exchange_pct"), pct(three_d, "2", "exchange_pct"), pct(three_d, "1", "links_pct")))]
    return "\n".join(L)


def files():
    return {"benchmarks/parallel/README.md": {
        "parallel-scaling": scaling_block(),
    }}


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
