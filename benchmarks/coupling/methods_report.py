"""coupling_methods.md from coupling_methods.csv (run_methods.sh): per case
the seconds per LBM step and the shares of the fluid kernel (with psm: the
plain and the partially saturated cells), the links, the mapping, the
forces, the lubrication and the DEM; then psm's time per step over mbb's
at each phi, from runs made one after the other.

    /usr/bin/python3 benchmarks/coupling/methods_report.py CSV MD MACHINE"""
import csv
import os
import sys
import time

rows = list(csv.DictReader(open(sys.argv[1])))
out, machine = sys.argv[2], sys.argv[3]
L = ["# The two couplings' cost per LBM step", "",
     "Written by `benchmarks/coupling/run_methods.sh` on %s, %s. The paper's channel (500 x 100, d = 12, "
     "Re_0 = 40, lambda = 150, frame 0.75 U_max, fixed sub-cycle, one thread), seed 1, from the same "
     "packing for both couplings. mbb: exchange galilean particle_boundary linear (the deck's default); "
     "psm: partially saturated cells. Load average when the report was written: %.2f (on %d cores; other "
     "work on the machine slows both couplings alike, the ratios less than the times)." % (
         time.strftime("%Y-%m-%d", time.gmtime()), machine, os.getloadavg()[0], os.cpu_count() or 1), "",
     "| coupling | phi | LBM steps | wall [s] | ms per LBM step | kernel % | links % | mapping % | forces % | "
     "lubrication % | DEM and rest % |", "|---|---|---|---|---|---|---|---|---|---|---|"]
per_step = {}
for r in rows:
    wall = float(r["wall_s"])
    steps = int(r["lbm_step"]) if r["lbm_step"] else int(r["lbm_steps_asked"])
    per_step[(r["coupling"], r["phi"])] = wall / steps
    share = lambda k: 100.0 * float(r[k]) / wall
    L.append("| %s | %s | %d | %.2f | %.3f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |" % (
        r["coupling"], r["phi"], steps, wall, 1e3 * wall / steps, share("kernel_s"), share("links_s"),
        share("mapping_s"), share("forces_s"), share("lubrication_s"), share("dem_rest_s")))
L += ["", "| phi | psm / mbb, time per LBM step |", "|---|---|"]
for phi in sorted({r["phi"] for r in rows}):
    if ("mbb", phi) in per_step and ("psm", phi) in per_step:
        L.append("| %s | %.2f |" % (phi, per_step[("psm", phi)] / per_step[("mbb", phi)]))
open(out, "w").write("\n".join(L) + "\n")
print("\n".join(L))
