// valvefsi_bench_cylinder_3d: the Schäfer–Turek 3D-1Z benchmark (steady, U_m = 0.45, Re 20) on
// P2/P1 tetrahedra, solved by Newton with UMFPACK; prints c_D, c_L and Δp beside the reference
// values, with the unknowns, the wall time and the peak memory. A benchmark, not a test:
//   build/apps/valvefsi_bench_cylinder_3d [H_FAR H_CYLINDER [FIELDS.vtu]] [--petsc "OPTIONS"]
//                                         [--msh MESH.msh [--mesh-only]] [--json FIGURES.json]
// (defaults 0.04, 0.01 m). FIELDS.vtu: velocity and pressure on the quadratic tetrahedra, for
// ParaView. --petsc: the Jacobians solved by PETSc with these options instead of UMFPACK
// (fem/petsc_solver.hpp has two examples: MUMPS, and GMRES on a Schur field split).
// --msh: the mesh solved on, as Gmsh wrote it, for a peer code to solve on the same cells
// (scripts/bench_cylinder_3d.py); --mesh-only: stop there, so that the timed runs solve on a mesh
// made beforehand (Gmsh is deterministic: they remake the same). --json: the printed figures.
#include "apps/io/vtu_writer.hpp"
#include "fem/dirichlet.hpp"
#include "fem/newton.hpp"
#ifdef VALVEFSI_HAVE_PETSC
#include "fem/petsc_solver.hpp"
#endif
#include "mesh/tet_mesh_gmsh.hpp"
#include "physics/flow_functionals_3d.hpp"
#include "physics/navier_stokes_3d.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

using namespace valvefsi;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peak_memory_gb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0 / 1024.0;
}

