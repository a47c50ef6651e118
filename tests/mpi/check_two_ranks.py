#!/usr/bin/python3
"""`mpirun -n 2 valvefsi-mpi run` against one process, on 3D cases and a 2D case.

Each case runs twice with PETSc's MUMPS (linear_solver.type = "petsc"): in one process, and
under `mpirun -n 2`, where each rank assembles its block of the tetrahedra (the 2D problem:
all of its cells) and MUMPS factorizes the distributed rows. Every number of history.csv must
agree to 1e-8 (relative, or absolute below 1e-12), the Newton iterations exactly, and the
output be written once (one history.csv, one summary.json, the same files as one process).

A 2-rank run stopped half-way and continued with --restart (every rank reading rank 0's
checkpoint) must write the uninterrupted 2-rank run's history.csv (RESTART_TOL).

With VALVEFSI (the one-process program, linked to Ipopt) also: under mpirun it refuses to run,
with one line naming valvefsi-mpi, rather than have every rank write the same folder.

usage: /usr/bin/python3 tests/mpi/check_two_ranks.py VALVEFSI_MPI SOURCE_DIR SCRATCH [VALVEFSI]
"""
import csv
import os
import pathlib
import shutil
import subprocess
import sys
import time

TOL = 1e-8
# A restart repeats the run to the digits history.csv writes but Newton's last residual norm,
# which two uninterrupted 2-rank runs also write differently (the ranks' sums arrive in any order).
RESTART_TOL = 1e-11


def run(cmd, env):
    t0 = time.monotonic()
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"FAILED (exit {r.returncode}): {' '.join(cmd)}\n{r.stdout}\n{r.stderr}")
    return time.monotonic() - t0, r


def history(folder):
    with open(folder / "history.csv") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in row] for row in rows[1:]]


def compare(name, serial, parallel, same_files=True):
    head_a, a = history(serial)
    head_b, b = history(parallel)
    assert head_a == head_b, f"{name}: columns differ"
    assert len(a) == len(b) and a, f"{name}: {len(a)} rows in one process, {len(b)} with 2 ranks"
    worst, where = 0.0, ""
    for k, (ra, rb) in enumerate(zip(a, b)):
        for col, x, y in zip(head_a, ra, rb):
            if col == "residual_norm" or (x != x and y != y):  # Newton's last norm; NaN columns
                continue
            if col == "newton_iterations":
                assert x == y, f"{name}: step {k + 1}: {x:g} Newton iterations in one process, {y:g} with 2 ranks"
                continue
            d = abs(x - y) / max(abs(x), abs(y)) if max(abs(x), abs(y)) > 1e-12 else 0.0
            if d > worst:
                worst, where = d, f"{col} at step {k + 1}"
    files_a = sorted(p.name for p in serial.iterdir() if not p.name.startswith("."))
    files_b = sorted(p.name for p in parallel.iterdir() if not p.name.startswith("."))
    assert files_a == files_b or not same_files, f"{name}: files {files_a} in one process, {files_b} with 2 ranks"
    return len(a), worst, where


def restart_repeats_the_run(exe, src, scratch, env):
    """True when the restarted 2-rank run differs from the uninterrupted one."""
    case = src / "tests/bad_meshes/box_channel_3d.toml"
    sets = ["linear_solver.type=petsc", "time.scheme=bdf2", "time.dt=0.05", "boundary.inlet.time_function=sine",
            "boundary.inlet.time_scale=0.4"]
    args = [str(case), "-q"] + [a for s in sets for a in ("--set", s)]
    mpirun = ["mpirun", "--oversubscribe", "-n", "2", exe, "run"]
    straight, split = scratch / "restart_straight", scratch / "restart_split"
    run(mpirun + args + ["--set", "time.end=0.3", "--out", str(straight)], env)
    run(mpirun + args + ["--set", "time.end=0.15", "--out", str(split)], env)
    run(mpirun + args + ["--set", "time.end=0.3", "--out", str(split), "--restart"], env)
    # (the stopped run's last fields, fields_000003.vtu, stay in the folder and in fields.pvd)
    steps, worst, where = compare("restart", straight, split, same_files=False)
    p = history(straight)[0].index("pressure_0 [Pa]")
    print(f"[ measured ] mpirun -n 2, box channel stopped at t = 0.15 s and restarted to 0.3 s: {steps} steps, "
          f"p0 at 0.3 s {history(split)[1][-1][p]:.12g} Pa, max relative difference to the uninterrupted 2-rank run "
          f"{worst:.2e} ({where or 'none'})")
    return steps != 6 or worst > RESTART_TOL


def main():
    exe, src, scratch = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    shutil.rmtree(scratch, ignore_errors=True)
    scratch.mkdir(parents=True)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cases = {
        "box channel 3D, 6 BDF2 steps": (src / "tests/bad_meshes/box_channel_3d.toml",
                                          ["time.scheme=bdf2", "time.dt=0.05", "time.end=0.3",
                                           "boundary.inlet.time_function=sine", "boundary.inlet.time_scale=0.4"]),
        "box channel 3D, pressure-driven": (src / "tests/bad_meshes/box_pressure_3d.toml", []),
        "cylinder 2D-1, coarse": (src / "cases/cylinder_2d1.toml",
                                  ["mesh.channel_cylinder.h_far=0.06", "mesh.channel_cylinder.h_cylinder=0.01",
                                   "mesh.channel_cylinder.h_wake=0.04"]),
    }
    failed = False
    for name, (case, sets) in cases.items():
        args = ["run", str(case), "-q", "--set", "linear_solver.type=petsc"]
        for s in sets:
            args += ["--set", s]
        one, two = scratch / (case.stem + "_1"), scratch / (case.stem + "_2")
        t1, _ = run([exe] + args + ["--out", str(one)], env)
        t2, _ = run(["mpirun", "--oversubscribe", "-n", "2", exe] + args + ["--out", str(two)], env)
        steps, worst, where = compare(name, one, two)
        print(f"[ measured ] {name}: {steps} steps, max relative difference {worst:.2e} ({where or 'none'}); "
              f"wall {t1:.1f} s in one process, {t2:.1f} s with 2 ranks")
        if worst > TOL:
            print(f"FAILED: {name}: {worst:.2e} > {TOL:g}")
            failed = True
    failed = restart_repeats_the_run(exe, src, scratch, env) or failed
    if len(sys.argv) > 4:
        case = src / "tests/bad_meshes/box_channel_3d.toml"
        r = subprocess.run(["mpirun", "--oversubscribe", "-n", "2", sys.argv[4], "run", str(case), "--out",
                            str(scratch / "one_process_program")], env=env, capture_output=True, text=True)
        said = "valvefsi: error: valvefsi runs in one process; under mpirun run valvefsi-mpi" in r.stderr
        print(f"[ measured ] mpirun -n 2 valvefsi: exit {r.returncode}, "
              f"{'names valvefsi-mpi' if said else 'no such line: ' + r.stderr[-500:]}")
        failed = failed or r.returncode == 0 or not said or (scratch / "one_process_program").exists()
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
