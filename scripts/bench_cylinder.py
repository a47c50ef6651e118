#!/usr/bin/python3
"""Schäfer–Turek cylinder benchmark of valvefsi against the FEniCSx peer (peers.md).

Called by scripts/bench_cylinder.sh (which prints the BLAS set-up first); see its header.
2D-3: BDF2, dt = 0.01, on the peer meshes cyl_h0.029 / h0.018 / h0.0128 (about 20k, 50k,
100k unknowns), full Newton (reuse_factorization = false, like the peer) and reuse (true),
the whole interval by default, with the peer (../shared/peers/dolfinx_cylinder.py, which needs
Debian's python3-dolfinx) running beside it in the same run, one core each.
2D-1: steady, full Newton, on the four peer meshes (peer figures from peers.md).
Each run: under /usr/bin/time -v (peak memory, whole-process wall time).
"""
import argparse
import json
import math
import os
import re
import statistics
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
CASE_2D3 = REPO / "validation/schaefer_turek/cylinder_2d3_peer_mesh.toml"
CASE_2D1 = REPO / "validation/schaefer_turek/cylinder_2d1_peer_mesh.toml"
MESHES = REPO.parent / "shared/data/peer-meshes"  # shared/ sits beside the checkout
DT = 0.01

# Peer figures, /work/shared/data/peers.md (FEniCSx 0.5.2, MUMPS + OpenBLAS, one core).
PEER_2D1 = {  # dofs: (Newton loop [s], whole process [s], peak MiB, cD err, cL err, dp err)
    19589: (0.50, 1.65, 199, 1.9e-3, 1.3e-2, 7.4e-4),
    49528: (1.37, 2.62, 286, 7.7e-4, 5.5e-3, 1.1e-3),
    97128: (2.95, 4.36, 442, 3.9e-4, 2.0e-3, 2.7e-4),
    194530: (7.39, 9.65, 772, 1.9e-4, 1.1e-3, 1.7e-4),
}
REF_2D3 = {"cd": 2.950921575, "cl": 0.47795, "dp": -0.1116}  # John 2004, as the peer
PEER = REPO.parent / "shared/peers/dolfinx_cylinder.py"
REF_2D1 = {"drag_coefficient": 5.57953523384, "lift_coefficient": 0.010618948146,
           "pressure_difference": 0.11752016697}


def time_v(stderr):
    """Peak memory [MiB], wall [s] and CPU [s] from /usr/bin/time -v."""
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", stderr).group(1))
    el = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", stderr).group(1)
    sec = 0.0
    for part in el.split(":"):
        sec = 60 * sec + float(part)
    usr = float(re.search(r"User time \(seconds\): ([\d.]+)", stderr).group(1))
    sys_ = float(re.search(r"System time \(seconds\): ([\d.]+)", stderr).group(1))
    return rss / 1024, sec, usr + sys_


def with_time_v(summary_json, time_text):
    """A run's summary with peak memory, wall and CPU from its /usr/bin/time -v output."""
    s = json.loads(summary_json.read_text())
    s["peak_mib"], s["process_seconds"], s["cpu_seconds"] = time_v(time_text)
    return s


REPORT_ONLY = False  # --report-only: the tables of the run folders already in OUT, nothing run


def timed_run(exe, case, out, sets, threads=1):
    if not REPORT_ONLY:
        cmd = ["/usr/bin/time", "-v", str(exe), "run", str(case), "-o", str(out), "-q", "--threads", str(threads)]
        for x in sets:
            cmd += ["--set", x]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            sys.stderr.write(p.stdout + p.stderr)
            raise SystemExit(f"bench: run failed: {' '.join(cmd)}")
        (out / "time.txt").write_text(p.stderr)
    return with_time_v(out / "summary.json", (out / "time.txt").read_text())


def table(head, rows):
    w = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(head)]
    line = lambda r: "| " + " | ".join(c.rjust(w[i]) for i, c in enumerate(r)) + " |"
    return "\n".join([line(head), "|" + "|".join("-" * (x + 2) for x in w) + "|"] + [line(r) for r in rows])


def start_peer(py, out, h, steps):
    """The FEniCSx peer on one core, started in the background (the same run as ours)."""
    out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    cmd = ["/usr/bin/time", "-v", py, str(PEER), "--case", "2d3", "--h", h, "--dt", str(DT),
           "--tend", f"{steps * DT:.10g}", "--json", str(out / "peer.json"), "--csv", str(out / "peer.csv")]
    return subprocess.Popen(cmd, stdout=open(out / "peer.log", "w"), stderr=subprocess.PIPE, text=True, env=env), cmd


