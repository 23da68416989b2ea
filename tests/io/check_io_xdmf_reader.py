#!/usr/bin/python3
"""Opens the XDMF indexes of test_io_write_cases with ParaView's own readers.

    check_io_xdmf_reader.py FOLDER

Uses VTK's vtkXdmfReader (ParaView's "XDMF Reader") and vtkXdmf3Reader
(ParaView's "Xdmf3ReaderS"), from Debian's python3-paraview. For each case
and reader: the time steps the reader reports are the output times; at each
time the grid has the lattice's cells, the bounds of the mesh in the output's
units, and cell arrays with the dataset names, sizes, components and values
of the reference (exactly). Exits 77 (ctest SKIP_RETURN_CODE) when the
readers cannot be imported.
"""
import os
import sys

try:
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import reference
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as Pipeline
    from vtkmodules.vtkIOXdmf2 import vtkXdmfReader
    from vtkmodules.vtkIOXdmf3 import vtkXdmf3Reader
except ImportError as e:
    print(f"SKIP: no XDMF reader importable ({e}); install Debian's python3-paraview")
    sys.exit(77)

import numpy as np

from io_check import Checks, expected_datasets, geometry, read_cases, read_reference

checks = Checks()


def first_block(data):
    """The uniform grid inside whatever the reader wraps it in."""
    while data is not None and data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    return data


def check_case(folder, case, reader_class):
    tag = f"{reader_class.__name__} {case['name']}"
    reader = reader_class()
    # vtkXdmf3Reader resolves the HDF5 file names against the XDMF file's
    # folder only when that is given (ParaView always passes absolute paths).
    reader.SetFileName(os.path.abspath(os.path.join(folder, case["name"] + ".xdmf")))
    reader.UpdateInformation()
    info = reader.GetOutputInformation(0)
    times = list(info.Get(Pipeline.TIME_STEPS())) if info.Has(Pipeline.TIME_STEPS()) else []
    wanted = [o["time"] for o in case["outputs"]]
    checks.true(f"{tag}: time steps {times} are the output times {wanted}", times == wanted)

    nx, ny, nz = case["size"]
    origin, spacing = geometry(case)
    bounds = [v for d in range(3) for v in (origin[d], origin[d] + case["size"][d] * spacing[d])]
    for out in case["outputs"]:
        reader.UpdateTimeStep(out["time"])
        grid = first_block(reader.GetOutputDataObject(0))
        g = f"{tag} t={out['time']!r}"
        if not checks.true(f"{g}: a grid", grid is not None):
            continue
        checks.true(f"{g}: {nx * ny * nz} cells", grid.GetNumberOfCells() == nx * ny * nz)
        got = list(grid.GetBounds())
        checks.true(f"{g}: bounds {got} = {bounds}", np.allclose(got, bounds, rtol=1e-12, atol=1e-15))
        cells = grid.GetCellData()
        names = sorted(cells.GetArrayName(i) for i in range(cells.GetNumberOfArrays()))
        expected = expected_datasets(case, read_reference(folder, case, out))
        checks.true(f"{g}: cell arrays {names}", names == sorted(expected))
        for name, (values, _) in expected.items():
            array = cells.GetArray(name)
            if array is None:
                continue
            seen = vtk_to_numpy(array)
            components = 3 if values.ndim == 4 else 1
            flat = values.reshape(-1, 3) if components == 3 else values.ravel()
            checks.true(f"{g}: {name} has {flat.shape[0]} x {components} values equal to the reference",
                        array.GetNumberOfTuples() == flat.shape[0]
                        and array.GetNumberOfComponents() == components
                        and seen.shape == flat.shape and np.array_equal(seen, flat))
        # A few values by cell position, as a ParaView user would probe them.
        if "velocity" in expected or "velocity_si" in expected:
            name = "velocity_si" if "velocity_si" in expected else "velocity"
            values = expected[name][0]
            for x, y, z in [(0, 0, 0), (nx - 1, ny // 2, nz - 1), (nx // 2, ny - 1, 0)]:
                centre = [origin[d] + ((x, y, z)[d] + 0.5) * spacing[d] for d in range(3)]
                cell = grid.FindCell(centre, None, 0, 1e-9 * spacing[0], reference(0), [0.0] * 3, [0.0] * 8)
                seen = vtk_to_numpy(cells.GetArray(name))[cell] if cell >= 0 else None
                checks.true(f"{g}: {name} at cell ({x}, {y}, {z}) = {values[z, y, x].tolist()}",
                            seen is not None and np.array_equal(seen, values[z, y, x]))


def main():
    folder = sys.argv[1]
    for case in read_cases(folder):
        for reader_class in (vtkXdmfReader, vtkXdmf3Reader):
            check_case(folder, case, reader_class)
    return checks.summary()


if __name__ == "__main__":
    sys.exit(main())
