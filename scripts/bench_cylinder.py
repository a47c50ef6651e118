#!/usr/bin/python3
"""Schäfer–Turek cylinder benchmark of valvefsi against the FEniCSx peer (peers.md).

Called by scripts/bench_cylinder.sh (which prints the BLAS set-up first); see its header.
2D-3: BDF2, dt = 0.01, on the peer meshes cyl_h0.029 / h0.018 / h0.0128 (about 20k, 50k,
100k unknowns), full Newton (reuse_factorization = false, like the peer) and reuse (true).
2D-1: steady, full Newton, on the four peer meshes.
Each run: valvefsi under /usr/bin/time -v (peak memory, whole-process wall time).
"""
import argparse
import json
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
PEER_2D3 = {  # dofs: (Newton its/step, time/step [s], time per Newton it [s], peak MiB)
    49528: (2.40, 0.590, 0.246, 286),
    97128: (2.39, 1.256, 0.526, 443),
}
PEER_2D1 = {  # dofs: (Newton loop [s], whole process [s], peak MiB, cD err, cL err, dp err)
    19589: (0.50, 1.65, 199, 1.9e-3, 1.3e-2, 7.4e-4),
    49528: (1.37, 2.62, 286, 7.7e-4, 5.5e-3, 1.1e-3),
    97128: (2.95, 4.36, 442, 3.9e-4, 2.0e-3, 2.7e-4),
    194530: (7.39, 9.65, 772, 1.9e-4, 1.1e-3, 1.7e-4),
}
REF_2D1 = {"drag_coefficient": 5.57953523384, "lift_coefficient": 0.010618948146,
           "pressure_difference": 0.11752016697}


def timed_run(exe, case, out, sets):
    cmd = ["/usr/bin/time", "-v", str(exe), "run", str(case), "-o", str(out), "-q"]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.stderr.write(p.stdout + p.stderr)
        raise SystemExit(f"bench: run failed: {' '.join(cmd)}")
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1))
    el = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", p.stderr).group(1)
    sec = 0.0
    for part in el.split(":"):
        sec = 60 * sec + float(part)
    s = json.loads((out / "summary.json").read_text())
    usr = float(re.search(r"User time \(seconds\): ([\d.]+)", p.stderr).group(1))
    sys_ = float(re.search(r"System time \(seconds\): ([\d.]+)", p.stderr).group(1))
    (out / "time.txt").write_text(p.stderr)
    s["peak_mib"] = rss / 1024
    s["process_seconds"] = sec
    s["cpu_seconds"] = usr + sys_
    return s


def table(head, rows):
    w = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(head)]
    line = lambda r: "| " + " | ".join(c.rjust(w[i]) for i, c in enumerate(r)) + " |"
    return "\n".join([line(head), "|" + "|".join("-" * (x + 2) for x in w) + "|"] + [line(r) for r in rows])


def bench_2d3(exe, outroot, steps, meshes):
    rows = []
    for h in meshes:
        for mode, reuse in (("full Newton", "false"), ("reuse", "true")):
            out = outroot / f"2d3_h{h}_{'full' if reuse == 'false' else 'reuse'}"
            print(f"  2D-3 cyl_h{h} {mode}: {steps} steps ...", flush=True)
            s = timed_run(exe, CASE_2D3, out, [f"mesh.file={MESHES}/cyl_h{h}.msh", f"time.dt={DT}",
                                                f"time.end={steps * DT:.10g}", f"newton.reuse_factorization={reuse}"])
            n = s["steps"]
            asm = s["assembly_seconds"] / n
            fs = (s["factorization_seconds"] + s["solve_seconds"]) / n
            wall = s["wall_seconds"] / n
            peer = PEER_2D3.get(s["dofs"])
            rows.append([
                f"{s['dofs']}", f"cyl_h{h}", mode, f"{n}",
                f"{s['newton_iterations'] / n:.2f}", f"{s['factorizations']}",
                f"{wall:.3f}", f"{s['cpu_seconds'] / n:.3f}", f"{asm:.3f}", f"{fs:.3f}",
                f"{s['factorization_seconds'] / max(1, s['factorizations']):.3f}",
                f"{s['peak_mib']:.0f}",
                f"{peer[0]:.2f}" if peer else "—", f"{peer[1]:.3f}" if peer else "—",
                f"{peer[3]}" if peer else "—",
                f"{peer[1] / wall:.2f}" if peer else "—",
            ])
    head = ["unknowns", "mesh", "mode", "steps", "Newton its/step", "factorizations",
            "wall/step [s]", "CPU/step [s]", "assembly/step [s]", "fact.+solve/step [s]", "s/factorization",
            "peak [MiB]", "peer its/step", "peer s/step", "peer peak [MiB]", "speed-up vs peer"]
    return table(head, rows)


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
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    out = []
    if not a.skip_2d3:
        t = bench_2d3(a.exe, a.out, a.steps, a.meshes_2d3.split(","))
        out += [f"2D-3, BDF2, dt = {DT}, {a.steps} steps (t = 0 .. {a.steps * DT:g} s); per-step figures are "
                f"averages over these steps. Peer: 800 steps (whole interval), full Newton. "
                "speed-up = peer s/step / our wall/step (> 1: we are faster). CPU/step = whole-process user+sys "
                "time / steps (includes set-up; less sensitive to other load than wall time).", "", t, ""]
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
