#!/usr/bin/python3
"""Schaefer-Turek 3D-1Z (steady, U_m = 0.45, Re 20) with DOLFINx 0.5.2 on a given mesh: the peer
of build/apps/valvefsi_bench_cylinder_3d, which writes that mesh (--msh). Debian's python:

    build/apps/valvefsi_bench_cylinder_3d 0.08 0.02 --msh /tmp/cyl3d.msh --mesh-only
    OMP_NUM_THREADS=1 /usr/bin/python3 scripts/peer_cylinder_3d.py /tmp/cyl3d.msh --json peer.json

scripts/bench_cylinder_3d.py runs both. The discretisation is the 2D peer's
(/work/shared/peers/dolfinx_cylinder.py, /work/shared/data/peers.md) in 3D:
  * the mesh's own second-order (curved) tetrahedra; groups inlet, outlet, walls, cylinder by name.
  * Taylor-Hood P2/P1, rho (grad u) u . v + mu grad u : grad v - p div v - q div u, do-nothing
    outflow; inflow 16 U_m y z (H - y)(H - z) / H^4, no slip on the walls and the cylinder.
  * full Newton from 0, exact Jacobian (ufl.derivative) assembled and factorised every iteration
    by PETSc LU (MUMPS), stop when |F|_2 <= max(atol, rtol |F_0|_2), BC rows holding w - g.
  * c_D, c_L by the volume form, F = -R(u, p; v_d), v_d = e_x / e_y on the cylinder dofs, scaled
    by 2 / (rho Ubar^2 D H), Ubar = 4 U_m / 9; dp = p(0.45, 0.2, 0.205) - p(0.55, 0.2, 0.205).
"""
import argparse
import json
import os
import sys
import time

# keep the FFCx/CFFI JIT cache out of $HOME (before importing dolfinx), shared with the 2D peer
os.environ.setdefault("XDG_CACHE_HOME", "/tmp/peers-xdg-cache")

T_START = time.perf_counter()

import numpy as np  # noqa: E402
from mpi4py import MPI  # noqa: E402
from petsc4py import PETSc  # noqa: E402
import gmsh  # noqa: E402
import ufl  # noqa: E402
import dolfinx  # noqa: E402
from dolfinx import fem, geometry  # noqa: E402
import dolfinx.fem.petsc  # noqa: E402,F401
from dolfinx.io import gmshio  # noqa: E402

T_IMPORT = time.perf_counter() - T_START

H, D, UM, RHO, MU = 0.41, 0.1, 0.45, 1.0, 1e-3
REF = {"cd": 6.18533, "cl": 0.009401}  # featflow, as our bench prints them
DP_INTERVAL = (0.165, 0.175)  # Schaefer & Turek 1996
PROBES = np.array([[0.45, 0.2, 0.205], [0.55, 0.2, 0.205]])


def log(*a):
    print(*a, flush=True)


def blas_libs():
    with open("/proc/self/maps") as f:
        return sorted({line.split()[-1] for line in f if "blas" in line or "lapack" in line})


def read_mesh(path):
    """The mesh, its facet tags and the face groups' tags by name (read from the file's names,
    so the peer does not depend on the numbering ours chose)."""
    gmsh.initialize(["-noenv"])
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.merge(path)
    groups = {gmsh.model.getPhysicalName(dim, tag): tag for dim, tag in gmsh.model.getPhysicalGroups(2)}
    mesh, _, ftags = gmshio.model_to_mesh(gmsh.model, MPI.COMM_WORLD, 0, gdim=3)
    gmsh.finalize()
    missing = {"inlet", "outlet", "walls", "cylinder"} - set(groups)
    if missing:
        sys.exit(f"{path}: no face group {sorted(missing)}")
    return mesh, ftags, groups


