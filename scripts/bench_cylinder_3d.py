#!/usr/bin/python3
"""Schäfer–Turek 3D-1Z (steady, Re 20): ValveFSI against the FEniCSx peer on the same mesh.

    scripts/bench_cylinder_3d.py [--h-far 0.08] [--h-cyl 0.02] [--bin build/apps/valvefsi_bench_cylinder_3d]
                                 [--out /tmp/bench_cylinder_3d]

Needs the bench built (cmake --build build --target valvefsi_bench_cylinder_3d) and Debian's
python3-dolfinx (0.5.2) for the peer, scripts/peer_cylinder_3d.py. Our bench writes the mesh
(second-order curved tetrahedra, --msh --mesh-only); then, alone and one after the other, each
under /usr/bin/time -v and with OMP_NUM_THREADS=OPENBLAS_NUM_THREADS=1 (one core each, as in
/work/shared/data/peers.md): ours with UMFPACK, ours with MUMPS (through PETSc), the peer (MUMPS).
Our runs remake the same mesh (Gmsh is deterministic; the cell and node counts are checked).
The peer's forms are compiled once beforehand, so its process time holds no JIT (as peers.md).
Run nothing else heavy meanwhile. Defaults 0.08 / 0.02: 46 262 unknowns, about 20 s a run.
The table also goes to OUT/bench.md; each run's output, JSON and time -v are in OUT.
"""
import argparse
import datetime
import json
import os
import re
import socket
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
PEER = REPO / "scripts/peer_cylinder_3d.py"
MUMPS = "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"
REF_CD, REF_CL, DP_INTERVAL = 6.18533, 0.009401, (0.165, 0.175)  # featflow; Schäfer & Turek 1996
ENV = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")


def run(cmd, log):
    p = subprocess.run(cmd, capture_output=True, text=True, env=ENV)
    log.write_text(p.stdout + p.stderr)
    if p.returncode != 0:
        sys.stderr.write(p.stdout[-3000:] + p.stderr[-3000:])
        raise SystemExit(f"bench_cylinder_3d: failed ({p.returncode}): {' '.join(map(str, cmd))}")
    return p


def timed(name, cmd, out):
    """cmd under /usr/bin/time -v: its JSON (written to OUT/name.json) with peak MiB and wall [s]."""
    print(f"  {name} ...", flush=True)
    p = run(["/usr/bin/time", "-v", *map(str, cmd), "--json", str(out / f"{name}.json")], out / f"{name}.log")
    s = json.loads((out / f"{name}.json").read_text())
    s["peak_mib"] = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1)) / 1024
    wall = 0.0
    for part in re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", p.stderr).group(1).split(":"):
        wall = 60 * wall + float(part)
    s["wall"] = wall
    return s


def blas_of(lib):
    """The BLAS/LAPACK a shared object loads, as the loader resolves them (cf. bench_cylinder.sh)."""
    libs = re.findall(r"=> (\S*(?:blas|lapack)\S*)", subprocess.run(["ldd", lib], capture_output=True, text=True).stdout)
    return sorted({os.path.realpath(x) for x in libs})


def linked(exe, name):
    m = re.search(rf"=> (\S*{name}\S*)", subprocess.run(["ldd", exe], capture_output=True, text=True).stdout)
    return m.group(1) if m else None


def table(head, rows):
    w = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(head)]
    line = lambda r: "| " + " | ".join(c.ljust(w[0]) if i == 0 else c.rjust(w[i]) for i, c in enumerate(r)) + " |"
    return "\n".join([line(head), "|" + "|".join("-" * (x + 2) for x in w) + "|"] + [line(r) for r in rows])


