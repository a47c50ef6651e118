#!/usr/bin/python3
"""Is the bileaflet valve periodic, and which of its haemodynamic indices are mesh-converged?
(issue 19). The straight conduit (cases/bileaflet_2d_straight.toml) is run for CYCLES cardiac
cycles on two meshes (mesh.size_scale = each of SCALES, both runs at once, one core each):

    /usr/bin/python3 validation/bileaflet/periodicity.py [OUT] [--report-only] [--cycles M,N] [--scales A,B]

(default OUT validation/bileaflet/out_periodic, scales 1.5 and 2.25 for 3 and 5 cycles: the finer
mesh's cycle costs about 36 min on one shared core, so the cycles after the third are run on
the coarser one; a stopped run is continued from its checkpoint, a completed one kept). Writes OUT/periodicity.md, the per-cycle
table OUT/periodicity.csv and OUT/indices_per_cycle.png.

From each run:
  cycle difference   max over cycle c of |phi(t) - phi(t - T)| per leaflet (phi the angle from the
                     valve plane, phi(t - T) interpolated linearly), from cycle 2 on;
  per-cycle indices  OUT/RUN/indices_cycles.csv (the summary.json indices of every full cycle);
  spread             max - min of an index over the cycles from FROM (3: cycle 1 starts from rest,
                     cycle 2 still carries that start), and its mean there.
Between the meshes (ratio r = coarse/fine size scale): the change of the mean, and the
two-mesh GCI of the fine mesh's mean, F_s |mean_f - mean_c| / |mean_f| / (r^p - 1) with Roache's
F_s = 3 for two meshes and the formal order p = 2 assumed (two meshes cannot measure it). An
index is called mesh-converged when the change of the mean between the meshes is below the
cycle-to-cycle spread (of the run with more cycles from FROM) and its GCI below 5 %; otherwise
the verdict says which part fails.
"""
import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

here = Path(__file__).resolve().parent
repo = here.parent.parent
exe = os.environ.get("VALVEFSI", str(repo / "build/apps/valvefsi"))
CASE = repo / "cases/bileaflet_2d_straight.toml"
PERIOD = 1.0  # the case's inlet period [s]
FROM = 3      # the first cycle of the spread
INDICES = ["eoa_continuity_cm2", "eoa_gorlin_cm2", "dp_mean_forward_mmHg", "dp_max_mmHg", "doppler_max_mmHg",
           "doppler_mean_forward_mmHg", "vti_cm", "stroke_volume_ml", "closing_volume_ml", "leakage_volume_ml",
           "regurgitation_percent", "end_forward_flow_in_cycle_s", "closure_in_cycle_s"]


def options(argv):
    args = list(argv)
    opt = {"report_only": "--report-only" in args, "cycles": [3, 5], "scales": ["1.5", "2.25"]}
    args = [a for a in args if a != "--report-only"]
    for key in ("--cycles", "--scales"):
        if key in args:
            i = args.index(key)
            opt[key[2:]] = [int(c) for c in args[i + 1].split(",")] if key == "--cycles" else args[i + 1].split(",")
            del args[i : i + 2]
    opt["out"] = Path(args[0]) if args else here / "out_periodic"
    return opt


def run_dir(out, scale):
    return out / f"scale_{scale}"


def run_all(opt):
    procs = []
    for s, cycles in zip(opt["scales"], opt["cycles"]):
        d = run_dir(opt["out"], s)
        summary = d / "summary.json"
        if summary.exists() and json.load(open(summary)).get("status") == "completed":
            continue
        cmd = [exe, "run", str(CASE), "--out", str(d), "--quiet", "--threads", "1", "--set", f"mesh.size_scale={s}",
               "--set", f"time.end={cycles}.0"]
        if (d / "checkpoint.bin").exists():
            cmd.append("--restart")
        procs.append((s, subprocess.Popen(cmd)))
    for s, p in procs:
        if p.wait() != 0:
            print(f"periodicity.py: the run at scale {s} failed (see {run_dir(opt['out'], s)}/summary.json)",
                  file=sys.stderr)


def cycle_differences(d):
    """max |phi(t) - phi(t - T)| over each cycle from the second, per leaflet [deg]."""
    rows = list(csv.DictReader(open(d / "history.csv")))
    t = np.array([float(r["time [s]"]) for r in rows])
    phi = [np.array([float(r["q0 [deg]"]) for r in rows]), 180.0 - np.array([float(r["q1 [deg]"]) for r in rows])]
    out = []
    cycles = int(np.floor(t[-1] / PERIOD + 1e-9))
    for c in range(2, cycles + 1):
        inside = (t >= (c - 1) * PERIOD - 1e-9) & (t <= c * PERIOD + 1e-9)
        row = [float(np.max(np.abs(p[inside] - np.interp(t[inside] - PERIOD, t, p)))) for p in phi]
        out.append((c, row))
    return out


def per_cycle(d):
    return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(d / "indices_cycles.csv"))]


def spread(rows, key):
    v = np.array([r[key] for r in rows if r["cycle"] >= FROM])
    v = v[np.isfinite(v)]
    if not len(v):
        return np.nan, np.nan, 0
    return float(v.mean()), float(v.max() - v.min()) if len(v) > 1 else np.nan, len(v)  # no spread of one cycle


