#pragma once
// u = g(t) (y², x²), p = g(t) (x + y), g = 1 + sin 2t: divergence free, and inside the
// P2/P1 space at every instant (on straight-sided cells), so a discretisation with it as
// exact solution has no spatial error and shows its temporal order alone.

#include "physics/field_errors.hpp"
#include "flow_problem.hpp"
#include "square_mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <functional>

namespace valvefsi::testsupport {

struct PolynomialFlow {
  static double g(double t) { return 1 + std::sin(2 * t); }
  static double dg(double t) { return 2 * std::cos(2 * t); }
  static Eigen::Vector2d U(const Eigen::Vector2d& x) { return {x[1] * x[1], x[0] * x[0]}; }
  static double P(const Eigen::Vector2d& x) { return x[0] + x[1]; }
  static Eigen::Matrix2d gradU(const Eigen::Vector2d& x) {
    Eigen::Matrix2d G;
    G << 0, 2 * x[1], 2 * x[0], 0;
    return G;
  }
  // f = ρ g' U + ρ g² (∇U) U − μ g ΔU + g ∇P, with ΔU = (2, 2) and ∇P = (1, 1).
  static Eigen::Vector2d force(const physics::FluidProperties& fl, const Eigen::Vector2d& x, double t) {
    return fl.density * dg(t) * U(x) + fl.density * g(t) * g(t) * gradU(x) * U(x) -
           fl.viscosity * g(t) * Eigen::Vector2d(2, 2) + g(t) * Eigen::Vector2d(1, 1);
  }
  static physics::ExactFlow at(double t) {
    return {[t](const Eigen::Vector2d& p) { return Eigen::Vector2d(g(t) * U(p)); },
            [t](const Eigen::Vector2d& p) { return Eigen::Matrix2d(g(t) * gradU(p)); },
            [t](const Eigen::Vector2d& p) { return g(t) * P(p); }};
  }
};

// Node position on a moving mesh at time t (node index of rectangle_mesh(3, 3)).
using NodeMotion = std::function<Eigen::Vector2d(int node, double t)>;

// ||u − u_h||_L2 at T = 1 after `steps` steps of `scheme` (the first step backward Euler)
// on rectangle_mesh(3, 3), fixed or moved by `motion`, with or without SUPG. On a moving mesh the mesh velocity
// is the same BDF formula applied to the node positions.
inline double polynomial_flow_error(fem::BdfOrder scheme, int steps, const NodeMotion& motion = {}, bool supg = false) {
  using P = PolynomialFlow;
  const physics::FluidProperties fluid{1.0, 0.1, supg};
  const double T = 1.0, dt = T / steps;
  FlowProblem fp(rectangle_mesh(3, 3), fluid);
  fp.ns.set_body_force([&](const Eigen::Vector2d& x, double t) -> Eigen::Vector2d { return P::force(fluid, x, t); });
  auto position = [&](int node, double t) { return motion ? motion(node, t) : fp.mesh.nodes[node]; };
  const int n = fp.layout.total();
  Eigen::VectorXd x(n), xn = Eigen::VectorXd::Zero(n), xnn, w(2 * fp.mesh.num_nodes());
  for (int node = 0; node < fp.mesh.num_nodes(); ++node) {
    const Eigen::Vector2d pos = position(node, 0.0), u = P::g(0) * P::U(pos);
    xn[fp.space.velocity(node, 0)] = u[0], xn[fp.space.velocity(node, 1)] = u[1];
    if (fp.space.is_vertex(node)) xn[fp.space.pressure(node)] = P::g(0) * P::P(pos);
  }
  xnn = xn;
  fem::NewtonSolver newton({1e-13, 1e-13, 20});
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    physics::TimeLevels tl;
    tl.steady = false, tl.dt = dt, tl.time = t;
    tl.bdf = fem::bdf_coefficients(k == 1 ? fem::BdfOrder::One : scheme, dt, dt);
    tl.previous = &xn, tl.before_previous = &xnn;
    if (motion) {
      for (int i = 0; i < fp.mesh.num_nodes(); ++i) {
        const Eigen::Vector2d x1 = motion(i, t), x0 = motion(i, t - dt), xm = motion(i, t - 2 * dt);
        fp.mesh.nodes[i] = x1;
        w.segment<2>(2 * i) = (tl.bdf.a[0] * x1 + tl.bdf.a[1] * x0 + tl.bdf.a[2] * xm) / dt;
      }
      fp.ns.set_mesh_velocity(&w);
    }
    fp.ns.set_time_levels(tl);
    fp.set_dirichlet([&](const Eigen::Vector2d& p) { return Eigen::Vector2d(P::g(t) * P::U(p)); },
                     [&](const Eigen::Vector2d& p) { return P::g(t) * P::P(p); });
    x = xn;
    const auto rep = newton.solve(x, fp.J, fp.assembler());
    EXPECT_TRUE(rep.converged) << rep.reason;
    xnn = xn, xn = x;
  }
  return physics::flow_errors(fp.space, x, P::at(T)).u_l2;
}

}  // namespace valvefsi::testsupport
