"""Shared by the Python checks of lbm_io: the PASS/FAIL tally, the reference
that test_io_write_cases writes, and what the writer should have made of it.
"""
import os

import numpy as np


class Checks:
    """Prints one PASS/FAIL line per check and the closing tally."""

    def __init__(self):
        self.passed = 0
        self.failed = 0

    def true(self, what, ok):
        print(("PASS " if ok else "FAIL ") + what)
        if ok:
            self.passed += 1
        else:
            self.failed += 1
        return ok

    def summary(self):
        print(f"{self.passed} passed, {self.failed} failed")
        return 0 if self.failed == 0 else 1


def read_cases(folder):
    """Parses FOLDER/reference.txt into one dict per case."""
    cases, case = [], None
    with open(os.path.join(folder, "reference.txt")) as f:
        for line in f:
            key, *v = line.split()
            if key == "case":
                case = {"name": v[0], "outputs": []}
            elif key == "size":
                case["size"] = [int(x) for x in v]
            elif key == "units":
                case["units"] = v[0]
            elif key == "single_precision":
                case["single_precision"] = v[0] == "1"
            elif key == "datasets":
                case["datasets"] = v
            elif key == "scale":
                case["scale"] = [float(x) for x in v]
            elif key == "origin":
                case["origin"] = [float(x) for x in v]
            elif key == "output":
                case["outputs"].append({"step": int(v[0]), "time": float(v[1]), "ref": v[2], "file": v[3]})
            elif key == "end":
                cases.append(case)
    return cases


def read_reference(folder, case, out):
    """The program's own fields of one output, whole lattice, x fastest."""
    nx, ny, nz = case["size"]
    cells = nx * ny * nz
    raw = open(os.path.join(folder, out["ref"]), "rb").read()
    ref, at = {}, 0
    layout = [("rho", np.float64), ("ux", np.float64), ("uy", np.float64), ("uz", np.float64),
              ("flag", np.uint8)]
    if "particle_id" in case["datasets"]:
        layout.append(("particle_id", np.int32))
    for name, dtype in layout:
        size = cells * np.dtype(dtype).itemsize
        ref[name] = np.frombuffer(raw[at:at + size], dtype=dtype).reshape(nz, ny, nx)
        at += size
    assert at == len(raw), f"{out['ref']}: {len(raw)} bytes, expected {at}"
    return ref


def expected_datasets(case, ref):
    """Dataset name -> (values as the file must hold them, units), in the
    writer's order. With ref None the values are None (names and units only)."""
    real = np.float32 if case["single_precision"] else np.float64
    wanted = case["datasets"]
    out = {}

    def add(suffix, si):
        dx, dt, rho_f = case["scale"] if si else (1.0, 1.0, 1.0)
        if "density" in wanted:
            v = None if ref is None else (ref["rho"] * rho_f).astype(real)
            out["density" + suffix] = (v, "kg/m^3" if si else "lattice")
        if "velocity" in wanted:
            v = None if ref is None else \
                (np.stack([ref["ux"], ref["uy"], ref["uz"]], axis=-1) * (dx / dt)).astype(real)
            out["velocity" + suffix] = (v, "m/s" if si else "lattice")

    if case["units"] == "lattice":
        add("", False)
    elif case["units"] == "si":
        add("", True)
    else:
        add("", False)
        add("_si", True)
    if "flag" in wanted:
        out["flag"] = (None if ref is None else ref["flag"], "none")
    if "particle_id" in wanted:
        out["particle_id"] = (None if ref is None else ref["particle_id"], "none")
    return out


def geometry(case):
    """Mesh origin and spacing (x, y, z) in the output's length units."""
    if case["units"] == "lattice":
        return [0.0, 0.0, 0.0], [1.0, 1.0, 1.0]
    dx = case["scale"][0]
    return case["origin"], [dx, dx, dx]
