"""Table of benchmarks/results/engines.csv (run_engines.sh): per case and
engine the median over the repeats of the wall time, the fluid's time
(kernel, exchange, links), the particle coupling's (mapping, forces,
lubrication) and DEM-and-rest seconds, and the DEM's particle-steps per
second; the LAMMPS/LIGGGHTS ratio of the DEM time is taken within each
repeat (the two runs of a repeat follow each other).

    /usr/bin/python3 benchmarks/engines/engines_report.py benchmarks/results/engines.csv"""
import csv
import datetime
import platform
import statistics
import sys


def main(path):
    rows = list(csv.DictReader(open(path)))
    cases = []
    for r in rows:
        if r["case"] not in cases:
            cases.append(r["case"])
    print("# The DEM side under LIGGGHTS and LAMMPS\n")
    print("Written by `benchmarks/engines/run_engines.sh` on %s (%s, %s); medians over the repeats.\n"
          % (datetime.date.today().isoformat(), platform.node(), platform.processor() or platform.machine()))
    print("| case | engine | particles | DEM steps | wall [s] | fluid [s] | coupling [s] | DEM and rest [s] "
          "| particle-steps/s (DEM) | DEM time, LAMMPS / LIGGGHTS |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for case in cases:
        mine = [r for r in rows if r["case"] == case]
        ratios = []
        for repeat in sorted({r["repeat"] for r in mine}):
            pair = {r["engine"]: float(r["dem_rest_s"]) for r in mine if r["repeat"] == repeat}
            if "liggghts" in pair and "lammps" in pair and pair["liggghts"] > 0:
                ratios.append(pair["lammps"] / pair["liggghts"])
        for engine in ("liggghts", "lammps"):
            runs = [r for r in mine if r["engine"] == engine]
            if not runs:
                continue
            med = lambda key: statistics.median(float(r[key]) for r in runs)
            fluid = statistics.median(float(r["kernel_s"]) + float(r["exchange_s"]) + float(r["links_s"]) for r in runs)
            coupling = statistics.median(float(r["mapping_s"]) + float(r["forces_s"]) + float(r["lubrication_s"])
                                         for r in runs)
            dem = med("dem_rest_s")
            particles, steps = int(runs[0]["particles"]), int(runs[0]["dem_steps"])
            rate = particles * steps / dem if dem > 0 else float("nan")
            ratio = "%.2f (%.2f-%.2f)" % (statistics.median(ratios), min(ratios), max(ratios)) \
                if ratios and engine == "lammps" else ""
            print("| %s | %s | %d | %d | %.3g | %.3g | %.3g | %.3g | %.3g | %s |"
                  % (case, engine, particles, steps, med("wall_s"), fluid, coupling, dem, rate, ratio))
    print("\nDEM and rest: the engine's integration, contacts, neighbour lists, communication and output, "
          "i.e. the run's wall time less the fluid and the fix's particle coupling (the fix's own time split).")


if __name__ == "__main__":
    main(sys.argv[1])
