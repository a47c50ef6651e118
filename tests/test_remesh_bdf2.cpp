// BDF2 keeps its order through remeshes (issue 19): the polynomial flow of
// tests/support/polynomial_flow.hpp (in the P2/P1 space, so any error is the time
// discretisation's) is stepped on two non-nested meshes of the unit square in turn, switching
// every few steps, with both BDF levels carried over to the new mesh by the solution transfer.
// A transfer that lost the older level, or mixed the levels' meshes, would leave BDF2 first
// order (the test checks that it can: dropping the older level after each remesh, as a
// first-order restart would, is measured too).

#include "physics/field_errors.hpp"
#include "physics/solution_transfer.hpp"
#include "tests/support/flow_problem.hpp"
#include "tests/support/polynomial_flow.hpp"
#include "tests/support/square_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

using namespace valvefsi;
using namespace valvefsi::testsupport;

namespace {

enum class Levels { Both, CurrentOnly };

// ||u − u_h||_L2 at T = 1 after `steps` BDF2 steps, the mesh switched every `every` steps.
double remeshed_error(int steps, int every, mesh::TransferMethod method, Levels levels) {
  using P = PolynomialFlow;
  const physics::FluidProperties fluid{1.0, 0.1, false};
  const double T = 1.0, dt = T / steps;
  const mesh::Mesh meshes[2] = {rectangle_mesh(3, 3), rectangle_mesh(4, 4)};
  auto fp = std::make_unique<FlowProblem>(meshes[0], fluid);
  auto start = [&](FlowProblem& p) {
    p.ns.set_body_force([&](const Eigen::Vector2d& x, double t) -> Eigen::Vector2d { return P::force(fluid, x, t); });
  };
  start(*fp);
  Eigen::VectorXd xn = Eigen::VectorXd::Zero(fp->layout.total()), xnn, x;
  for (int node = 0; node < fp->mesh.num_nodes(); ++node) {
    const Eigen::Vector2d u = P::g(0) * P::U(fp->mesh.nodes[node]);
    xn[fp->space.velocity(node, 0)] = u[0], xn[fp->space.velocity(node, 1)] = u[1];
  }
  xnn = xn;
  fem::NewtonSolver newton({1e-13, 1e-13, 20});
  bool first_order_next = true;  // the first step, and a restarted history
  for (int k = 1; k <= steps; ++k) {
    if (k > 1 && (k - 1) % every == 0) {  // remesh before step k
      auto next = std::make_unique<FlowProblem>(meshes[((k - 1) / every) % 2], fluid);
      start(*next);
      const int n = next->layout.total();
      xn = physics::transfer_velocity(fp->space, xn, next->space, n, method);
      xnn = physics::transfer_velocity(fp->space, xnn, next->space, n, method);
      if (levels == Levels::CurrentOnly) xnn = xn, first_order_next = true;
      fp = std::move(next);
    }
    const double t = k * dt;
    physics::TimeLevels tl;
    tl.steady = false, tl.dt = dt, tl.time = t;
    tl.bdf = fem::bdf_coefficients(first_order_next ? fem::BdfOrder::One : fem::BdfOrder::Two, dt, dt);
    first_order_next = false;
    tl.previous = &xn, tl.before_previous = &xnn;
    fp->ns.set_time_levels(tl);
    fp->set_dirichlet([&](const Eigen::Vector2d& p) { return Eigen::Vector2d(P::g(t) * P::U(p)); },
                      [&](const Eigen::Vector2d& p) { return P::g(t) * P::P(p); });
    x = xn;
    const auto rep = newton.solve(x, fp->J, fp->assembler());
    EXPECT_TRUE(rep.converged) << rep.reason;
    xnn = xn, xn = x;
  }
  return physics::flow_errors(fp->space, x, P::at(T)).u_l2;
}

// Observed orders over Δt = 1/40 … 1/320 with a remesh every 5 steps (8 to 64 remeshes).
std::vector<double> orders(mesh::TransferMethod method, Levels levels, const char* name) {
  std::vector<double> e, o;
  for (int steps : {40, 80, 160, 320}) e.push_back(remeshed_error(steps, 5, method, levels));
  for (std::size_t k = 1; k < e.size(); ++k) {
    o.push_back(std::log2(e[k - 1] / e[k]));
    std::printf("[ measured ] %s: steps %d, %d remeshes, |u|L2 %.3e, order %.2f\n", name, 40 << k,
                (40 << k) / 5 - 1, e[k], o.back());
  }
  return o;
}

}  // namespace

TEST(RemeshedBdf2, ProjectionKeepsSecondOrderWithARemeshEveryFiveSteps) {
  for (double o : orders(mesh::TransferMethod::Projection, Levels::Both, "projection")) EXPECT_GE(o, 1.85);
}

TEST(RemeshedBdf2, DivergenceFreeProjectionKeepsSecondOrderWithARemeshEveryFiveSteps) {
  for (double o : orders(mesh::TransferMethod::DivergenceFreeProjection, Levels::Both, "divergence-free projection"))
    EXPECT_GE(o, 1.85);
}

TEST(RemeshedBdf2, InterpolationKeepsSecondOrderWithARemeshEveryFiveSteps) {
  // Both transfers are exact for the exact solution's part; what they move is the time error.
  for (double o : orders(mesh::TransferMethod::Interpolation, Levels::Both, "interpolation")) EXPECT_GE(o, 1.85);
}

TEST(RemeshedBdf2, DroppingTheOlderLevelAtEachRemeshCostsAnOrder) {
  // A first-order restart at every remesh: the number of restarts grows as 1/Δt, each adds an
  // O(Δt²) error, so the order tends to 1 (measured 0.65, 0.88, 1.00). The tests above could fail.
  const std::vector<double> o = orders(mesh::TransferMethod::Projection, Levels::CurrentOnly, "restart at each remesh");
  for (double v : o) EXPECT_LT(v, 1.5);
  EXPECT_NEAR(o.back(), 1.0, 0.2);
}
