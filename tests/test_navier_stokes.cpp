// Verification of the Taylor–Hood Navier–Stokes core: exact Jacobian, spatial convergence
// orders on manufactured solutions (steady Stokes and Navier–Stokes), temporal orders of
// backward Euler and BDF2.

#include "support/flow_problem.hpp"
#include "support/polynomial_flow.hpp"
#include "support/square_mesh.hpp"
#include "physics/field_errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace valvefsi;
using Eigen::Matrix2d;
using Eigen::Vector2d;

namespace {

constexpr double pi = M_PI;

// u = (sin πx cos πy, −cos πx sin πy) is divergence free with Δu = −2π² u;
// p = cos πx cos πy. Forcing f = ρ (∇u) u − μ Δu + ∇p.
Vector2d u_exact(const Vector2d& x) {
  return {std::sin(pi * x[0]) * std::cos(pi * x[1]), -std::cos(pi * x[0]) * std::sin(pi * x[1])};
}
Matrix2d grad_u_exact(const Vector2d& x) {
  const double sx = std::sin(pi * x[0]), cx = std::cos(pi * x[0]);
  const double sy = std::sin(pi * x[1]), cy = std::cos(pi * x[1]);
  Matrix2d g;
  g << pi * cx * cy, -pi * sx * sy, pi * sx * sy, -pi * cx * cy;
  return g;
}
double p_exact(const Vector2d& x) { return std::cos(pi * x[0]) * std::cos(pi * x[1]); }
Vector2d grad_p_exact(const Vector2d& x) {
  return {-pi * std::sin(pi * x[0]) * std::cos(pi * x[1]), -pi * std::cos(pi * x[0]) * std::sin(pi * x[1])};
}

struct Rates {
  std::vector<double> u_l2, u_h1, p_l2;
};

double order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }

Rates steady_convergence(bool convection) {
  const physics::FluidProperties fluid{1.0, 0.05};
  Rates r;
  for (int n : {6, 12, 24, 48}) {
    testsupport::FlowProblem fp(testsupport::rectangle_mesh(n, n, 0, 0, 1, 1, 0.15), fluid);
    fp.ns.set_convection(convection);
    fp.ns.set_body_force([&](const Vector2d& x, double) -> Vector2d {
      Vector2d f = 2 * pi * pi * fluid.viscosity * u_exact(x) + grad_p_exact(x);
      if (convection) f += fluid.density * grad_u_exact(x) * u_exact(x);
      return f;
    });
    fp.set_dirichlet(u_exact, p_exact);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(fp.layout.total());
    fem::NewtonSolver newton({1e-12, 1e-12, 20});
    const auto rep = newton.solve(x, fp.J, fp.assembler());
    EXPECT_TRUE(rep.converged) << rep.reason;
    const auto e = physics::flow_errors(fp.space, x, {u_exact, grad_u_exact, p_exact});
    r.u_l2.push_back(e.u_l2), r.u_h1.push_back(e.u_h1), r.p_l2.push_back(e.p_l2);
  }
  return r;
}

void expect_orders(const Rates& r, const char* what) {
  for (std::size_t k = 1; k < r.u_l2.size(); ++k) {
    const double ou = order(r.u_l2[k - 1], r.u_l2[k]), oh = order(r.u_h1[k - 1], r.u_h1[k]),
                 op = order(r.p_l2[k - 1], r.p_l2[k]);
    std::printf("%s level %zu: |u|L2 %.3e (order %.2f)  |u|H1 %.3e (%.2f)  |p|L2 %.3e (%.2f)\n", what, k,
                r.u_l2[k], ou, r.u_h1[k], oh, r.p_l2[k], op);
    EXPECT_GE(ou, 2.85) << what << " velocity L2 order, level " << k;
    EXPECT_GE(oh, 1.85) << what << " velocity H1 order, level " << k;
    EXPECT_GE(op, 1.85) << what << " pressure L2 order, level " << k;
  }
}

}  // namespace

namespace {
// max |J − J_fd| / max |J| at a random state on a curved mesh, moving, BDF2.
double jacobian_error(bool supg) {
  const physics::FluidProperties fluid{1.3, 0.07, supg};
  testsupport::FlowProblem fp(testsupport::rectangle_mesh(2, 3, 0, 0, 1, 1.5, 0.2), fluid);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> uni(-1, 1);
  const int n = fp.layout.total();
  Eigen::VectorXd x(n), xn(n), xnn(n);
  for (int i = 0; i < n; ++i) x[i] = uni(gen), xn[i] = uni(gen), xnn[i] = uni(gen);
  physics::TimeLevels tl;
  tl.steady = false;
  tl.dt = 0.1;
  tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, 0.1, 0.07);
  tl.previous = &xn;
  tl.before_previous = &xnn;
  fp.ns.set_time_levels(tl);
  fp.ns.set_body_force([](const Vector2d& p, double) { return Vector2d(p[1], -p[0]); });
  Eigen::VectorXd w(2 * fp.mesh.num_nodes());  // a moving mesh: the ALE convection u − w
  for (int i = 0; i < w.size(); ++i) w[i] = uni(gen);
  fp.ns.set_mesh_velocity(&w);

