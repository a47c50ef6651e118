#pragma once
// Errors of a Taylor–Hood solution against a known exact solution, integrated with a
// high-order rule on the isoparametric cells: ||u − u_h||_L2, |u − u_h|_H1, ||p − p_h||_L2.

#include "physics/taylor_hood_space.hpp"

#include <Eigen/Core>

#include <functional>

namespace valvefsi::physics {

struct ExactFlow {
  std::function<Eigen::Vector2d(const Eigen::Vector2d&)> u;
  std::function<Eigen::Matrix2d(const Eigen::Vector2d&)> grad_u;  // (i,j) = ∂u_i/∂x_j
  std::function<double(const Eigen::Vector2d&)> p;
};

struct FlowErrors {
  double u_l2 = 0, u_h1 = 0, p_l2 = 0;
};

FlowErrors flow_errors(const TaylorHoodSpace& space, const Eigen::VectorXd& x, const ExactFlow& exact);

}  // namespace valvefsi::physics
