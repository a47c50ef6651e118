#include "physics/flow_functionals_3d.hpp"

#include "fem/lagrange_tetrahedron.hpp"

#include <Eigen/LU>

namespace valvefsi::physics {

using fem::P2Tetrahedron;

Eigen::Vector3d boundary_reaction(const TaylorHoodSpace3& space, const Eigen::VectorXd& residual, int tag) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (int node : space.mesh().nodes_on(tag))
    for (int i = 0; i < 3; ++i) f[i] -= residual[space.velocity(node, i)];
  return f;
}

namespace {

// The reference point of `point` in cell c, by Newton on x(ξ) = point from the centroid;
// nullopt if it does not converge or lies outside the cell.
std::optional<P2Tetrahedron::Point> locate(const mesh::TetMesh& m, int c, const Eigen::Vector3d& point) {
  Eigen::Matrix<double, 10, 3> X;
  for (int a = 0; a < 10; ++a) X.row(a) = m.nodes[m.cells[c][a]].transpose();
  P2Tetrahedron::Point xi(0.25, 0.25, 0.25);
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector3d r = X.transpose() * P2Tetrahedron::values(xi) - point;
    const Eigen::Matrix3d J = X.transpose() * P2Tetrahedron::gradients(xi);
    const Eigen::Vector3d d = J.lu().solve(r);
    xi -= d;
    if (d.norm() < 1e-13) break;
  }
  const double tol = 1e-10;
  if (!(xi.minCoeff() >= -tol && xi.sum() <= 1 + tol)) return std::nullopt;
  if ((X.transpose() * P2Tetrahedron::values(xi) - point).norm() > 1e-10 * (1 + point.norm())) return std::nullopt;
  return xi;
}

}  // namespace

std::optional<double> pressure_at(const TaylorHoodSpace3& space, const Eigen::VectorXd& x, const Eigen::Vector3d& point) {
  const auto& m = space.mesh();
  for (int c = 0; c < m.num_cells(); ++c) {
    Eigen::Vector3d lo = m.nodes[m.cells[c][0]], hi = lo;
    for (int a = 1; a < 10; ++a) lo = lo.cwiseMin(m.nodes[m.cells[c][a]]), hi = hi.cwiseMax(m.nodes[m.cells[c][a]]);
    const double pad = 1e-9 * (hi - lo).norm();
    if ((point.array() < lo.array() - pad).any() || (point.array() > hi.array() + pad).any()) continue;
    const auto xi = locate(m, c, point);
    if (!xi) continue;
    const auto psi = P2Tetrahedron::vertex_values(*xi);
    double p = 0;
    for (int b = 0; b < 4; ++b) p += psi[b] * x[space.pressure(m.cells[c][b])];
    return p;
  }
  return std::nullopt;
}

}  // namespace valvefsi::physics