  Eigen::VectorXd F(n), Fp(n), Fm(n);
  fp.J.set_zero();
  F.setZero();
  fp.ns.add(x, F, &fp.J);
  double max_err = 0, max_entry = 0;
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h, xm[j] -= h;
    Fp.setZero(), Fm.setZero();
    fp.ns.add(xp, Fp, nullptr);
    fp.ns.add(xm, Fm, nullptr);
    const Eigen::VectorXd col = (Fp - Fm) / (2 * h);
    for (int i = 0; i < n; ++i) {
      double Jij = 0;
      try {
        Jij = fp.J.values()[fp.J.position(i, j)];
      } catch (const std::logic_error&) {
        EXPECT_EQ(col[i], 0.0) << "nonzero derivative outside the sparsity pattern at " << i << "," << j;
      }
      max_err = std::max(max_err, std::abs(Jij - col[i]));
      max_entry = std::max(max_entry, std::abs(col[i]));
    }
  }
  std::printf("Jacobian vs central differences%s: max |J - J_fd| / max |J| = %.2e\n", supg ? " (SUPG)" : "",
              max_err / max_entry);
  return max_err / max_entry;
}
}  // namespace

TEST(NavierStokes, JacobianMatchesCentralDifferences) { EXPECT_LT(jacobian_error(false), 1e-6); }

TEST(NavierStokes, JacobianWithStreamlineStabilisationMatchesCentralDifferences) {
  EXPECT_LT(jacobian_error(true), 1e-6);
}

// SUPG weights the strong residual, Δu included: on Poiseuille flow, u = (1 − y², 0),
// p = −2μx, which the P2/P1 space holds exactly (straight cells), every term of it is
// zero, so the stabilised residual is zero at the exact solution to round-off. Without the
// viscous term in r it would be τ (β·∇v) ∇p, about 1e-3 of the Galerkin terms here. At a
// perturbed state the stabilisation is active (the residuals differ).
TEST(NavierStokes, StreamlineStabilisationVanishesOnAnExactSolution) {
  const double mu = 0.05;
  auto residual = [&](bool supg, double perturbation) {
    testsupport::FlowProblem fp(testsupport::rectangle_mesh(4, 4, 0, -1, 2, 1), {1.0, mu, supg});
    const int n = fp.layout.total();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    for (int node = 0; node < fp.mesh.num_nodes(); ++node) {
      const Vector2d p = fp.mesh.nodes[node];
      x[fp.space.velocity(node, 0)] = 1 - p[1] * p[1] + perturbation * std::sin(3 * p[0]) * (1 - p[1] * p[1]);
      if (fp.space.is_vertex(node)) x[fp.space.pressure(node)] = -2 * mu * p[0];
    }
    physics::TimeLevels tl;  // a step of a steady flow: ∂t u = 0
    tl.steady = false, tl.dt = 0.01, tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, 0.01, 0.01);
    tl.previous = &x, tl.before_previous = &x;
    fp.ns.set_time_levels(tl);
    Eigen::VectorXd F = Eigen::VectorXd::Zero(n);
    fp.ns.add(x, F, nullptr);
    // Rows of nodes off the boundary (there the integration-by-parts term is dropped).
    double fmax = 0;
    for (int node = 0; node < fp.mesh.num_nodes(); ++node) {
      const Vector2d p = fp.mesh.nodes[node];
      if (std::abs(p[0]) < 1e-12 || std::abs(p[0] - 2) < 1e-12 || std::abs(std::abs(p[1]) - 1) < 1e-12) continue;
      for (int i = 0; i < 2; ++i) fmax = std::max(fmax, std::abs(F[fp.space.velocity(node, i)]));
    }
    return fmax;
  };
  const double exact = residual(true, 0), galerkin = residual(false, 0.1), stabilised = residual(true, 0.1);
  std::printf("Poiseuille with SUPG: interior residual %.2e (perturbed: Galerkin %.3e, SUPG %.3e)\n", exact, galerkin,
              stabilised);
  EXPECT_LT(exact, 1e-13);
  EXPECT_GT(std::abs(stabilised - galerkin), 1e-3 * galerkin);
}

TEST(NavierStokes, SteadyStokesConvergenceOrders) { expect_orders(steady_convergence(false), "Stokes"); }

TEST(NavierStokes, SteadyNavierStokesConvergenceOrders) {
  expect_orders(steady_convergence(true), "Navier-Stokes");
}

// Temporal order: u = g(t) (y², x²), p = g(t) (x + y) lies in the P2/P1 space, so the
// spatial error vanishes and only the time discretisation error remains.
namespace {
void expect_time_order(fem::BdfOrder scheme, double min_order, const char* name) {
  std::vector<double> err;
  for (int steps : {40, 80, 160, 320}) err.push_back(testsupport::polynomial_flow_error(scheme, steps));
  for (std::size_t k = 1; k < err.size(); ++k) {
    const double o = order(err[k - 1], err[k]);
    std::printf("%s: steps %d  |u|L2 %.3e  order %.2f\n", name, 40 << k, err[k], o);
    EXPECT_GE(o, min_order) << name << " level " << k;
  }
}
}  // namespace

TEST(NavierStokes, BackwardEulerFirstOrderInTime) { expect_time_order(fem::BdfOrder::One, 0.9, "backward Euler"); }

TEST(NavierStokes, Bdf2SecondOrderInTime) { expect_time_order(fem::BdfOrder::Two, 1.85, "BDF2"); }

// SUPG is consistent, so BDF2 keeps its order with it.
TEST(NavierStokes, Bdf2WithStreamlineStabilisationSecondOrderInTime) {
  std::vector<double> err;
  for (int steps : {40, 80, 160, 320}) err.push_back(testsupport::polynomial_flow_error(fem::BdfOrder::Two, steps, {}, true));
  for (std::size_t k = 1; k < err.size(); ++k) {
    const double o = order(err[k - 1], err[k]);
    std::printf("BDF2 with SUPG: steps %d  |u|L2 %.3e  order %.2f\n", 40 << k, err[k], o);
    EXPECT_GE(o, 1.85) << "level " << k;
  }
}
