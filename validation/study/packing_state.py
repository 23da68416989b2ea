"""How jammed a dense case's particles are: the pairs of disks whose
surfaces are closer than a gap (a periodic channel along x), and how their
streamwise velocities spread. A jammed plug has many such pairs and moves
almost as one body (small spread), at a speed of its own that may be far
from the lattice frame's (validation/study/README.md, phi = 50 %)."""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "examples", "dense_channel"))
from dense_snapshot import read_dump  # noqa: E402
from study_channel import D_CELLS, DX, L_CELLS, NU  # noqa: E402


def surface_gaps(x, y, radius, length):
    """Surface-to-surface distance of every pair of disks (i < j), the x
    axis periodic with the given length (nearest image)."""
    x, y, radius = (np.asarray(v, float) for v in (x, y, radius))
    i, j = np.triu_indices(len(x), k=1)
    dx = x[i] - x[j]
    dx -= length * np.round(dx / length)
    return np.hypot(dx, y[i] - y[j]) - radius[i] - radius[j]


def close_pairs(gaps, gap):
    """Number of pairs among surface_gaps' `gaps` whose surfaces are less than
    `gap` apart (overlapping included; gap 0 counts the overlaps alone)."""
    return int(np.count_nonzero(np.asarray(gaps) < gap))


def plug_state(atoms, length, gap, u_ref):
    """{'contacts', 'close_pairs', 'vx_mean', 'vx_spread', 'vx_max'} of one
    dump's particles (SI columns x y vx radius): pairs overlapping (in
    contact in the DEM) and closer than `gap`, velocities in units of u_ref."""
    gaps = surface_gaps(atoms["x"], atoms["y"], atoms["radius"], length)
    vx = np.asarray(atoms["vx"], float) / u_ref
    return {"contacts": close_pairs(gaps, 0.0), "close_pairs": close_pairs(gaps, gap),
            "vx_mean": float(vx.mean()), "vx_spread": float(vx.std()), "vx_max": float(vx.max())}


def main():
    """Prints the state of one dense-channel dump (the study's channel, fluid and lattice)."""
    ap = argparse.ArgumentParser(description="Jamming state of a dense-channel dump")
    ap.add_argument("dump", help="a particles.STEP.dump of examples/dense_channel")
    ap.add_argument("--re0", type=float, required=True, help="the case's Re_0 (for U_max,0 = 1.5 Re_0 nu / D)")
    ap.add_argument("--gap", type=float, default=0.1, help="closeness, in cells (default 0.1)")
    args = ap.parse_args()
    step, atoms = read_dump(args.dump)
    s = plug_state(atoms, L_CELLS * DX, args.gap * DX, 1.5 * args.re0 * NU / (D_CELLS * DX))
    print(f"DEM step {step}: {len(atoms['x'])} disks, {s['contacts']} pairs in contact, {s['close_pairs']} "
          f"closer than {args.gap:g} cells; u_x / U_max,0 mean {s['vx_mean']:.3f}, spread {s['vx_spread']:.3f}, "
          f"fastest {s['vx_max']:.3f}")


if __name__ == "__main__":
    main()
