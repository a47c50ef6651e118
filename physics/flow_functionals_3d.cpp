#include "physics/flow_functionals_3d.hpp"

#include "fem/lagrange_tetrahedron.hpp"

namespace valvefsi::physics {

using fem::P2Tetrahedron;

Eigen::Vector3d boundary_reaction(const TaylorHoodSpace3& space, const Eigen::VectorXd& residual, int tag) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (int node : space.mesh().nodes_on(tag))
    for (int i = 0; i < 3; ++i) f[i] -= residual[space.velocity(node, i)];
  return f;
}

double pressure_at(const TaylorHoodSpace3& space, const Eigen::VectorXd& x, const mesh::TetPoint& at) {
  const auto psi = P2Tetrahedron::vertex_values(at.xi);
  const auto& cell = space.mesh().cells[at.cell];
  double p = 0;
  for (int b = 0; b < 4; ++b) p += psi[b] * x[space.pressure(cell[b])];
  return p;
}

std::optional<double> pressure_at(const TaylorHoodSpace3& space, const Eigen::VectorXd& x, const Eigen::Vector3d& point) {
  const auto at = mesh::locate(space.mesh(), point);
  if (!at) return std::nullopt;
  return pressure_at(space, x, *at);
}

}  // namespace valvefsi::physics