def fmt(x):
    return "—" if not np.isfinite(x) else f"{x:.3g}"


def verdict(mean_f, mean_c, cycle_spread, r):
    change = abs(mean_f - mean_c)
    gci = 3.0 * change / abs(mean_f) / (r**2 - 1) if mean_f else np.nan
    if change < cycle_spread and gci < 0.05:
        return gci, "mesh-converged (change below the cycle spread, GCI < 5 %)"
    if change < cycle_spread:
        return gci, "change below the cycle spread, GCI >= 5 %: the cycles, not the mesh, set the uncertainty"
    if gci < 0.05:
        return gci, "GCI < 5 %, but the mesh change exceeds the cycle spread"
    return gci, "not converged: mesh change above the cycle spread, GCI >= 5 %"


def main():
    opt = options(sys.argv[1:])
    if not opt["report_only"]:
        run_all(opt)
    scales = sorted(opt["scales"], key=float)  # fine first
    runs = {s: run_dir(opt["out"], s) for s in scales if (run_dir(opt["out"], s) / "indices_cycles.csv").exists()}
    lines = ["# Bileaflet straight conduit: periodicity and mesh convergence of the indices", "",
             f"Runs: `valvefsi run {CASE.relative_to(repo)} --set mesh.size_scale=S --set time.end=C --threads 1` "
             "for (S, C) = " + ", ".join(f"({s}, {c}.0)" for s, c in zip(opt["scales"], opt["cycles"])) +
             " (written by `validation/bileaflet/periodicity.py`).", ""]
    table = []
    for s, d in runs.items():
        summary = json.load(open(d / "summary.json")) if (d / "summary.json").exists() else {}
        diffs = cycle_differences(d)
        lines += [f"## mesh.size_scale = {s}", "",
                  f"status {summary.get('status', '?')}, {summary.get('steps', '?')} steps, "
                  f"{summary.get('remeshes', '?')} remeshes, {summary.get('wall_seconds', float('nan')):.0f} s wall", "",
                  "| cycle | cycle difference upper / lower leaflet [deg] |", "|---|---|"]
        lines += [f"| {c} | {a:.3f} / {b:.3f} |" for c, (a, b) in diffs]
        rows = per_cycle(d)
        lines += ["", "| index | " + " | ".join(f"cycle {int(r['cycle'])}" for r in rows) +
                  f" | mean (cycles ≥ {FROM}) | spread |", "|---" * (len(rows) + 3) + "|"]
        for key in INDICES:
            m, sp, _ = spread(rows, key)
            lines.append(f"| {key} | " + " | ".join(f"{r[key]:.4g}" for r in rows) + f" | {m:.4g} | {fmt(sp)} |")
            for r in rows:
                table.append({"scale": s, "cycle": int(r["cycle"]), "index": key, "value": r[key]})
        lines.append("")
    if len(runs) == 2:
        (fs, fd), (cs, cd) = list(runs.items())
        r = float(cs) / float(fs)
        rf, rc = per_cycle(fd), per_cycle(cd)
        lines += [f"## Two meshes (size scales {fs} and {cs}, r = {r:.3g})", "",
                  f"Means and spreads over the cycles from {FROM}; GCI with F_s = 3 and p = 2 assumed; the verdict "
                  "takes the spread of the run with more cycles.", "",
                  f"| index | mean {fs} | spread {fs} | mean {cs} | spread {cs} | mesh change | GCI | verdict |",
                  "|---|---|---|---|---|---|---|---|"]
        for key in INDICES:
            mf, sf, nf = spread(rf, key)
            mc, sc, nc = spread(rc, key)
            if not (nf and nc):
                lines.append(f"| {key} | | | | | | | (cycles from {FROM} missing) |")
                continue
            gci, v = verdict(mf, mc, sf if nf >= nc else sc, r)
            lines.append(f"| {key} | {mf:.4g} | {fmt(sf)} | {mc:.4g} | {fmt(sc)} | {abs(mf - mc):.3g} | "
                         f"{100 * gci:.3g} % | {v} |")
    out = opt["out"]
    open(out / "periodicity.md", "w").write("\n".join(lines) + "\n")
    with open(out / "periodicity.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["scale", "cycle", "index", "value"])
        w.writeheader()
        w.writerows(table)
    plot(runs, out)
    print("\n".join(lines))


def plot(runs, out):
    keys = ["dp_mean_forward_mmHg", "eoa_gorlin_cm2", "stroke_volume_ml", "closing_volume_ml", "leakage_volume_ml",
            "regurgitation_percent"]
    fig, axes = plt.subplots(2, 3, figsize=(12, 6))
    for ax, key in zip(axes.flat, keys):
        for s, d in runs.items():
            rows = per_cycle(d)
            ax.plot([r["cycle"] for r in rows], [r[key] for r in rows], "o-", label=f"size_scale {s}")
        ax.set_title(key, fontsize=9)
        ax.set_xlabel("cycle")
    if runs:
        axes.flat[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "indices_per_cycle.png", dpi=120)


if __name__ == "__main__":
    main()