def peer_result(proc, cmd, out):
    """Waits for the peer started by start_peer (proc None: reads the folder, --report-only)."""
    if proc:
        _, err = proc.communicate()
        (out / "peer_time.txt").write_text(err)
        if proc.returncode != 0:
            sys.stderr.write(err[-3000:])
            raise SystemExit(f"bench: peer failed: {' '.join(cmd)}")
    return with_time_v(out / "peer.json", (out / "peer_time.txt").read_text())


def rel_err(x, ref):
    return abs(x - ref) / abs(ref)


def ours_row(s, h, mode, peer):
    n = s["steps"]
    loop = s["wall_seconds"] / n
    nfact = max(1, s["factorizations"])
    return [f"{s['dofs']}", f"cyl_h{h}", f"ValveFSI {mode}", f"{n}", f"{s['newton_iterations'] / n:.2f}",
            f"{s['factorizations']}", f"{loop:.3f}", f"{s['factorization_seconds'] / nfact:.3f}",
            f"{s['solve_seconds'] / max(1, s['newton_iterations']) * 1e3:.1f}",
            f"{s['assembly_seconds'] / n:.3f}", f"{s['peak_mib']:.0f}",
            f"{rel_err(s['drag_coefficient_max'], REF_2D3['cd']):.1e}",
            f"{rel_err(s['lift_coefficient_max'], REF_2D3['cl']):.1e}",
            f"{rel_err(s['pressure_difference_final'], REF_2D3['dp']):.1e}",
            f"{peer['t_per_step'] / loop:.2f}" if peer else "—"], loop


def peer_row(p, h):
    n = p["steps_run"]
    return [f"{p['dofs']}", f"cyl_h{h}", "FEniCSx (MUMPS)", f"{n}", f"{p['its_mean']:.2f}", f"{p['its_total']}",
            f"{p['t_per_step']:.3f}", f"{p['t_lu_factor'] / max(1, p['its_total']):.3f}",
            f"{p['t_lu_solve'] / max(1, p['its_total']) * 1e3:.1f}",
            f"{(p['t_asm_J'] + p['t_asm_F']) / n:.3f}", f"{p['peak_mib']:.0f}",
            f"{p.get('err_cd', float('nan')):.1e}", f"{p.get('err_cl', float('nan')):.1e}",
            f"{p.get('err_dp', float('nan')):.1e}", "1"]


def fitted_exponent(points):
    """Least-squares slope of log(time per step) against log(unknowns)."""
    if len(points) < 2:
        return float("nan")
    x = [math.log(d) for d, _ in points]
    y = [math.log(t) for _, t in points]
    mx, my = sum(x) / len(x), sum(y) / len(y)
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)


def bench_2d3(exe, py, outroot, steps, meshes, with_peer):
    """Per mesh: the peer on one core while ValveFSI (one thread) runs full Newton, then reuse, on the other."""
    rows, per_step = [], {"ValveFSI full Newton": [], "ValveFSI reuse": [], "FEniCSx (MUMPS)": []}
    for h in meshes:
        peer_out = outroot / f"2d3_h{h}_peer"
        proc, cmd = start_peer(py, peer_out, h, steps) if with_peer and not REPORT_ONLY else (None, None)
        ours = []
        for mode, reuse in (("full Newton", "false"), ("reuse", "true")):
            out = outroot / f"2d3_h{h}_{'full' if reuse == 'false' else 'reuse'}"
            print(f"  2D-3 cyl_h{h} {mode}: {steps} steps{' (peer beside it)' if proc else ''} ...", flush=True)
            ours.append((mode, timed_run(exe, CASE_2D3, out, [
                f"mesh.file={MESHES}/cyl_h{h}.msh", f"time.dt={DT}", f"time.end={steps * DT:.10g}",
                f"newton.reuse_factorization={reuse}"])))
        peer = None
        if with_peer:
            if proc:
                print(f"  2D-3 cyl_h{h}: waiting for the peer ...", flush=True)
            peer = peer_result(proc, cmd, peer_out)
            rows.append(peer_row(peer, h))
            per_step["FEniCSx (MUMPS)"].append((peer["dofs"], peer["t_per_step"]))
        for mode, s in ours:
            row, loop = ours_row(s, h, mode, peer)
            rows.append(row)
            per_step[f"ValveFSI {mode}"].append((s["dofs"], loop))
    head = ["unknowns", "mesh", "solver", "steps", "Newton its/step", "factorizations", "s/step",
            "s/factorization", "ms/solve", "assembly s/step", "peak [MiB]", "c_D,max err", "c_L,max err",
            "Δp(end) err", "peer s/step ÷ ours"]
    fits = [f"- time per step ∝ unknowns^p: " + ", ".join(
        f"{k} p = {fitted_exponent(v):.2f}" for k, v in per_step.items() if len(v) >= 2)]
    return table(head, rows) + "\n\n" + "\n".join(fits)


