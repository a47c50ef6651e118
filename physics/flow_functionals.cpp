#include "physics/flow_functionals.hpp"

#include "fem/lagrange_triangle.hpp"
#include "fem/quadrature.hpp"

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

double BoundaryFlowRate::operator()(const Eigen::VectorXd& x) const {
  const mesh::Mesh& m = space_.mesh();
  double q = 0;
  for (const BoundaryFacet& f : facets_)
    for (const auto& qp : fem::line_rule(3)) {
      const auto [N, n] = facet_point(m, f, qp.s);
      for (int a = 0; a < 3; ++a)
        q += qp.weight * N[a] * (x[space_.velocity(f.nodes[a], 0)] * n[0] + x[space_.velocity(f.nodes[a], 1)] * n[1]);
    }
  return q;
}

double BoundaryFlowRate::length() const {
  double l = 0;
  for (const BoundaryFacet& f : facets_)
    for (const auto& qp : fem::line_rule(3)) l += qp.weight * facet_point(space_.mesh(), f, qp.s).n.norm();
  return l;
}

}  // namespace valvefsi::physics
