#!/usr/bin/python3
"""Adaptive BDF2 steps on the TU/e case's first cycle (issue 20): for each tolerance, the
steps, the wall time and the error of theta(t) against a fixed-step reference (Δt = 0.6125 ms,
a quarter of the case's), beside fixed steps of 2.45 and 4.9 ms.

    /usr/bin/python3 validation/tue/tolerance_study.py [--out DIR] [--valvefsi BIN]

Every run is `valvefsi run cases/tue_validation.toml --set time.end=2.45` (with
time.adaptive = true, time.tolerance = TOL for the adaptive ones) into DIR/NAME; a run whose
summary.json says "completed" is not repeated. Writes DIR/tolerance_study.csv, .md and
tolerance_study.png (theta error against time). Runs one case at a time (two with --jobs 2):
timings are only comparable between runs made alike.
"""
import argparse, csv, json, os, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
TOLERANCES = [3e-3, 1e-3, 3e-4, 1e-4]
FIXED = [0.0049, 0.00245]
REFERENCE_DT = 0.0006125


def runs():
    out = [("reference_dt0.0006125", ["time.dt=0.0006125"])]
    out += [(f"fixed_dt{dt:g}", [f"time.dt={dt:g}"]) for dt in FIXED]
    out += [(f"adaptive_tol{tol:g}", ["time.adaptive=true", f"time.tolerance={tol:g}"]) for tol in TOLERANCES]
    return out


def run(exe, out, name, sets):
    folder = os.path.join(out, name)
    summary = os.path.join(folder, "summary.json")
    if os.path.exists(summary) and json.load(open(summary)).get("status") == "completed":
        return
    cmd = [exe, "run", os.path.join(REPO, "cases", "tue_validation.toml"), "--out", folder, "-q",
           "--set", "time.end=2.45"]
    for s in sets:
        cmd += ["--set", s]
    if os.path.exists(os.path.join(folder, "checkpoint.bin")):
        cmd.append("--restart")
    print(" ".join(cmd), flush=True)
    with open(folder + ".log", "w") as log:
        if subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT) != 0:
            sys.exit(f"tolerance_study: {name} failed, see {folder}.log")


def history(folder):
    rows = list(csv.reader(open(os.path.join(folder, "history.csv"))))
    head = rows[0]
    data = np.array([[float(v) if v not in ("", "nan") else np.nan for v in r] for r in rows[1:]])
    return data[:, head.index("time [s]")], data[:, head.index("theta [deg]")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(HERE, "out", "tolerance_study"))
    ap.add_argument("--valvefsi", default=os.path.join(REPO, "build", "apps", "valvefsi"))
    ap.add_argument("--jobs", type=int, default=1)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    with ThreadPoolExecutor(a.jobs) as pool:
        list(pool.map(lambda r: run(a.valvefsi, a.out, *r), runs()))
    tr, thr = history(os.path.join(a.out, runs()[0][0]))
    table = []
    for name, _ in runs():
        folder = os.path.join(a.out, name)
        s = json.load(open(os.path.join(folder, "summary.json")))
        t, th = history(folder)
        # The error at the run's own times and at the reference's (either may miss a peak).
        e = max(np.max(np.abs(th - np.interp(t, tr, thr))), np.max(np.abs(np.interp(tr, t, th) - thr)))
        table.append({"run": name, "steps": s["steps"], "error_rejections": s.get("error_rejections", 0),
                      "factorizations": s["factorizations"], "remeshes": s["remeshes"],
                      "wall_s": round(s["wall_seconds"], 1), "max_theta_error_deg": e,
                      "t_theta_max_s": s["t_theta_max"], "theta_min_deg": s["theta_min_deg"]})
    with open(os.path.join(a.out, "tolerance_study.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(table)
    with open(os.path.join(a.out, "tolerance_study.md"), "w") as f:
        f.write("| run | steps | taken again | factorizations | remeshes | wall [s] | max abs(θ − θ_ref) [deg] "
                "| t(θ_max) [s] |\n|---|---|---|---|---|---|---|---|\n")
        for r in table:
            f.write(f"| {r['run']} | {r['steps']} | {r['error_rejections']} | {r['factorizations']} | {r['remeshes']} "
                    f"| {r['wall_s']} | {r['max_theta_error_deg']:.4f} | {r['t_theta_max_s']:.6f} |\n")
        adaptive = [r for r in table if r["run"].startswith("adaptive")]
        if len(adaptive) >= 2:
            tol = np.log(TOLERANCES[: len(adaptive)])
            err = np.log([r["max_theta_error_deg"] for r in adaptive])
            f.write(f"\nθ(t) error ~ tol^{np.polyfit(tol, err, 1)[0]:.2f} over the tolerances "
                    f"(a local error per step bounded by tol gives tol^(2/3) for BDF2).\n")
    print(open(os.path.join(a.out, "tolerance_study.md")).read())
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4.5))
        for name, _ in runs()[1:]:
            t, th = history(os.path.join(a.out, name))
            ax.semilogy(t, np.abs(th - np.interp(t, tr, thr)) + 1e-8, lw=0.8, label=name)
        ax.set_xlabel("t [s]"), ax.set_ylabel("|θ − θ_ref| [deg]"), ax.legend(fontsize=8)
        ax.set_title("TU/e first cycle: adaptive BDF2 against fixed steps (ref. Δt = 0.6125 ms)")
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "tolerance_study.png"), dpi=120)
    except ImportError:
        print("tolerance_study: no matplotlib, no plot", file=sys.stderr)


if __name__ == "__main__":
    main()
