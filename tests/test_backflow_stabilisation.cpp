// The directional do-nothing outlet: it removes exactly the kinetic energy that backflow
// carries in (β = 1), leaves outflow untouched, and its Jacobian is exact.
#include "physics/backflow_stabilisation.hpp"
#include "tests/support/square_mesh.hpp"

#include <gtest/gtest.h>

using namespace valvefsi;

namespace {
struct OutletChannel {
  mesh::Mesh mesh = testsupport::rectangle_mesh(3, 4, 0, 0, 0.12, 0.02, 0.1);
  fem::BlockLayout layout;
  physics::TaylorHoodSpace space{mesh, layout};
};

// A velocity field given per node.
template <class Fn>
Eigen::VectorXd field(const OutletChannel& s, Fn u) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(s.layout.total());
  for (int i = 0; i < s.mesh.num_nodes(); ++i) {
    const Eigen::Vector2d v = u(s.mesh.nodes[i]);
    x[s.space.velocity(i, 0)] = v[0], x[s.space.velocity(i, 1)] = v[1];
  }
  return x;
}
}  // namespace

TEST(BackflowStabilisation, RemovesTheInflowingKineticEnergyAndLeavesOutflowAlone) {
  OutletChannel s;
  const double rho = 1090, U = 0.3, H = 0.02;
  physics::BackflowStabilisation term(s.space, {"right"}, rho, 1.0);
  // Uniform backflow u = (−U, 0) through the outlet x = 0.12 (n = +x): the energy it adds
  // to the discrete system, xᵀF, must be +ρ/2 U³ H (the convective influx it cancels).
  for (double sign : {-1.0, 1.0}) {
    const Eigen::VectorXd x = field(s, [&](const Eigen::Vector2d&) { return Eigen::Vector2d(sign * U, 0.0); });
    Eigen::VectorXd F = Eigen::VectorXd::Zero(x.size());
    term.add(x, F, nullptr);
    const double energy = x.dot(F);
    if (sign < 0) {
      std::printf("[ measured ] backflow: x.F = %.12e, rho/2 U^3 H = %.12e\n", energy, rho / 2 * U * U * U * H);
      EXPECT_NEAR(energy, rho / 2 * U * U * U * H, 1e-12 * rho * U * U * U * H);
    } else {
      EXPECT_EQ(F.norm(), 0.0);  // outflow: no change at all
    }
  }
}

TEST(BackflowStabilisation, JacobianMatchesCentralDifferences) {
  OutletChannel s;
  physics::BackflowStabilisation term(s.space, {"right", "top"}, 1000.0, 0.8);
  // Mixed in- and outflow along the outlet (u·n changes sign at mid-height), away from the kink.
  const Eigen::VectorXd x = field(s, [](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(0.2 * std::cos(400 * p[1]) + 0.05, 0.1 * std::sin(300 * p[0]) - 0.03);
  });
  std::vector<std::vector<int>> groups;
  groups = s.space.couplings();
  fem::CscMatrix J = fem::CscMatrix::from_couplings(s.layout.total(), groups);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(x.size());
  term.add(x, F, &J);
  const double h = 1e-6;
  double worst = 0, scale = 0;
  for (int col = 0; col < s.layout.total(); ++col) {
    Eigen::VectorXd xp = x, xm = x, Fp = Eigen::VectorXd::Zero(x.size()), Fm = Fp;
    xp[col] += h, xm[col] -= h;
    term.add(xp, Fp, nullptr), term.add(xm, Fm, nullptr);
    const Eigen::VectorXd fd = (Fp - Fm) / (2 * h);
    Eigen::VectorXd jcol = Eigen::VectorXd::Zero(x.size());
    const auto rows = J.column_rows(col);
    const auto vals = J.column_values(col);
    for (std::size_t e = 0; e < rows.size(); ++e) jcol[rows[e]] = vals[e];
    worst = std::max(worst, (jcol - fd).cwiseAbs().maxCoeff());  // entries outside the pattern count too
    scale = std::max(scale, jcol.cwiseAbs().maxCoeff());
  }
  std::printf("[ measured ] backflow Jacobian vs central differences: %.2e relative\n", worst / scale);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(worst / scale, 1e-7);
}
