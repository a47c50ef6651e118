#!/usr/bin/env python3
"""A 4-run study (the TU/e case, coarse, over its first 0.12 s; four time steps) by the built-in
driver and by the Snakemake workflow `valvefsi study --snakefile` writes, run with
`snakemake -j 2` (Debian's snakemake): the two study.csv and curve_orders.csv must be the same
to the last character, and the workflow must have drawn the study's figures. Prints the wall
time of both.

usage: /usr/bin/python3 tests/study/check_snakemake.py VALVEFSI SOURCE_DIR WORK_DIR
"""
import pathlib
import shutil
import subprocess
import sys
import time

STUDY = """[study]
case = "{source}/cases/tue_validation.toml"
outputs = ["theta_max_deg", "pressure_difference_max"]
set = ["mesh.size_scale=3", "time.end=0.12", "output.fields_every=0"]
curve = "theta [deg]"
jobs = 2
[[family]]
name = "bdf2"
parameter = "time.dt"
values = [0.0025, 0.005, 0.01, 0.02]
"""


def timed(cmd, cwd):
    start = time.monotonic()
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    return r, time.monotonic() - start


def main():
    valvefsi, source, work = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    study = work / "study.toml"
    study.write_text(STUDY.format(source=source))
    failures = []

    builtin, t_builtin = timed([str(valvefsi), "study", str(study), "--out", str(work / "builtin"), "--jobs", "2", "-q"], work)
    if builtin.returncode != 0:
        failures.append(f"built-in driver exited {builtin.returncode}: {builtin.stderr.strip()[-300:]}")

    emit = subprocess.run([str(valvefsi), "study", str(study), "--out", str(work / "snakemake"), "--snakefile",
                           str(work / "workflow")], capture_output=True, text=True)
    if emit.returncode != 0 or "4 runs" not in emit.stdout:
        failures.append(f"--snakefile exited {emit.returncode}: {emit.stdout.strip()} {emit.stderr.strip()}")
    if (work / "snakemake" / "runs").exists():
        failures.append("--snakefile ran something: snakemake/runs exists before snakemake")
    snake, t_snake = timed(["snakemake", "-j", "2", "-s", str(work / "workflow" / "Snakefile"), "-d",
                            str(work / "workflow")], work)
    if snake.returncode != 0:
        failures.append(f"snakemake -j 2 exited {snake.returncode}: {snake.stderr.strip()[-600:]}")
    jobs = sum(1 for line in snake.stderr.splitlines() if line.startswith("rule run_"))

    for table in ("study.csv", "curve_orders.csv"):
        a, b = work / "builtin" / table, work / "snakemake" / table
        if not a.exists() or not b.exists():
            failures.append(f"{table}: built-in {'present' if a.exists() else 'missing'}, snakemake "
                            f"{'present' if b.exists() else 'missing'}")
        elif a.read_text() != b.read_text():
            failures.append(f"{table} differs:\n{a.read_text()}\n---\n{b.read_text()}")
    for png in ("study_theta_max_deg.png", "study_curves_bdf2.png"):
        if not (work / "snakemake" / "figures" / png).exists():
            failures.append(f"the workflow drew no figures/{png}")
    if jobs != 4:
        failures.append(f"snakemake ran {jobs} run jobs, expected 4")

    print(f"snakemake: 4-run study: built-in driver {t_builtin:.1f} s, snakemake -j 2 {t_snake:.1f} s "
          f"({jobs} run jobs and the table); study.csv and curve_orders.csv "
          f"{'the same' if not any('differs' in f for f in failures) else 'DIFFER'}")
    if (work / "snakemake" / "study.csv").exists():
        print((work / "snakemake" / "study.csv").read_text().strip())
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
