#include "mesh/point_locator.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>

namespace valvefsi::mesh {
namespace {

// Quadratic map x(ξ) of a 6-node triangle and its Jacobian (Gmsh node order).
void map(const std::array<Eigen::Vector2d, 6>& X, const Eigen::Vector2d& xi, Eigen::Vector2d& x,
         Eigen::Matrix2d& J) {
  const double l0 = 1 - xi[0] - xi[1], l1 = xi[0], l2 = xi[1];
  const double N[6] = {l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1), 4 * l0 * l1, 4 * l1 * l2, 4 * l2 * l0};
  const double dN[6][2] = {{-(4 * l0 - 1), -(4 * l0 - 1)}, {4 * l1 - 1, 0}, {0, 4 * l2 - 1},
                           {4 * (l0 - l1), -4 * l1}, {4 * l2, 4 * l1}, {-4 * l2, 4 * (l0 - l2)}};
  x.setZero();
  J.setZero();
  for (int a = 0; a < 6; ++a) {
    x += N[a] * X[a];
    J.col(0) += dN[a][0] * X[a];
    J.col(1) += dN[a][1] * X[a];
  }
}

}  // namespace

std::optional<CellPoint> locate(const Mesh& mesh, const Eigen::Vector2d& x) {
  constexpr double tol = 1e-9;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    std::array<Eigen::Vector2d, 6> X;
    Eigen::Vector2d lo = mesh.nodes[mesh.cells[c][0]], hi = lo;
    for (int a = 0; a < 6; ++a) {
      X[a] = mesh.nodes[mesh.cells[c][a]];
      lo = lo.cwiseMin(X[a]);
      hi = hi.cwiseMax(X[a]);
    }
    const double size = (hi - lo).maxCoeff();
    if ((x - lo).minCoeff() < -tol * size || (hi - x).minCoeff() < -tol * size) continue;
    // Start from the straight-sided inverse, then Newton on the quadratic map.
    Eigen::Matrix2d A;
    A.col(0) = X[1] - X[0];
    A.col(1) = X[2] - X[0];
    Eigen::Vector2d xi = A.inverse() * (x - X[0]);
    for (int it = 0; it < 20; ++it) {
      Eigen::Vector2d y;
      Eigen::Matrix2d J;
      map(X, xi, y, J);
      const Eigen::Vector2d d = J.inverse() * (x - y);
      xi += d;
      if (d.norm() < 1e-14) break;
    }
    const double rtol = 1e-8;
    if (xi[0] >= -rtol && xi[1] >= -rtol && xi[0] + xi[1] <= 1 + rtol) return CellPoint{c, xi};
  }
  return std::nullopt;
}

}  // namespace valvefsi::mesh
