"""What one lbdem run printed about its time and its particles, summed over
the run commands of the screen file (an adaptive run goes in chunks, each
with its own end-of-run report):

    /usr/bin/python3 benchmarks/coupling/split_table.py SCREEN

prints one CSV line: wall [s]; seconds in the fluid kernel, ghost exchange,
bounce-back links, particle mapping, link forces, lubrication, DEM and the
rest; the LBM steps that ran one DEM step and those that were sub-cycled;
the last progress line's LBM step, <|y_r|> and P_f. Exits 1 without a time
split (the run failed)."""
import re
import sys

NUMBER = r"([0-9.eE+-]+)"
SPLIT = re.compile(r"time split: %s s in all; fluid \S+ %% \(kernel %s, ghost exchange %s, links %s\), "
                   r"particle coupling \S+ %% \(mapping %s, forces %s\), lubrication %s %%, "
                   r"DEM and the rest %s %%" % ((NUMBER,) * 8))
ADAPTIVE = re.compile(r"adaptive sub-cycle: (\d+) LBM steps ran one DEM step of dt_LBM, (\d+) ran")
PROGRESS = re.compile(r"fix lb/mbb: +(\d+) +\d+ +\S+ +\S+ +\S+ +\S+ +([0-9.]+) +([0-9.]+)(?: +\S+ +\S+)?\s*$", re.M)
HEADER = ("wall_s,kernel_s,exchange_s,links_s,mapping_s,forces_s,lubrication_s,dem_rest_s,"
          "single_steps,subcycled_steps,lbm_step,mean_abs_yr,p_f")


def summarise(text):
    splits = SPLIT.findall(text)
    if not splits:
        return None
    seconds = [0.0] * 8
    for split in splits:
        wall = float(split[0])
        seconds[0] += wall
        for k, share in enumerate(split[1:]):
            seconds[k + 1] += wall * float(share) / 100.0
    single = sum(int(a) for a, _ in ADAPTIVE.findall(text))
    subcycled = sum(int(b) for _, b in ADAPTIVE.findall(text))
    progress = PROGRESS.findall(text)
    last = progress[-1] if progress else ("", "", "")
    return seconds + [single, subcycled] + list(last)


if __name__ == "__main__":
    row = summarise(open(sys.argv[1], errors="replace").read())
    if row is None:
        sys.exit("split_table.py: no time split in %s" % sys.argv[1])
    print(",".join("%.4g" % v if isinstance(v, float) else str(v) for v in row))
