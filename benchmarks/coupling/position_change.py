"""RMS of the change in y / D of the same disks between two final dumps of the
dense channel (write_dump final.dump, sorted by id; D = 4 mm):

    /usr/bin/python3 benchmarks/coupling/position_change.py A.dump B.dump
"""
import sys

import numpy as np

D = 0.004


def heights(path):
    lines = open(path).read().splitlines()
    n = int(lines[3])
    header = lines[8].split()[2:]
    data = np.loadtxt(lines[9:9 + n], ndmin=2)
    return dict(zip(data[:, header.index("id")].astype(int), data[:, header.index("y")]))


a, b = heights(sys.argv[1]), heights(sys.argv[2])
common = sorted(set(a) & set(b))
print("%.4g" % np.sqrt(np.mean([((a[i] - b[i]) / D) ** 2 for i in common])))
