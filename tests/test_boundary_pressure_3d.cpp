// The boundary terms on tetrahedra (physics/boundary_facets_3d, boundary_pressure_3d): the
// facets' outward normals close the surface of a curved mesh, and a prescribed pressure's
// traction is what the walls of a pressure-driven channel hold.
#include "fem/dirichlet.hpp"
#include "fem/newton.hpp"
#include "mesh/tet_mesh.hpp"
#include "mesh/tet_mesh_gmsh.hpp"
#include "physics/boundary_facets_3d.hpp"
#include "physics/backflow_stabilisation_3d.hpp"
#include "physics/boundary_pressure_3d.hpp"
#include "physics/navier_stokes_3d.hpp"
#include "fem/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

using namespace valvefsi;
using Eigen::Vector3d;

namespace {

Vector3d integral_of_normal(const mesh::TetMesh& m, const std::vector<std::string>& groups) {
  Vector3d s = Vector3d::Zero();
  for (const auto& f : physics::boundary_facets_3d(m, groups, "test"))
    for (const auto& q : fem::triangle_rule(4)) s += q.weight * physics::facet_point(m, f, q.xi).n;
  return s;
}

}  // namespace

// ∮ n dA = 0 over the closed boundary of the Schäfer–Turek channel with its curved cylinder
// (exact for the piecewise-quadratic surface), and the flat inlet and outlet give ∓H² x̂.
TEST(BoundaryFacets3d, OutwardNormalsCloseTheCurvedSurface) {
  mesh::ChannelCylinder3dGeometry g;
  g.h_far = 0.15, g.h_cylinder = 0.04, g.refine_distance = 0.1;
  const auto m = mesh::channel_cylinder_3d(g);
  const Vector3d all = integral_of_normal(m, {"inlet", "outlet", "walls", "cylinder"});
  const Vector3d in = integral_of_normal(m, {"inlet"}), out = integral_of_normal(m, {"outlet"});
  std::printf("[ measured ] closed surface: |∮ n dA| = %.2e; inlet (%.12f, %.1e, %.1e)\n", all.norm(), in[0], in[1], in[2]);
  EXPECT_LT(all.norm(), 1e-12);
  EXPECT_LT((in - Vector3d(-g.height * g.height, 0, 0)).norm(), 1e-13);
  EXPECT_LT((out - Vector3d(g.height * g.height, 0, 0)).norm(), 1e-13);
  EXPECT_THROW(physics::boundary_facets_3d(m, {"side"}, "test"), std::out_of_range);
}

// Stokes flow through a box driven by p_b at x = 0 (do-nothing at x = 2, no slip on the four
// sides): the fluid moves towards the outlet, and the walls' reaction is p_b A, the force the
// pressure drop puts on the fluid (the residual tested with a constant field is ∫_inlet p_b n).
TEST(BoundaryPressure3, APressureDrivenChannelIsHeldByItsWalls) {
  const mesh::TetMesh m = mesh::box_tet_mesh({0, 0, 0}, {2, 1, 1}, {4, 2, 2});
  fem::BlockLayout layout;
  const physics::TaylorHoodSpace3 space(m, layout);
  physics::NavierStokes3 ns(space, {1.0, 0.1});
  ns.set_convection(false);
  physics::BoundaryPressure3 inlet(space, {"x0"});
  const double pb = 3.0;
  inlet.set_pressure(pb);
  std::vector<std::vector<int>> groups;
  ns.add_couplings(groups);
  fem::CscMatrix J = fem::CscMatrix::from_couplings(layout.total(), groups);
  fem::DirichletConditions bc;
  std::set<int> walls;
  for (const char* w : {"y0", "y1", "z0", "z1"})
    for (int n : m.nodes_on(m.tag(w))) walls.insert(n);
  for (int n : walls)
    for (int i = 0; i < 3; ++i) bc.add(space.velocity(n, i), 0.0);
  const auto residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
    F.setZero(x.size());
    if (Jm) Jm->set_zero();
    ns.add(x, F, Jm);
    inlet.add(x, F, Jm);
  };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(layout.total());
  fem::NewtonSolver newton({1e-12, 1e-12, 5});
  ASSERT_TRUE(newton
                  .solve(x, J,
                         [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
                           residual(v, F, Jm);
                           bc.apply(v, F, Jm);
                         })
                  .converged);
  Eigen::VectorXd R;
  residual(x, R, nullptr);
  Vector3d reaction = Vector3d::Zero();
  for (int n : walls)
    for (int i = 0; i < 3; ++i) reaction[i] -= R[space.velocity(n, i)];
  double outflow_u = 0;
  for (int n : m.nodes_on(m.tag("x1"))) outflow_u += x[space.velocity(n, 0)];
  std::printf("[ measured ] walls' reaction (%.12f, %.1e, %.1e) against p_b A = %g; mean outlet u %.4f\n", reaction[0],
              reaction[1], reaction[2], pb * 1.0, outflow_u / m.nodes_on(m.tag("x1")).size());
  EXPECT_NEAR(reaction[0], pb * 1.0, 1e-10);
  EXPECT_LT(reaction.tail<2>().norm(), 1e-10);
  EXPECT_GT(outflow_u, 0.0);
}

