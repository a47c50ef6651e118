#!/usr/bin/env python3
"""The standard figures of the two short runs tests/vtk/check_output.py leaves in WORK_DIR: the
valve run drew its own at its end ([output] figures = true), the cylinder's are drawn here by
`valvefsi report`. Each kind must give exactly its figures, listed in figures/README.md, each a
PNG that matplotlib reads back, of a plot's size and not blank.

usage: /usr/bin/python3 tests/report/check_figures.py VALVEFSI WORK_DIR
"""
import pathlib
import subprocess
import sys

import matplotlib.image as mpimg
import numpy as np

EXPECTED = {
    # a TU/e run of 0.3 s: shorter than its 2.45 s cycle, so no cycles.png
    "valve": ["angle.png", "flow.png", "contact.png", "wss.png"],
    "cylinder": ["forces.png"],
}


def main():
    valvefsi, work = (pathlib.Path(a).resolve() for a in sys.argv[1:3])
    failures = []
    report = subprocess.run([str(valvefsi), "report", str(work / "cylinder")], capture_output=True, text=True)
    if report.returncode != 0:
        failures.append(f"valvefsi report {work / 'cylinder'} exited {report.returncode}: {report.stderr.strip()}")
    missing = subprocess.run([str(valvefsi), "report", str(work / "no_such_run")], capture_output=True, text=True)
    if missing.returncode != 2 or "neither history.csv" not in missing.stderr:
        failures.append(f"valvefsi report on a folder without a run: exit {missing.returncode}, '{missing.stderr.strip()}'")
    for kind, names in EXPECTED.items():
        figures = work / kind / "figures"
        index = (figures / "README.md").read_text() if (figures / "README.md").exists() else ""
        listed = sorted(line.split("`")[1] for line in index.splitlines() if line.startswith("- `"))
        if listed != sorted(names):
            failures.append(f"{kind}: figures/README.md lists {listed}, expected {sorted(names)}")
        for name in names:
            path = figures / name
            if not path.exists():
                failures.append(f"{kind}: {name} is missing")
                continue
            image = mpimg.imread(path)
            height, width = image.shape[:2]
            if width < 600 or height < 300 or float(np.std(image[..., :3])) < 0.05:
                failures.append(f"{kind}: {name} is {width} x {height} px, pixel spread {np.std(image[..., :3]):.3f}")
        print(f"report: {kind}: {len(listed)} figures listed, {sum((figures / n).exists() for n in names)} of "
              f"{len(names)} expected present")
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
