"""Shared by the chapter VII coupling reports: running valvefsi and reading its CSV output."""
import csv
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

here = Path(__file__).resolve().parent
repo = here.parent.parent
exe = os.environ.get("VALVEFSI", str(repo / "build/apps/valvefsi"))
CH7_BLOOD = repo / "cases/aortic_rigid_ch7_blood.toml"


def parse_args(usage):
    """[OUT] [--set KEY=VALUE ...] -> (out, [KEY=VALUE, ...])."""
    args = sys.argv[1:]
    out = Path(args.pop(0)) if args and not args[0].startswith("--") else here / "out"
    extra = []
    while args:
        flag = args.pop(0)
        if flag != "--set" or not args:
            sys.exit("usage: " + usage)
        extra.append(args.pop(0))
    out.mkdir(parents=True, exist_ok=True)
    return out, extra


REUSE = "--reuse" in sys.argv  # report on the runs already in OUT instead of running them again
if REUSE:
    sys.argv.remove("--reuse")


def run(case, out, sets, restart=False, check=True, flags=()):
    """valvefsi run CASE --out OUT -q --set ...; returns (exit code, error) and exits on failure
    if check. With --reuse on the command line, a run whose summary.json exists is not repeated."""
    if REUSE and not restart and (Path(out) / "summary.json").exists():
        s = summary(out)
        return (0, "") if s.get("status") == "completed" else (3, s.get("error", ""))
    cmd = [exe, "run", str(case), "--out", str(out), "-q"] + (["--restart"] if restart else []) + list(flags)
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if check and r.returncode != 0:
        sys.exit(f"{out.name}: valvefsi failed: {r.stderr.strip()}")
    return r.returncode, r.stderr.strip()


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def summary(out):
    return json.loads((Path(out) / "summary.json").read_text())


def copy_run(src, dst):
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(src, dst)