class Newton:
    """w_{k+1} = w_k - J(w_k)^-1 F(w_k) until |F|_2 <= max(atol, rtol |F_0|_2), with timings."""

    def __init__(self, problem, w, lu, atol, rtol, maxit):
        self.problem, self.w, self.atol, self.rtol, self.maxit = problem, w, atol, rtol, maxit
        self.A = fem.petsc.create_matrix(problem.a)
        self.b = fem.petsc.create_vector(problem.L)
        self.dw = self.b.duplicate()
        self.ksp = PETSc.KSP().create(MPI.COMM_WORLD)
        self.ksp.setOperators(self.A)
        self.ksp.setType("preonly")
        self.ksp.getPC().setType("lu")
        self.ksp.getPC().setFactorSolverType(lu)
        self.ksp.setOptionsPrefix("ns_")
        self.ksp.setFromOptions()  # e.g. PETSC_OPTIONS=-ns_mat_mumps_icntl_7 5
        self.t = {"asm_J": 0.0, "asm_F": 0.0, "factor": 0.0, "solve": 0.0}

    def _timed(self, key, f, *a):
        t0 = time.perf_counter()
        f(*a)
        self.t[key] += time.perf_counter() - t0

    def residual(self):
        x = self.w.vector
        self._timed("asm_F", lambda: (self.problem.form(x), self.problem.F(x, self.b)))
        return self.b.norm()

    def solve(self):
        x = self.w.vector
        hist = [self.residual()]
        while hist[-1] > max(self.atol, self.rtol * hist[0]):
            if len(hist) > self.maxit:
                raise RuntimeError(f"Newton did not converge: residuals {hist}")
            self._timed("asm_J", self.problem.J, x, self.A)
            self._timed("factor", self.ksp.getPC().setUp)  # numeric (first time also symbolic) LU
            self._timed("solve", self.ksp.solve, self.b, self.dw)
            if self.ksp.getConvergedReason() < 0:
                raise RuntimeError(f"linear solve failed, reason {self.ksp.getConvergedReason()}")
            x.axpy(-1.0, self.dw)
            x.ghostUpdate(addv=PETSc.InsertMode.INSERT, mode=PETSc.ScatterMode.FORWARD)
            hist.append(self.residual())
            log(f"  Newton {len(hist) - 1}: |dw| {self.dw.norm():.3e}  |F| {hist[-1]:.3e}")
        return len(hist) - 1, hist


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("msh", help="the mesh (second-order tetrahedra), e.g. from valvefsi_bench_cylinder_3d --msh")
    ap.add_argument("--json", default="", help="write the figures here")
    ap.add_argument("--lu", default="mumps", help="PETSc LU package: mumps | umfpack | superlu | petsc")
    ap.add_argument("--atol", type=float, default=1e-10)
    ap.add_argument("--rtol", type=float, default=1e-10)
    ap.add_argument("--maxit", type=int, default=20)
    ap.add_argument("--quadrature-degree", type=int, default=0,
                    help="0: UFL's estimate (8 on curved P2/P1 cells, 5 on straight ones); ours uses 4")
    ap.add_argument("--setup-only", action="store_true",
                    help="stop once the forms are compiled: warms the JIT cache for a timed run")
    args = ap.parse_args()

    t0 = time.perf_counter()
    mesh, ftags, groups = read_mesh(args.msh)
    t_mesh = time.perf_counter() - t0
    tdim = mesh.topology.dim
    fdim = tdim - 1
    mesh.topology.create_entities(1)  # the edges, to count them beside the P2 dofs
    cells = mesh.topology.index_map(tdim).size_local
    vertices = mesh.topology.index_map(0).size_local
    edges = mesh.topology.index_map(1).size_local
    nodes = mesh.geometry.x.shape[0]

    t0 = time.perf_counter()
    P2 = ufl.VectorElement("Lagrange", mesh.ufl_cell(), 2)
    P1 = ufl.FiniteElement("Lagrange", mesh.ufl_cell(), 1)
    W = fem.FunctionSpace(mesh, ufl.MixedElement([P2, P1]))
    W0 = W.sub(0)
    V, _ = W0.collapse()
    unknowns = W.dofmap.index_map.size_global * W.dofmap.index_map_bs
    unknowns_u = V.dofmap.index_map.size_global * V.dofmap.index_map_bs

    u_in = fem.Function(V)
    u_in.interpolate(lambda x: np.vstack((16 * UM * x[1] * x[2] * (H - x[1]) * (H - x[2]) / H**4,
                                          np.zeros(x.shape[1]), np.zeros(x.shape[1]))))
    u_zero = fem.Function(V)
    bcs = [fem.dirichletbc(g, fem.locate_dofs_topological((W0, V), fdim, ftags.find(groups[name])), W0)
           for name, g in (("inlet", u_in), ("walls", u_zero), ("cylinder", u_zero))]

    w = fem.Function(W)
    u, p = ufl.split(w)
    v, q = ufl.TestFunctions(W)
    dx = ufl.dx(metadata={"quadrature_degree": args.quadrature_degree} if args.quadrature_degree else {})

    def residual_form(vv, qq):
        f = (RHO * ufl.inner(ufl.grad(u) * u, vv) + MU * ufl.inner(ufl.grad(u), ufl.grad(vv))
             - p * ufl.div(vv)) * dx
        return f - qq * ufl.div(u) * dx if qq is not None else f

    F = residual_form(v, q)
    problem = fem.petsc.NonlinearProblem(F, w, bcs, ufl.derivative(F, w, ufl.TrialFunction(W)))

    cyl_dofs = fem.locate_dofs_topological(V, fdim, ftags.find(groups["cylinder"]))
    force_forms = []
    for i in range(2):  # drag, lift: e_x resp. e_y on the cylinder's velocity dofs
        vt = fem.Function(V)
        vt.x.array.reshape(-1, 3)[cyl_dofs, i] = 1.0
        force_forms.append(fem.form(-residual_form(vt, None)))
    t_setup = time.perf_counter() - t0

    log(f"dolfinx {dolfinx.__version__}, PETSc {'.'.join(map(str, PETSc.Sys.getVersion()))}, "
        f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')}; BLAS/LAPACK loaded: {blas_libs()}")
    log(f"mesh {args.msh}: {cells} cells, {nodes} nodes, {vertices} vertices, {edges} edges; "
        f"{unknowns} unknowns ({unknowns_u} velocity)")
    # Ours: 3 velocity components per node, a pressure per vertex.
    if nodes != vertices + edges or unknowns != 3 * nodes + vertices:
        log(f"WARNING: {unknowns} unknowns, not 3 x {nodes} nodes + {vertices} vertices = {3 * nodes + vertices}")
    log(f"time: imports {T_IMPORT:.2f} s, mesh {t_mesh:.2f} s, spaces/forms/JIT {t_setup:.2f} s")
    if args.setup_only:
        return

    newton = Newton(problem, w, args.lu, args.atol, args.rtol, args.maxit)
    t0 = time.perf_counter()
    its, hist = newton.solve()
    t_newton = time.perf_counter() - t0

    scale = 2 / (RHO * (4 * UM / 9) ** 2 * D * H)
    cd, cl = (scale * MPI.COMM_WORLD.allreduce(fem.assemble_scalar(f)) for f in force_forms)
    tree = geometry.BoundingBoxTree(mesh, tdim)
    coll = geometry.compute_colliding_cells(mesh, geometry.compute_collisions(tree, PROBES), PROBES)
    if any(len(coll.links(i)) == 0 for i in range(len(PROBES))):
        dp = float("nan")  # a probe in no cell (on the curved wall, just outside the mesh)
        log("WARNING: a pressure probe is in no cell")
    else:
        pv = w.sub(1).eval(PROBES, [coll.links(i)[0] for i in range(len(PROBES))]).ravel()
        dp = float(pv[0] - pv[1])

    log(f"Newton: {its} iterations, |F| " + " ".join(f"{r:.2e}" for r in hist))
    log(f"Newton loop {t_newton:.2f} s (assemble J {newton.t['asm_J']:.2f} s, F {newton.t['asm_F']:.2f} s, "
        f"LU factor {newton.t['factor']:.2f} s, solve {newton.t['solve']:.2f} s)")
    log(f"c_D = {cd:.5f}  (featflow {REF['cd']}: {100 * (cd / REF['cd'] - 1):+.3f} %)")
    log(f"c_L = {cl:.6f} (featflow {REF['cl']}: {100 * (cl / REF['cl'] - 1):+.1f} %)")
    log(f"dp  = {dp:.5f}  (1996 interval {list(DP_INTERVAL)})")
    summary = {"msh": args.msh, "cells": cells, "nodes": nodes, "vertices": vertices, "edges": edges,
               "unknowns": unknowns, "unknowns_u": unknowns_u, "lu": args.lu,
               "quadrature_degree": args.quadrature_degree or "estimated",
               "mumps_ordering_INFOG7": int(newton.ksp.getPC().getFactorMatrix().getMumpsInfog(7))
               if args.lu == "mumps" else None,
               "newton_iterations": its, "residuals": hist, "t_newton": t_newton,
               **{f"t_{k}": v for k, v in newton.t.items()},
               "cd": cd, "cl": cl, "dp": dp if np.isfinite(dp) else None,
               "t_import": T_IMPORT, "t_mesh": t_mesh, "t_setup": t_setup,
               "t_total_in_script": time.perf_counter() - T_START, "blas": blas_libs(),
               "dolfinx": dolfinx.__version__, "omp_num_threads": os.environ.get("OMP_NUM_THREADS")}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(summary, f, indent=1)


if __name__ == "__main__":
    main()
