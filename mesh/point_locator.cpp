#include "mesh/point_locator.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>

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

void bounds(const Mesh& m, int c, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = hi = m.nodes[m.cells[c][0]];
  for (int a = 1; a < 6; ++a) {
    lo = lo.cwiseMin(m.nodes[m.cells[c][a]]);
    hi = hi.cwiseMax(m.nodes[m.cells[c][a]]);
  }
}

}  // namespace

PointLocator::PointLocator(const Mesh& mesh) : mesh_(mesh) {
  if (mesh.cells.empty()) return;
  Eigen::Vector2d lo = mesh.nodes[0], hi = lo;
  for (const auto& n : mesh.nodes) lo = lo.cwiseMin(n), hi = hi.cwiseMax(n);
  // About one cell per bucket.
  const Eigen::Vector2d ext = (hi - lo).cwiseMax(1e-300);
  const double per = std::sqrt(ext.prod() / mesh.num_cells());
  nx_ = std::clamp(static_cast<int>(ext[0] / per) + 1, 1, 4096);
  ny_ = std::clamp(static_cast<int>(ext[1] / per) + 1, 1, 4096);
  lo_ = lo;
  cell_size_ = ext.cwiseQuotient(Eigen::Vector2d(nx_, ny_));
  buckets_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  for (int c = 0; c < mesh.num_cells(); ++c) {
    Eigen::Vector2d a, b;
    bounds(mesh, c, a, b);
    const int i0 = std::clamp(static_cast<int>((a[0] - lo_[0]) / cell_size_[0]), 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>((b[0] - lo_[0]) / cell_size_[0]), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>((a[1] - lo_[1]) / cell_size_[1]), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>((b[1] - lo_[1]) / cell_size_[1]), 0, ny_ - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) buckets_[static_cast<std::size_t>(j) * nx_ + i].push_back(c);
  }
}

std::optional<CellPoint> PointLocator::try_cell(int c, const Eigen::Vector2d& x) const {
  constexpr double tol = 1e-9;
  Eigen::Vector2d lo, hi;
  bounds(mesh_, c, lo, hi);
  const double size = (hi - lo).maxCoeff();
  if ((x - lo).minCoeff() < -tol * size || (hi - x).minCoeff() < -tol * size) return std::nullopt;
  const Eigen::Vector2d xi = reference_point(mesh_, c, x);
  const double rtol = 1e-8;
  if (xi[0] >= -rtol && xi[1] >= -rtol && xi[0] + xi[1] <= 1 + rtol) return CellPoint{c, xi};
  return std::nullopt;
}

std::vector<int> PointLocator::cells_near(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const {
  std::vector<int> found;
  if (buckets_.empty()) return found;
  const Eigen::Vector2d a = (lo - lo_).cwiseQuotient(cell_size_), b = (hi - lo_).cwiseQuotient(cell_size_);
  const int i0 = std::clamp(static_cast<int>(std::floor(a[0])), 0, nx_ - 1);
  const int i1 = std::clamp(static_cast<int>(std::floor(b[0])), 0, nx_ - 1);
  const int j0 = std::clamp(static_cast<int>(std::floor(a[1])), 0, ny_ - 1);
  const int j1 = std::clamp(static_cast<int>(std::floor(b[1])), 0, ny_ - 1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const auto& bucket = buckets_[static_cast<std::size_t>(j) * nx_ + i];
      found.insert(found.end(), bucket.begin(), bucket.end());
    }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

std::optional<CellPoint> PointLocator::locate(const Eigen::Vector2d& x) const {
  if (buckets_.empty()) return std::nullopt;
  const Eigen::Vector2d r = (x - lo_).cwiseQuotient(cell_size_);
  // Points a hair outside the box (on the boundary) still map to the edge buckets.
  const int i = std::clamp(static_cast<int>(std::floor(r[0])), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor(r[1])), 0, ny_ - 1);
  for (int c : buckets_[static_cast<std::size_t>(j) * nx_ + i])
    if (auto p = try_cell(c, x)) return p;
  return std::nullopt;
}

CellPoint PointLocator::nearest(const Eigen::Vector2d& x, double* distance) const {
  if (auto p = locate(x)) {
    if (distance) *distance = 0;
    return *p;
  }
  const Eigen::Vector2d r = (x - lo_).cwiseQuotient(cell_size_);
  const int i = std::clamp(static_cast<int>(std::floor(r[0])), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor(r[1])), 0, ny_ - 1);
  CellPoint best;
  double best_d = INFINITY;
  for (int jj = std::max(0, j - 1); jj <= std::min(ny_ - 1, j + 1); ++jj)
    for (int ii = std::max(0, i - 1); ii <= std::min(nx_ - 1, i + 1); ++ii)
      for (int c : buckets_[static_cast<std::size_t>(jj) * nx_ + ii]) {
        std::array<Eigen::Vector2d, 6> X;
        for (int a = 0; a < 6; ++a) X[a] = mesh_.nodes[mesh_.cells[c][a]];
        Eigen::Matrix2d A;
        A.col(0) = X[1] - X[0];
        A.col(1) = X[2] - X[0];
        Eigen::Vector2d xi = A.inverse() * (x - X[0]);
        // Clamp into the reference triangle, then measure the distance of its image.
        xi = xi.cwiseMax(0.0);
        if (xi.sum() > 1) xi /= xi.sum();
        Eigen::Vector2d y;
        Eigen::Matrix2d J;
        map(X, xi, y, J);
        const double d = (y - x).norm();
        if (d < best_d) best_d = d, best = CellPoint{c, xi};
      }
  if (distance) *distance = best_d;
  return best;
}

Eigen::Vector2d reference_point(const Mesh& mesh, int c, const Eigen::Vector2d& x) {
  std::array<Eigen::Vector2d, 6> X;
  for (int a = 0; a < 6; ++a) X[a] = mesh.nodes[mesh.cells[c][a]];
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
  return xi;
}

std::optional<CellPoint> locate(const Mesh& mesh, const Eigen::Vector2d& x) { return PointLocator(mesh).locate(x); }

}  // namespace valvefsi::mesh