def bench_2d1(exe, outroot, repeat, meshes):
    rows = []
    for h in meshes:
        runs = []
        for r in range(repeat):
            print(f"  2D-1 cyl_h{h} run {r + 1}/{repeat} ...", flush=True)
            runs.append(timed_run(exe, CASE_2D1, outroot / f"2d1_h{h}", [f"mesh.file={MESHES}/cyl_h{h}.msh"]))
        loop = lambda s: s["assembly_seconds"] + s["factorization_seconds"] + s["solve_seconds"]
        s = sorted(runs, key=loop)[len(runs) // 2]  # median by Newton-loop time
        errs = [abs(s[k] - v) / abs(v) for k, v in REF_2D1.items()]
        peer = PEER_2D1.get(s["dofs"])
        rows.append([
            f"{s['dofs']}", f"cyl_h{h}", f"{s['newton_iterations']}",
            f"{loop(s):.2f}", f"{statistics.median(x['process_seconds'] for x in runs):.2f}",
            f"{statistics.median(x['cpu_seconds'] for x in runs):.2f}",
            f"{statistics.median(x['peak_mib'] for x in runs):.0f}",
            *(f"{e:.1e}" for e in errs),
            *( [f"{peer[0]:.2f}", f"{peer[1]:.2f}", f"{peer[2]}", f"{peer[3]:.1e}", f"{peer[4]:.1e}", f"{peer[5]:.1e}",
                f"{peer[0] / loop(s):.2f}"] if peer else ["—"] * 7),
        ])
    head = ["unknowns", "mesh", "Newton its", "Newton loop [s]", "process [s]", "process CPU [s]", "peak [MiB]",
            "c_D err", "c_L err", "Δp err", "peer loop [s]", "peer process [s]", "peer peak [MiB]",
            "peer c_D err", "peer c_L err", "peer Δp err", "loop speed-up vs peer"]
    return table(head, rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=800)
    ap.add_argument("--out", type=Path, default=Path("/tmp/bench_cylinder"))
    ap.add_argument("--exe", type=Path, default=REPO / "build/apps/valvefsi")
    ap.add_argument("--repeat", type=int, default=1, help="2D-1 runs per mesh (median; the peer used 3)")
    ap.add_argument("--meshes-2d3", default="0.029,0.018,0.0128")
    ap.add_argument("--meshes-2d1", default="0.029,0.018,0.0128,0.009")
    ap.add_argument("--skip-2d1", action="store_true")
    ap.add_argument("--skip-2d3", action="store_true")
    ap.add_argument("--no-peer", action="store_true", help="2D-3 without the FEniCSx peer beside it")
    ap.add_argument("--report-only", action="store_true", help="tables of the run folders already in --out")
    ap.add_argument("--py", default="/usr/bin/python3", help="the python that has dolfinx (the peer)")
    a = ap.parse_args()
    global REPORT_ONLY
    REPORT_ONLY = a.report_only
    a.out.mkdir(parents=True, exist_ok=True)
    out = []
    if not a.skip_2d3:
        t = bench_2d3(a.exe, a.py, a.out, a.steps, a.meshes_2d3.split(","), not a.no_peer)
        out += [f"2D-3, BDF2, dt = {DT}, {a.steps} steps (t = 0 .. {a.steps * DT:g} s), both solvers in this run, "
                "one core each: per mesh, the FEniCSx peer (full Newton, MUMPS) on one core while ValveFSI "
                "(--threads 1) runs full Newton and then reuse on the other. s/step = the time loop's wall "
                "over its steps (ours: summary.json wall_seconds; the peer: its t_loop). Errors: c_D,max, "
                "c_L,max and Δp(t_end) against John (2004), as the peer computes them.", "", t, ""]
    if not a.skip_2d1:
        t = bench_2d1(a.exe, a.out, a.repeat, a.meshes_2d1.split(","))
        out += [f"2D-1, steady, full Newton (median of {a.repeat}); Newton loop = assembly + factorization + "
                "solve seconds from summary.json; process = /usr/bin/time wall. Peer: median of 3.", "", t, ""]
    print()
    print("\n".join(out))
    (a.out / "bench.md").write_text("\n".join(out) + "\n")
    print(f"(also in {a.out / 'bench.md'}; run folders in {a.out})")


if __name__ == "__main__":
    main()
