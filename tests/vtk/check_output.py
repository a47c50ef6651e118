#!/usr/bin/env python3
"""The VTU/PVD output of a valve run and of a cylinder run, read back by VTK's own readers
(Debian python3-vtk9, the library ParaView is built on), against what the run says in its CSV.

For every data set of fields.pvd: the file exists and vtkXMLUnstructuredGridReader reads it;
every cell is a quadratic triangle (VTK type 22); the points are the cells' corners and
mid-edge nodes, each used (points = corners + mid-edge nodes); the point count is history.csv's
`nodes` at that step where the run records it (the valve: the mesh changes at each remesh),
else the same in every file (the cylinder); the fields are `velocity` (3 components) and
`pressure` (1), finite, one value per point; the PVD's time is history.csv's time of the step
in the file's name, increasing, the last one the case's end.

And a 3D file: the Schäfer–Turek 3D-1Z solution valvefsi_bench_cylinder_3d writes on a coarse
mesh, whose every cell must be VTK's quadratic tetrahedron (type 24) with its mid nodes in VTK's
order: points 4-9 in the middle of the edges 0-1, 1-2, 2-0, 0-3, 1-3, 2-3 (checked on the straight
cells, away from the cylinder).

usage: /usr/bin/python3 tests/vtk/check_output.py VALVEFSI SOURCE_DIR WORK_DIR [BENCH_CYLINDER_3D]
"""
import csv
import math
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

RUNS = {
    # name: (case, overrides, end time): a TU/e valve run through five remeshes, and the
    # Schäfer–Turek 2D-3 cylinder on a coarser mesh for a few steps.
    "valve": ("cases/tue_validation.toml", ["time.end=0.3", "output.fields_every=10", "output.figures=true"], 0.3),
    "cylinder": ("cases/cylinder_2d3.toml",
                 ["mesh.size_scale=3", "time.dt=0.01", "time.end=0.08", "output.fields_every=2"], 0.08),
}
EXPECTED_FIELDS = {"velocity": 3, "pressure": 1}


def history(folder):
    """{step: (time, nodes or None)} from history.csv; step 0 is the initial state."""
    rows = {0: (0.0, None)}
    with open(folder / "history.csv") as f:
        for r in csv.DictReader(f):
            nodes = int(r["nodes"]) if "nodes" in r else None
            rows[int(r["step"])] = (float(r["time [s]"]), nodes)
    return rows


def read_vtu(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise RuntimeError(f"{path}: VTK's reader failed (error code {reader.GetErrorCode()})")
    return reader.GetOutput()


def check_grid(grid, path, expect_points, fail):
    points, cells = grid.GetNumberOfPoints(), grid.GetNumberOfCells()
    if points == 0 or cells == 0:
        fail(f"{path.name}: {points} points, {cells} cells")
        return
    types = {grid.GetCellType(i) for i in range(cells)}
    if types != {vtk.VTK_QUADRATIC_TRIANGLE}:
        fail(f"{path.name}: cell types {sorted(types)}, expected only {vtk.VTK_QUADRATIC_TRIANGLE} (quadratic triangle)")
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(cells, 6)
    corners, mids = set(conn[:, :3].ravel()), set(conn[:, 3:].ravel())
    if corners & mids or len(corners) + len(mids) != points:
        fail(f"{path.name}: {points} points, but {len(corners)} corners and {len(mids)} mid-edge nodes "
             f"({len(corners & mids)} both)")
    if expect_points is not None and points != expect_points:
        fail(f"{path.name}: {points} points, history.csv says {expect_points} nodes")
    data = grid.GetPointData()
    names = {data.GetArrayName(i): data.GetArray(i) for i in range(data.GetNumberOfArrays())}
    if set(names) != set(EXPECTED_FIELDS):
        fail(f"{path.name}: fields {sorted(names)}, expected {sorted(EXPECTED_FIELDS)}")
    for name, comps in EXPECTED_FIELDS.items():
        a = names.get(name)
        if a is None:
            continue
        values = vtk_to_numpy(a)
        if a.GetNumberOfComponents() != comps or a.GetNumberOfTuples() != points or not all(map(math.isfinite, values.ravel())):
            fail(f"{path.name}: '{name}' has {a.GetNumberOfComponents()} components, {a.GetNumberOfTuples()} tuples "
                 f"for {points} points, or a value that is not finite")


def check_run(folder, end, fail):
    """The number of data sets checked, and the distinct point counts seen."""
    steps = history(folder)
    datasets = ET.parse(folder / "fields.pvd").getroot().findall("./Collection/DataSet")
    if len(datasets) < 3:
        fail(f"{folder.name}: fields.pvd lists {len(datasets)} data sets, expected at least 3")
    last_time, counts = -math.inf, set()
    for d in datasets:
        path = folder / d.get("file")
        time = float(d.get("timestep"))
        step = int(path.stem.rsplit("_", 1)[1])
        if not path.exists():
            fail(f"{folder.name}: fields.pvd names {path.name}, which is not there")
            continue
        if step not in steps or abs(steps[step][0] - time) > 1e-12 * max(1.0, abs(time)):
            fail(f"{path.name}: fields.pvd says t = {time}, history.csv {steps.get(step, ('no such step',))[0]}")
        if time <= last_time:
            fail(f"{path.name}: t = {time} does not increase (previous {last_time})")
        last_time = time
        grid = read_vtu(path)
        check_grid(grid, path, steps.get(step, (0, None))[1], fail)
        counts.add(grid.GetNumberOfPoints())
    if abs(last_time - end) > 1e-9:
        fail(f"{folder.name}: the last data set is at t = {last_time}, the case ends at {end}")
    return len(datasets), counts


VTK_TETRA_EDGES = [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)]


