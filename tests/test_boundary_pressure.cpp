// A prescribed boundary pressure drives plane Poiseuille flow: with p_in on the inlet and
// p_out on the outlet of a channel (no-slip walls, no velocity prescribed anywhere else),
// u = (p_in − p_out)/(2 μ L) y (H − y) and p linear in x, which P2/P1 holds exactly on
// straight cells, with the full convection (u·∇u = 0). Reversing the pressures reverses the
// flow.
#include "fem/dirichlet.hpp"
#include "fem/newton.hpp"
#include "physics/boundary_pressure.hpp"
#include "physics/navier_stokes.hpp"
#include "tests/support/square_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace valvefsi;

namespace {
struct PressureChannel {
  static constexpr double L = 0.1, H = 0.02;
  mesh::Mesh mesh = testsupport::rectangle_mesh(10, 4, 0, 0, L, H, 0.0);
  fem::BlockLayout layout;
  physics::TaylorHoodSpace space{mesh, layout};
  physics::NavierStokes ns{space, {1000.0, 0.004}};
  physics::BoundaryPressure inlet{space, {"left"}}, outlet{space, {"right"}};
  fem::DirichletConditions walls;
  PressureChannel() {
    for (const char* g : {"bottom", "top"})
      for (int node : mesh.nodes_on(mesh.tag(g)))
        walls.add(space.velocity(node, 0), 0.0), walls.add(space.velocity(node, 1), 0.0);
  }
  Eigen::VectorXd solve(double p_in, double p_out) {
    inlet.set_pressure(p_in), outlet.set_pressure(p_out);
    std::vector<std::vector<int>> g;
    ns.add_couplings(g);
    auto J = fem::CscMatrix::from_couplings(layout.total(), g);
    fem::NewtonSolver newton({1e-12, 1e-14, 20});
    Eigen::VectorXd x = Eigen::VectorXd::Zero(layout.total());
    const auto rep = newton.solve(x, J, [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
      F.setZero(v.size());
      if (Jm) Jm->set_zero();
      ns.add(v, F, Jm);
      inlet.add(v, F, Jm), outlet.add(v, F, Jm);
      walls.apply(v, F, Jm);
    });
    EXPECT_TRUE(rep.converged) << rep.reason;
    return x;
  }
};
}  // namespace

TEST(BoundaryPressure, DrivesExactPoiseuilleFlowBothWays) {
  PressureChannel c;
  const double mu = 0.004, dp = 1.0, p_out = 3.0;  // u_max = dp H²/(8 μ L) = 0.125 m/s, Re 625
  for (const double sign : {1.0, -1.0}) {
    const double p_in = p_out + sign * dp;
    const Eigen::VectorXd x = c.solve(p_in, p_out);
    double eu = 0, ep = 0;
    for (int i = 0; i < c.mesh.num_nodes(); ++i) {
      const Eigen::Vector2d X = c.mesh.nodes[i];
      const double u = sign * dp / (2 * mu * c.L) * X.y() * (c.H - X.y());
      eu = std::max({eu, std::abs(x[c.space.velocity(i, 0)] - u), std::abs(x[c.space.velocity(i, 1)])});
      if (c.space.pressure(i) >= 0) {
        const double p = p_in + (p_out - p_in) * X.x() / c.L;
        ep = std::max(ep, std::abs(x[c.space.pressure(i)] - p));
      }
    }
    std::printf("pressure-driven Poiseuille (sign %+.0f): max |u - u_exact| %.2e m/s, max |p - p_exact| %.2e Pa\n",
                sign, eu, ep);
    EXPECT_LT(eu, 1e-10 * 0.125);
    EXPECT_LT(ep, 1e-9 * dp);
  }
}
