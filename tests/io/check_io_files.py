#!/usr/bin/python3
"""Reads back the output of test_io_write_cases with h5py and checks it.

    check_io_files.py FOLDER [--same-as OTHER_FOLDER]

For every case in FOLDER/reference.txt and each of its outputs: every value
of every dataset equals the program's own fields (FOLDER/<case>_<step>.ref)
exactly, after the SI scaling (density * rho_f, velocity * (dx / dt)) and
the float32 rounding the case asks for; the root and dataset attributes and
units; and the XDMF index: a Temporal Collection referencing both files,
with the right times, mesh dimensions, origin, spacing and attributes. No
temporary file may remain. With --same-as, every HDF5 file and the XDMF
index must hold the same contents as in OTHER_FOLDER (the 2-rank run
against the 1-rank run), and be byte-for-byte the same file.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

from io_check import Checks, expected_datasets, geometry, read_cases, read_reference

checks = Checks()


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def check_file(folder, case, out):
    path = os.path.join(folder, out["file"])
    nx, ny, nz = case["size"]
    tag = f"{case['name']} step {out['step']}"
    if not checks.true(f"{tag}: {out['file']} exists", os.path.isfile(path)):
        return
    expected = expected_datasets(case, read_reference(folder, case, out))
    with h5py.File(path, "r") as f:
        a = f.attrs
        checks.true(f"{tag}: attribute step = {out['step']}", int(a["step"]) == out["step"])
        checks.true(f"{tag}: attribute time = {out['time']!r} exactly", float(a["time"]) == out["time"])
        si = case["units"] != "lattice"
        checks.true(f"{tag}: time_units", text(a["time_units"]) == ("s" if si else "lattice"))
        checks.true(f"{tag}: units = {case['units']}", text(a["units"]) == case["units"])
        checks.true(f"{tag}: lattice_size", list(a["lattice_size"]) == [nx, ny, nz])
        if "scale" in case:
            dx, dt, rho_f = case["scale"]
            checks.true(f"{tag}: dx, dt, rho_f attributes",
                        (float(a["dx"]), float(a["dt"]), float(a["rho_f"])) == (dx, dt, rho_f))
            checks.true(f"{tag}: origin attribute", list(a["origin"]) == case["origin"])
        else:
            checks.true(f"{tag}: no scale attributes without a scale",
                        not any(k in a for k in ("dx", "dt", "rho_f", "origin")))
        checks.true(f"{tag}: datasets {sorted(expected)}", sorted(f.keys()) == sorted(expected))
        for name, (values, units) in expected.items():
            if name not in f:
                continue
            d = f[name]
            checks.true(f"{tag}: /{name} shape {values.shape} dtype {values.dtype}",
                        d.shape == values.shape and d.dtype == values.dtype)
            checks.true(f"{tag}: /{name} units '{units}'", text(d.attrs["units"]) == units)
            stored = d[...]
            same = stored.shape == values.shape and np.array_equal(stored, values)
            diff = float(np.max(np.abs(stored.astype(float) - values.astype(float)))) \
                if stored.shape == values.shape else float("inf")
            checks.true(f"{tag}: /{name} equals the program's fields exactly "
                        f"({values.size} values, max |diff| {diff:.3g})", same)
        if "flag" in expected:
            checks.true(f"{tag}: /flag values attribute",
                        text(f["flag"].attrs["values"]) == "0 Fluid, 1 Wall, 2 MovingWall, 3 Obstacle")


def check_xdmf(folder, case):
    path = os.path.join(folder, case["name"] + ".xdmf")
    tag = f"{case['name']}.xdmf"
    if not checks.true(f"{tag} exists", os.path.isfile(path)):
        return
    root = ET.parse(path).getroot()
    collection = root.find("Domain/Grid")
    checks.true(f"{tag}: a Temporal Collection",
                collection is not None and collection.get("GridType") == "Collection"
                and collection.get("CollectionType") == "Temporal")
    grids = collection.findall("Grid")
    outs = case["outputs"]
    checks.true(f"{tag}: {len(outs)} grids", len(grids) == len(outs))
    nx, ny, nz = case["size"]
    origin, spacing = geometry(case)
    names = list(expected_datasets(case, None))
    for grid, out in zip(grids, outs):
        g = f"{tag} step {out['step']}"
        checks.true(f"{g}: uniform grid", grid.get("GridType") == "Uniform")
        checks.true(f"{g}: time {out['time']!r}", float(grid.find("Time").get("Value")) == out["time"])
        topology = grid.find("Topology")
        checks.true(f"{g}: 3DCoRectMesh of {nz + 1} {ny + 1} {nx + 1} nodes",
                    topology.get("TopologyType") == "3DCoRectMesh"
                    and topology.get("Dimensions") == f"{nz + 1} {ny + 1} {nx + 1}")
        geo = grid.find("Geometry")
        items = geo.findall("DataItem")
        values = [[float(v) for v in item.text.split()] for item in items]
        checks.true(f"{g}: ORIGIN_DXDYDZ origin {origin} spacing {spacing} (listed z y x)",
                    geo.get("GeometryType") == "ORIGIN_DXDYDZ"
                    and values == [origin[::-1], spacing[::-1]])
        attributes = grid.findall("Attribute")
        checks.true(f"{g}: attributes {names}", [x.get("Name") for x in attributes] == names)
        for x in attributes:
            item = x.find("DataItem")
            name = x.get("Name")
            vector = name.startswith("velocity")
            dims = f"{nz} {ny} {nx}" + (" 3" if vector else "")
            file_name, _, dataset = item.text.strip().partition(":")
            checks.true(f"{g}: {name} cell-centred, {dims}, in {out['file']}:/{name}",
                        x.get("Center") == "Cell"
                        and x.get("AttributeType") == ("Vector" if vector else "Scalar")
                        and item.get("Dimensions") == dims and item.get("Format") == "HDF"
                        and file_name == out["file"] and dataset == "/" + name
                        and os.path.isfile(os.path.join(folder, file_name)))
            with h5py.File(os.path.join(folder, file_name), "r") as f:
                d = f[name]
                bytes_ = int(item.get("Precision"))
                kind = {"f": "Float", "u": "UChar", "i": "Int"}[d.dtype.kind]
                checks.true(f"{g}: {name} NumberType {kind} Precision {bytes_} matches the file",
                            item.get("NumberType") == kind and d.dtype.itemsize == bytes_)


def attributes_of(obj):
    return {k: np.asarray(v).tolist() if not isinstance(v, bytes) else v for k, v in obj.attrs.items()}


def check_same(folder, other):
    mine = sorted(f for f in os.listdir(folder) if f.endswith((".h5", ".xdmf")))
    theirs = sorted(f for f in os.listdir(other) if f.endswith((".h5", ".xdmf")))
    checks.true(f"same output files as {other} ({len(mine)})", mine == theirs)
    for name in mine:
        if name not in theirs:
            continue
        a, b = os.path.join(folder, name), os.path.join(other, name)
        if name.endswith(".xdmf"):
            checks.true(f"{name}: same text", open(a).read() == open(b).read())
            continue
        with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
            same = attributes_of(fa) == attributes_of(fb) and sorted(fa.keys()) == sorted(fb.keys())
            for key in fa.keys():
                if key in fb:
                    same = same and fa[key].dtype == fb[key].dtype \
                        and np.array_equal(fa[key][...], fb[key][...]) \
                        and attributes_of(fa[key]) == attributes_of(fb[key])
            checks.true(f"{name}: same datasets, values and attributes", same)
        # The writer stores no modification times, so equal contents make
        # equal bytes, however many ranks wrote them.
        checks.true(f"{name}: byte-for-byte identical", open(a, "rb").read() == open(b, "rb").read())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--same-as")
    args = parser.parse_args()
    cases = read_cases(args.folder)
    checks.true(f"reference lists 3 cases ({[c['name'] for c in cases]})", len(cases) == 3)
    for case in cases:
        for out in case["outputs"]:
            check_file(args.folder, case, out)
        check_xdmf(args.folder, case)
    left = [f for f in os.listdir(args.folder) if f.endswith(".tmp")]
    checks.true(f"no temporary file left ({left})", not left)
    if args.same_as:
        check_same(args.folder, args.same_as)
    return checks.summary()


if __name__ == "__main__":
    sys.exit(main())