def check_tetrahedra(bench, work, fail):
    """The 3D VTU: its cell type, VTK's mid-node order, its fields; returns (cells, points)."""
    path = work / "cylinder_3d.vtu"
    run = subprocess.run([str(bench), "0.3", "0.08", str(path)], capture_output=True, text=True)
    if run.returncode != 0 or not path.exists():
        fail(f"cylinder_3d: {bench} exited {run.returncode}: {run.stderr.strip()[-300:]}")
        return 0, 0
    grid = read_vtu(path)
    cells, points = grid.GetNumberOfCells(), grid.GetNumberOfPoints()
    types = {grid.GetCellType(i) for i in range(cells)}
    if types != {vtk.VTK_QUADRATIC_TETRA}:
        fail(f"cylinder_3d.vtu: cell types {sorted(types)}, expected only {vtk.VTK_QUADRATIC_TETRA}")
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(cells, 10)
    xyz = vtk_to_numpy(grid.GetPoints().GetData())
    straight = 0
    for c in conn:
        mids = [0.5 * (xyz[c[i]] + xyz[c[j]]) for i, j in VTK_TETRA_EDGES]
        if min(math.hypot(m[0] - 0.5, m[1] - 0.2) for m in mids) < 0.05 + 0.1:
            continue  # near the cylinder an edge may be curved
        straight += 1
        for k, m in enumerate(mids):
            if np.linalg.norm(xyz[c[4 + k]] - m) > 1e-12:
                fail(f"cylinder_3d.vtu: point {4 + k} of a cell is not in the middle of its VTK edge "
                     f"{VTK_TETRA_EDGES[k]}")
                return cells, points
    if straight < 100:
        fail(f"cylinder_3d.vtu: only {straight} straight cells checked")
    data = grid.GetPointData()
    comps = {data.GetArrayName(i): data.GetArray(i).GetNumberOfComponents() for i in range(data.GetNumberOfArrays())}
    if comps != {"velocity": 3, "pressure": 1}:
        fail(f"cylinder_3d.vtu: fields {comps}, expected velocity (3) and pressure (1)")
    return cells, points


def main():
    valvefsi, source, work = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
    failures = []
    for name, (case, sets, end) in RUNS.items():
        out = work / name
        cmd = [str(valvefsi), "run", str(source / case), "--out", str(out)] + [a for s in sets for a in ("--set", s)]
        run = subprocess.run(cmd, capture_output=True, text=True)
        if run.returncode != 0:
            failures.append(f"{name}: {' '.join(cmd)} exited {run.returncode}: {run.stderr.strip()[-300:]}")
            continue
        n, counts = check_run(out, end, lambda m, name=name: failures.append(f"{name}: {m}"))
        fixed_mesh = name == "cylinder"
        if fixed_mesh and len(counts) != 1:
            failures.append(f"{name}: the fixed mesh has point counts {sorted(counts)} in its files")
        if not fixed_mesh and len(counts) < 2:
            failures.append(f"{name}: one point count {sorted(counts)} through the remeshes")
        print(f"vtk: {name}: {n} data sets read by vtkXMLUnstructuredGridReader, point counts {sorted(counts)}")
    if len(sys.argv) > 4:
        cells, points = check_tetrahedra(pathlib.Path(sys.argv[4]).resolve(), work,
                                         lambda m: failures.append(f"3D: {m}"))
        print(f"vtk: cylinder_3d: {cells} quadratic tetrahedra, {points} points read by vtkXMLUnstructuredGridReader")
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
