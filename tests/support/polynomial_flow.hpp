#pragma once
// u = g(t) (y², x²), p = g(t) (x + y), g = 1 + sin 2t: divergence free, and inside the
// P2/P1 space at every instant (on straight-sided cells), so a discretisation with it as
// exact solution has no spatial error and shows its temporal order alone.

#include "physics/field_errors.hpp"

#include <Eigen/Core>

#include <cmath>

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

}  // namespace valvefsi::testsupport