def dp_error(dp):
    """Relative distance of dp to the 1996 interval (0 inside it)."""
    lo, hi = DP_INTERVAL
    return 0.0 if lo <= dp <= hi else (dp - lo) / lo if dp < lo else (dp - hi) / hi


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--h-far", type=float, default=0.08)
    ap.add_argument("--h-cyl", type=float, default=0.02)
    ap.add_argument("--bin", type=Path, default=REPO / "build/apps/valvefsi_bench_cylinder_3d")
    ap.add_argument("--out", type=Path, default=Path("/tmp/bench_cylinder_3d"))
    ap.add_argument("--py", default="/usr/bin/python3", help="the python that has dolfinx")
    a = ap.parse_args()
    if not a.bin.is_file():
        raise SystemExit(f"bench_cylinder_3d: no {a.bin} (cmake --build build --target valvefsi_bench_cylinder_3d)")
    a.out.mkdir(parents=True, exist_ok=True)
    h = [f"{a.h_far:g}", f"{a.h_cyl:g}"]
    msh = a.out / "mesh.msh"

    head = [f"== bench_cylinder_3d {datetime.datetime.now().isoformat(timespec='seconds')} on "
            f"{socket.gethostname()}, {os.cpu_count()} cores, load {' '.join(open('/proc/loadavg').read().split()[:3])}",
            f"ours: {a.bin}"]
    for name in ("umfpack", "dmumps"):
        lib = linked(a.bin, f"lib{name}")
        head.append(f"  {os.path.basename(lib) if lib else f'lib{name}: not linked'}"
                    + (f" -> BLAS/LAPACK {', '.join(blas_of(lib))}" if lib else ""))
    print("\n".join(head), flush=True)

    print(f"mesh: h_far {h[0]}, h_cylinder {h[1]} -> {msh}", flush=True)
    run([a.bin, *h, "--msh", msh, "--mesh-only"], a.out / "mesh.log")
    run([a.py, PEER, msh, "--setup-only"], a.out / "peer_jit.log")  # the JIT cache, untimed

    runs = {
        "ours_umfpack": timed("ours_umfpack", [a.bin, *h], a.out),
        "ours_mumps": timed("ours_mumps", [a.bin, *h, "--petsc", MUMPS], a.out),
        "peer": timed("peer", [a.py, PEER, msh], a.out),
    }
    u, m, p = runs["ours_umfpack"], runs["ours_mumps"], runs["peer"]
    head.append(f"peer: DOLFINx {p['dolfinx']}, MUMPS, BLAS/LAPACK loaded {', '.join(p['blas'])}")
    mismatch = [f"{k}: ours {s[k]}, peer {p[k]}" for s in (u, m) for k in ("cells", "nodes", "vertices", "unknowns")
                if s[k] != p[k]]

    rel = lambda x, ref: f"{100 * (x / ref - 1):+.3f} %"
    ratio = lambda k, s: f"{p[k] / s[k]:.2f}" if s[k] else "—"
    rows = [
        ["unknowns", *(f"{s['unknowns']}" for s in (u, m, p)), "", ""],
        ["cells / nodes / vertices", *(f"{s['cells']} / {s['nodes']} / {s['vertices']}" for s in (u, m, p)), "", ""],
        ["Newton iterations", *(f"{s['newton_iterations']}" for s in (u, m, p)), "", ""],
        ["Newton loop [s]", *(f"{s['t_newton']:.2f}" for s in (u, m, p)), ratio("t_newton", u), ratio("t_newton", m)],
        ["  of it LU factorizations [s]", *(f"{s['t_factor']:.2f}" for s in (u, m, p)), ratio("t_factor", u),
         ratio("t_factor", m)],
        ["whole process wall [s]", *(f"{s['wall']:.2f}" for s in (u, m, p)), ratio("wall", u), ratio("wall", m)],
        ["peak memory [MiB]", *(f"{s['peak_mib']:.0f}" for s in (u, m, p)), ratio("peak_mib", u), ratio("peak_mib", m)],
        ["c_D", *(f"{s['cd']:.5f}" for s in (u, m, p)), "", ""],
        ["  against 6.18533", *(rel(s["cd"], REF_CD) for s in (u, m, p)), "", ""],
        ["c_L", *(f"{s['cl']:.6f}" for s in (u, m, p)), "", ""],
        ["  against 0.009401", *(rel(s["cl"], REF_CL) for s in (u, m, p)), "", ""],
        ["Δp", *(f"{s['dp']:.5f}" if s["dp"] is not None else "—" for s in (u, m, p)), "", ""],
        ["  outside [0.165, 0.175] by", *(f"{100 * dp_error(s['dp']):+.2f} %" if s["dp"] is not None else "—"
                                         for s in (u, m, p)), "", ""],
    ]
    t = table(["Schäfer–Turek 3D-1Z, P2/P1", "ours UMFPACK", "ours MUMPS", "FEniCSx MUMPS",
               "peer ÷ ours UMFPACK", "peer ÷ ours MUMPS"], rows)
    notes = [
        f"Same mesh (h_far {h[0]}, h_cylinder {h[1]}, curved second-order tetrahedra), full Newton from 0 to "
        "|F| <= max(1e-10, 1e-10 |F0|), one run each, one after the other, one core each (OMP/OPENBLAS_NUM_THREADS=1). Newton loop: "
        "each code's own clock around its Newton solve; whole process and peak memory: /usr/bin/time -v "
        "(ours includes Gmsh meshing, the peer the Python imports and reading the .msh, not the JIT).",
        f"Peer quadrature: UFL's estimate, degree {8 if p.get('quadrature_degree') == 'estimated' else p.get('quadrature_degree')} "
        "on the curved cells; ours degree 4 (Stroud conical product, 4³ = 64 points).",
    ]
    if mismatch:
        notes.append("MESH MISMATCH: " + "; ".join(mismatch))
    report = "\n".join(head + ["", t, ""] + [f"- {n}" for n in notes])
    print("\n".join([head[-1], "", t, ""] + [f"- {n}" for n in notes]))
    (a.out / "bench.md").write_text(report + "\n")
    print(f"\n(also in {a.out / 'bench.md'})")


if __name__ == "__main__":
    main()
