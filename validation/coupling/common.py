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


def run(case, out, sets, restart=False, check=True):
    """valvefsi run CASE --out OUT -q --set ...; returns the exit code (exits on failure if check)."""
    cmd = [exe, "run", str(case), "--out", str(out), "-q"] + (["--restart"] if restart else [])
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
