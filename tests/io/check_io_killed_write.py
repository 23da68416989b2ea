#!/usr/bin/python3
"""Kills a writing run at random moments and checks what it leaves.

    check_io_killed_write.py TEST_IO_ATOMIC FOLDER

Each trial starts `TEST_IO_ATOMIC --write-loop` (steps of a 96^3 box written
back to back), sends SIGKILL after a random delay, and then requires: every
file under a final name (box_<step>.h5) opens and holds the whole lattice
with the values of its step; the XDMF index parses and references only such
files. A temporary left by the kill is allowed (it is never read); at least
one trial must have been killed mid-write, or the test proved nothing.
"""
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import h5py
import numpy as np

from io_check import Checks

N = 96
TRIALS = 8
checks = Checks()


def check_leftovers(folder, trial):
    finals = sorted(f for f in os.listdir(folder) if f.endswith(".h5"))
    whole = True
    for name in finals:
        try:
            with h5py.File(os.path.join(folder, name), "r") as f:
                step = int(f.attrs["step"])
                rho = f["density"][...]
                ux = f["velocity"][..., 0]
                whole = whole and name == f"box_{step:08d}.h5" and rho.shape == (N, N, N) \
                    and np.all(rho == 1.0 + step / 1000.0) \
                    and np.array_equal(ux.ravel(), np.arange(N ** 3, dtype=float)) \
                    and f["flag"].shape == (N, N, N)
        except (OSError, KeyError) as e:
            print(f"  {name}: {e}")
            whole = False
    checks.true(f"trial {trial}: all {len(finals)} files under final names are whole", whole)

    index = os.path.join(folder, "box.xdmf")
    referenced = []
    if os.path.exists(index):
        try:
            root = ET.parse(index).getroot()
            referenced = sorted({item.text.split(":")[0] for item in root.iter("DataItem")
                                 if item.get("Format") == "HDF"})
        except ET.ParseError as e:
            referenced = [f"unparsable index: {e}"]
    checks.true(f"trial {trial}: the index references only whole files ({len(referenced)})",
                all(r in finals for r in referenced))
    return [f for f in os.listdir(folder) if f.endswith(".tmp")]


def main():
    program, folder = sys.argv[1], sys.argv[2]
    rng = random.Random(20240611)
    mid_write = 0
    for trial in range(TRIALS):
        trial_folder = os.path.join(folder, f"trial{trial}")
        run = subprocess.Popen([program, "--write-loop", trial_folder, str(N)],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        # Wait for the first complete step, then kill at a random moment.
        first = run.stdout.readline()
        if not first.startswith("wrote"):
            run.kill()
            run.wait()
            checks.true(f"trial {trial}: the writer started ({first.strip()!r})", False)
            continue
        time.sleep(rng.uniform(0.05, 0.6))
        run.send_signal(signal.SIGKILL)
        run.wait()
        run.stdout.close()
        temporaries = check_leftovers(trial_folder, trial)
        print(f"  trial {trial}: killed with temporaries {temporaries or 'none'}")
        mid_write += bool(temporaries)
        shutil.rmtree(trial_folder)  # up to a few hundred MB per trial
    checks.true(f"{mid_write} of {TRIALS} kills landed mid-write (at least one needed)", mid_write > 0)
    return checks.summary()


if __name__ == "__main__":
    sys.exit(main())