// %.17g reads back exactly; NaN (Δp when a probe is in no cell) is not JSON, so null.
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  mesh::ChannelCylinder3dGeometry g;
  std::vector<std::string> args;
  std::string petsc, json;
  bool mesh_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--petsc" && i + 1 < argc) petsc = argv[++i];
    else if (a == "--msh" && i + 1 < argc) g.msh_file = argv[++i];
    else if (a == "--json" && i + 1 < argc) json = argv[++i];
    else if (a == "--mesh-only") mesh_only = true;
    else args.emplace_back(a);
  }
  if (args.size() > 0) g.h_far = std::atof(args[0].c_str());
  if (args.size() > 1) g.h_cylinder = std::atof(args[1].c_str());
  const auto t0 = std::chrono::steady_clock::now();
  const mesh::TetMesh m = mesh::channel_cylinder_3d(g);
  const double t_mesh = seconds_since(t0);
  if (mesh_only) {
    std::printf("Schäfer-Turek 3D-1Z mesh, h_far %g, h_cylinder %g: %d cells, %d nodes; %s\n", g.h_far, g.h_cylinder,
                m.num_cells(), m.num_nodes(), g.msh_file.empty() ? "not written (no --msh)" : g.msh_file.c_str());
    return 0;
  }
  fem::BlockLayout layout;
  physics::TaylorHoodSpace3 space(m, layout);
  const physics::FluidProperties fluid{1.0, 1e-3};
  physics::NavierStokes3 ns(space, fluid);
  std::vector<std::vector<int>> groups;
  ns.add_couplings(groups);
  fem::CscMatrix J = fem::CscMatrix::from_couplings(layout.total(), groups);

  // Inflow 16 U_m y z (H − y)(H − z) / H⁴; no slip on the walls and the cylinder.
  const double Um = 0.45, H = g.height;
  fem::DirichletConditions bc;
  for (const char* wall : {"walls", "cylinder"})
    for (int node : m.nodes_on(m.tag(wall)))
      for (int i = 0; i < 3; ++i) bc.add(space.velocity(node, i), 0.0);
  for (int node : m.nodes_on(m.tag("inlet"))) {
    const double y = m.nodes[node][1], z = m.nodes[node][2];
    bc.add(space.velocity(node, 0), 16 * Um * y * z * (H - y) * (H - z) / std::pow(H, 4));
    bc.add(space.velocity(node, 1), 0.0), bc.add(space.velocity(node, 2), 0.0);
  }
  const fem::AssembleFn assemble = [&](const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
    F.setZero(x.size());
    if (Jm) Jm->set_zero();
    ns.add(x, F, Jm);
    bc.apply(x, F, Jm);
  };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(layout.total());
  fem::NewtonSolver newton({1e-10, 1e-10, 20});
  if (!petsc.empty()) {
#ifdef VALVEFSI_HAVE_PETSC
    newton.set_linear_solver(std::make_unique<fem::PetscSolver>(petsc));
#else
    std::fprintf(stderr, "valvefsi_bench_cylinder_3d: this build has no PETSc\n");
    return 2;
#endif
  }
  const auto t1 = std::chrono::steady_clock::now();
  const auto rep = newton.solve(x, J, assemble);
  const double t_solve = seconds_since(t1);

  Eigen::VectorXd R = Eigen::VectorXd::Zero(x.size());
  ns.add(x, R, nullptr);  // unreduced: the reactions at the Dirichlet rows
  const Eigen::Vector3d f = physics::boundary_reaction(space, R, m.tag("cylinder"));
  const double Ubar = 4 * Um / 9, scale = 2 / (fluid.density * Ubar * Ubar * 2 * g.radius * H);
  const auto pa = physics::pressure_at(space, x, {0.45, 0.2, 0.205}), pb = physics::pressure_at(space, x, {0.55, 0.2, 0.205});
  const double dp = pa && pb ? *pa - *pb : NAN;
  const double cd = scale * f[0], cl = scale * f[1];
  std::printf("Schäfer-Turek 3D-1Z, P2/P1 tetrahedra, h_far %g, h_cylinder %g: %d cells, %d nodes, %d unknowns\n",
              g.h_far, g.h_cylinder, m.num_cells(), m.num_nodes(), layout.total());
  std::printf("  Newton: %s in %d iterations, |F| %.2e%s%s\n", rep.converged ? "converged" : "NOT converged",
              rep.iterations, rep.residual_norms.back(), rep.converged ? "" : ": ", rep.reason.c_str());
  std::printf("  c_D = %.5f  (featflow 6.18533: %+.3f %%; 1996 interval [6.05, 6.25])\n", cd, 100 * (cd / 6.18533 - 1));
  std::printf("  c_L = %.6f (featflow 0.009401: %+.1f %%; 1996 interval [0.008, 0.010])\n", cl, 100 * (cl / 0.009401 - 1));
  std::printf("  dp  = %.5f  (1996 interval [0.165, 0.175])\n", dp);
  const auto& lu = newton.lu_statistics();
  std::printf("  linear solver: %s; %d factorizations (%.1f s), %d solves (%.1f s)%s\n",
              petsc.empty() ? "UMFPACK" : ("PETSc " + petsc).c_str(), lu.factorizations, lu.factor_seconds, lu.solves,
              lu.solve_seconds, lu.iterations ? (", " + std::to_string(lu.iterations) + " Krylov iterations").c_str() : "");
  const double peak_gb = peak_memory_gb();
  std::printf("  wall: meshing %.1f s, Newton %.1f s; peak memory %.2f GB\n", t_mesh, t_solve, peak_gb);
  if (!g.msh_file.empty()) std::printf("  mesh: %s\n", g.msh_file.c_str());
  if (!json.empty()) {
    int vertices = 0;
    for (int n = 0; n < m.num_nodes(); ++n) vertices += space.is_vertex(n);
    std::FILE* f = std::fopen(json.c_str(), "w");
    if (!f) {
      std::fprintf(stderr, "valvefsi_bench_cylinder_3d: cannot write %s\n", json.c_str());
      return 2;
    }
    const auto n = [](int v) { return std::to_string(v); };
    const std::pair<const char*, std::string> figures[] = {
        {"h_far", json_number(g.h_far)}, {"h_cylinder", json_number(g.h_cylinder)}, {"cells", n(m.num_cells())},
        {"nodes", n(m.num_nodes())}, {"vertices", n(vertices)}, {"unknowns", n(layout.total())},
        {"linear_solver", petsc.empty() ? "\"umfpack\"" : "\"petsc\""},
        {"converged", rep.converged ? "true" : "false"}, {"newton_iterations", n(rep.iterations)},
        {"residual", json_number(rep.residual_norms.back())}, {"cd", json_number(cd)}, {"cl", json_number(cl)},
        {"dp", json_number(dp)}, {"t_mesh", json_number(t_mesh)}, {"t_newton", json_number(t_solve)},
        {"factorizations", n(lu.factorizations)}, {"t_factor", json_number(lu.factor_seconds)},
        {"solves", n(lu.solves)}, {"t_solve", json_number(lu.solve_seconds)}, {"peak_gb", json_number(peak_gb)}};
    const char* sep = "{";
    for (const auto& [key, value] : figures) std::fprintf(f, "%s\n  \"%s\": %s", sep, key, value.c_str()), sep = ",";
    std::fprintf(f, "\n}\n");
    std::fclose(f);
  }
  if (args.size() > 2) {
    std::vector<double> u(3 * m.nodes.size()), p(m.nodes.size(), 0.0);
    for (int n = 0; n < m.num_nodes(); ++n) {
      for (int i = 0; i < 3; ++i) u[3 * n + i] = x[space.velocity(n, i)];
      if (space.is_vertex(n)) p[n] = x[space.pressure(n)];
    }
    io::write_vtu(args[2], m, {{"velocity", 3, u}, {"pressure", 1, io::interpolate_vertex_field_to_mid_nodes(m, p)}});
    std::printf("  fields: %s\n", args[2].c_str());
  }
  return rep.converged ? 0 : 3;
}
