#include "physics/flow_functionals.hpp"

#include "fem/lagrange_triangle.hpp"

namespace valvefsi::physics {

Eigen::Vector2d boundary_force(const TaylorHoodSpace& space, const Eigen::VectorXd& raw_residual,
                               const std::vector<int>& boundary_nodes) {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  for (int node : boundary_nodes)
    for (int i = 0; i < 2; ++i) f[i] -= raw_residual[space.velocity(node, i)];
  return f;
}

double pressure_at(const TaylorHoodSpace& space, const Eigen::VectorXd& x, const mesh::CellPoint& at) {
  const auto psi = fem::P2Triangle::vertex_values(at.xi);
  const auto& nodes = space.mesh().cells[at.cell];
  double p = 0;
  for (int b = 0; b < 3; ++b) p += psi[b] * x[space.pressure(nodes[b])];
  return p;
}

Eigen::Vector2d velocity_at(const TaylorHoodSpace& space, const Eigen::VectorXd& x, const mesh::CellPoint& at) {
  const auto N = fem::P2Triangle::values(at.xi);
  const auto& nodes = space.mesh().cells[at.cell];
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  for (int a = 0; a < 6; ++a)
    for (int i = 0; i < 2; ++i) u[i] += N[a] * x[space.velocity(nodes[a], i)];
  return u;
}

}  // namespace valvefsi::physics