// Backflow stabilisation on tetrahedra: inflow through the outlet x = 2 of a box at a random
// state; the exact Jacobian against central differences, and for a uniform backflow u = −e_x the
// term tested with u itself is β (ρ/2) |u·n| |u|² A, the kinetic energy flux it removes.
TEST(BackflowStabilisation3, JacobianMatchesDifferencesAndRemovesTheBackflowsEnergy) {
  const mesh::TetMesh m = mesh::box_tet_mesh({0, 0, 0}, {2, 1, 1}, {2, 2, 2});
  fem::BlockLayout layout;
  const physics::TaylorHoodSpace3 space(m, layout);
  const double rho = 1.2, beta = 0.8;
  const physics::BackflowStabilisation3 term(space, {"x1"}, rho, beta);
  physics::NavierStokes3 ns(space, {rho, 0.01});
  std::vector<std::vector<int>> groups;
  ns.add_couplings(groups);
  fem::CscMatrix J = fem::CscMatrix::from_couplings(layout.total(), groups);
  const int n = layout.total();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int node = 0; node < m.num_nodes(); ++node) {
    const Vector3d& p = m.nodes[node];
    x[space.velocity(node, 0)] = -0.5 - 0.3 * std::sin(3 * p[1]) * std::cos(2 * p[2]);  // back in at x = 2
    x[space.velocity(node, 1)] = 0.2 * p[2], x[space.velocity(node, 2)] = -0.1 * p[1];
  }
  Eigen::VectorXd F = Eigen::VectorXd::Zero(n);
  J.set_zero();
  term.add(x, F, &J);
  double worst = 0, scale = 0;
  const double h = 1e-6;
  for (int node : m.nodes_on(m.tag("x1")))
    for (int j = 0; j < 3; ++j) {
      const int d = space.velocity(node, j);
      Eigen::VectorXd xp = x, xm = x, Fp = Eigen::VectorXd::Zero(n), Fm = Eigen::VectorXd::Zero(n);
      xp[d] += h, xm[d] -= h;
      term.add(xp, Fp, nullptr), term.add(xm, Fm, nullptr);
      Eigen::VectorXd column = (Fp - Fm) / (2 * h);
      for (int k = J.colptr()[d]; k < J.colptr()[d + 1]; ++k) {
        const int r = J.rowind()[k];
        worst = std::max(worst, std::abs(J.values()[k] - column[r])), scale = std::max(scale, std::abs(J.values()[k]));
        column[r] = 0;
      }
      worst = std::max(worst, column.cwiseAbs().maxCoeff());  // nothing outside the pattern
    }
  std::printf("[ measured ] backflow Jacobian against central differences: %.2e (largest entry %.2e)\n", worst, scale);
  EXPECT_LT(worst, 1e-7 * scale);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), G = Eigen::VectorXd::Zero(n);
  for (int node = 0; node < m.num_nodes(); ++node) u[space.velocity(node, 0)] = -1;
  term.add(u, G, nullptr);
  EXPECT_NEAR(G.dot(u), beta * rho / 2 * 1.0, 1e-12);
}
