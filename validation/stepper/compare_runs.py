#!/usr/bin/python3
"""Two runs of one case side by side: where their histories part, and their summaries.

    /usr/bin/python3 validation/stepper/compare_runs.py OLD_DIR NEW_DIR [--names old,new]

OLD_DIR and NEW_DIR are `valvefsi run --out` folders (history.csv, summary.json). Prints, as
Markdown for validation/README.md:
  - the first step at which a state column of history.csv differs by more than 1e-9 relative
    (the Newton counts and residuals are not state: a different iteration path to the same
    solution is not a different run), with both rows' time and step size;
  - the run's cost and every figure both summaries have, side by side.
Written for issue 17, which changed step sequences (one step control, one impact rule) and
asks for the old and new figures side by side with the reason.
"""
import argparse
import csv
import json
import math
import pathlib
import sys

NOT_STATE = {"newton_iterations", "residual_norm"}
# wall_seconds is left out: the runs compared here shared two cores with other jobs, and timings
# belong in the benchmarks.
COST = ["steps", "step_cuts", "newton_iterations", "factorizations", "remeshes"]


def rows(folder):
    with open(folder / "history.csv") as f:
        return list(csv.DictReader(f))


def differs(a, b, tol=1e-9):
    try:
        u, v = float(a), float(b)
    except ValueError:
        return a != b
    if math.isnan(u) and math.isnan(v):
        return False
    return abs(u - v) > tol * max(1.0, abs(u), abs(v))


def first_parting(old, new):
    cols = [c for c in old[0] if c in new[0] and c not in NOT_STATE and c != "step"]
    for i, (x, y) in enumerate(zip(old, new)):
        for c in cols:
            if differs(x[c], y[c]):
                return i, c, x, y
    return None


def fmt(v):
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("old", type=pathlib.Path)
    p.add_argument("new", type=pathlib.Path)
    p.add_argument("--names", default="old,new")
    a = p.parse_args()
    names = a.names.split(",")
    for d in (a.old, a.new):
        for f in ("history.csv", "summary.json"):
            if not (d / f).is_file():
                sys.exit(f"compare_runs: {d / f}: no such file")
    old, new = rows(a.old), rows(a.new)
    part = first_parting(old, new)
    if part is None:
        print(f"The histories agree to 1e-9 over their {min(len(old), len(new))} common steps.")
    else:
        i, c, x, y = part
        print(f"The histories agree to 1e-9 up to step {i} and part at step {i + 1} "
              f"(column '{c}': {x[c]} against {y[c]}); "
              f"there {names[0]} took t = {x['time [s]']}, dt = {x['dt [s]']}, "
              f"{names[1]} t = {y['time [s]']}, dt = {y['dt [s]']}.")
    so = json.loads((a.old / "summary.json").read_text())
    sn = json.loads((a.new / "summary.json").read_text())
    print()
    print(f"| figure | {names[0]} | {names[1]} |")
    print("|---|---|---|")
    keys = [k for k in COST if k in so and k in sn]
    keys += [k for k in so if k in sn and k not in keys and isinstance(so[k], (int, float))
             and not isinstance(so[k], bool) and k not in ("dofs", "wall_seconds")]
    for k in keys:
        print(f"| {k} | {fmt(so[k])} | {fmt(sn[k])} |")


if __name__ == "__main__":
    main()
