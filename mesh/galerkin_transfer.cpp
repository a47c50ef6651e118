#include "mesh/galerkin_transfer.hpp"

#include "fem/lagrange_triangle.hpp"
#include "fem/threads.hpp"
#include "fem/quadrature.hpp"
#include "mesh/point_locator.hpp"
#include "mesh/quality.hpp"
#include "mesh/triangle_intersection.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace valvefsi::mesh {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;
using fem::P2Triangle;

// A cell whose mid nodes sit at their edges' midpoints is affine: its P2 functions are
// quadratic polynomials of x, and its inverse map is exact.
bool straight(const std::array<Eigen::Vector2d, 6>& X) {
  const double h = (X[1] - X[0]).norm() + (X[2] - X[1]).norm() + (X[0] - X[2]).norm();
  const double tol = 1e-12 * h;
  return (X[3] - (X[0] + X[1]) / 2).norm() < tol && (X[4] - (X[1] + X[2]) / 2).norm() < tol &&
         (X[5] - (X[2] + X[0]) / 2).norm() < tol;
}

Eigen::Vector2d map_point(const std::array<Eigen::Vector2d, 6>& X, const Eigen::Vector2d& xi) {
  const auto N = P2Triangle::values(xi);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  for (int a = 0; a < 6; ++a) x += N[a] * X[a];
  return x;
}

// Degree 6: N_i N_j (degree 4) times det J (degree 2 on a curved cell) exactly.
constexpr int kCellRule = 6;
// Degree 4: the product of two quadratics on a supermesh piece.
constexpr int kPieceRule = 4;

// ∫ φ_i^to φ_j^from over the polygon `piece` of new cell t and old cell f (t straight).
void add_piece(const Mesh& from, int f, const Mesh& to, int t, const std::vector<Eigen::Vector2d>& piece,
               Triplets& out) {
  const auto Xt = cell_nodes(to, t);
  Eigen::Matrix2d A;
  A.col(0) = Xt[1] - Xt[0], A.col(1) = Xt[2] - Xt[0];
  const Eigen::Matrix2d Ainv = A.inverse();
  Eigen::Matrix<double, 6, 6> block = Eigen::Matrix<double, 6, 6>::Zero();
  for (std::size_t k = 1; k + 1 < piece.size(); ++k) {  // a fan: the polygon is convex
    const Eigen::Vector2d p0 = piece[0], e1 = piece[k] - p0, e2 = piece[k + 1] - p0;
    const double area2 = std::abs(e1[0] * e2[1] - e1[1] * e2[0]);
    for (const auto& q : fem::triangle_rule(kPieceRule)) {
      const Eigen::Vector2d x = p0 + q.xi[0] * e1 + q.xi[1] * e2;
      const auto Nt = P2Triangle::values(Ainv * (x - Xt[0]));
      const auto Nf = P2Triangle::values(reference_point(from, f, x));
      block += (q.weight * area2) * Nt * Nf.transpose();
    }
  }
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) out.emplace_back(to.cells[t][a], from.cells[f][b], block(a, b));
}

// New cell t integrated with its own rule, the old field located point by point.
double add_located(const PointLocator& locator, const Mesh& from, const Mesh& to, int t, Triplets& out) {
  const auto Xt = cell_nodes(to, t);
  double area = 0;
  for (const auto& q : fem::triangle_rule(kCellRule)) {
    const double w = q.weight * p2_jacobian_det(Xt, q.xi[0], q.xi[1]);
    const CellPoint at = locator.nearest(map_point(Xt, q.xi));
    const auto Nt = P2Triangle::values(q.xi), Nf = P2Triangle::values(at.xi);
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) out.emplace_back(to.cells[t][a], from.cells[at.cell][b], w * Nt[a] * Nf[b]);
    area += w;
  }
  return area;
}

Triangle vertices(const std::array<Eigen::Vector2d, 6>& X) { return {X[0], X[1], X[2]}; }

// The pieces of straight new cell t; false (nothing added) if the old cells do not cover it.
bool add_intersections(const PointLocator& locator, const Mesh& from, const Mesh& to, int t, Triplets& out,
                       int& pairs) {
  const auto Xt = cell_nodes(to, t);
  const Triangle tri = vertices(Xt);
  const Eigen::Vector2d lo = tri[0].cwiseMin(tri[1]).cwiseMin(tri[2]), hi = tri[0].cwiseMax(tri[1]).cwiseMax(tri[2]);
  const double area = std::abs(polygon_area({tri[0], tri[1], tri[2]}));
  Triplets mine;
  double covered = 0;
  int n = 0;
  for (int f : locator.cells_near(lo, hi)) {
    const auto piece = intersect(tri, vertices(cell_nodes(from, f)));
    if (piece.empty()) continue;
    covered += polygon_area(piece);
    add_piece(from, f, to, t, piece, mine);
    ++n;
  }
  if (std::abs(covered - area) > 1e-10 * area) return false;
  out.insert(out.end(), mine.begin(), mine.end());
  pairs += n;
  return true;
}

}  // namespace

Eigen::SparseMatrix<double> p2_mass_matrix(const Mesh& m) {
  Triplets t;
  t.reserve(static_cast<std::size_t>(m.num_cells()) * 36);
  for (int c = 0; c < m.num_cells(); ++c) {
    const auto X = cell_nodes(m, c);
    Eigen::Matrix<double, 6, 6> block = Eigen::Matrix<double, 6, 6>::Zero();
    for (const auto& q : fem::triangle_rule(kCellRule)) {
      const auto N = P2Triangle::values(q.xi);
      block += (q.weight * p2_jacobian_det(X, q.xi[0], q.xi[1])) * N * N.transpose();
    }
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) t.emplace_back(m.cells[c][a], m.cells[c][b], block(a, b));
  }
  Eigen::SparseMatrix<double> M(m.num_nodes(), m.num_nodes());
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

GalerkinTransfer::GalerkinTransfer(const Mesh& from, const Mesh& to) : mass_(p2_mass_matrix(to)) {
  const PointLocator locator(from);
  // The new cells in consecutive ranges, one per thread, each with its own triplets, joined in
  // cell order: the matrix (and its sums of duplicates) of the one-thread loop.
  const int parts = std::max(1, std::min(fem::thread_count(), to.num_cells() / 200));
  std::vector<Triplets> part(parts);
  std::vector<double> located_area(to.num_cells(), 0.0);
  std::vector<int> pairs(parts, 0), located(parts, 0);
  fem::for_each_range(to.num_cells(), parts, [&](int p, int begin, int end) {
    part[p].reserve(static_cast<std::size_t>(end - begin) * 36 * 8);
    for (int c = begin; c < end; ++c) {
      if (straight(cell_nodes(to, c)) && add_intersections(locator, from, to, c, part[p], pairs[p])) continue;
      located_area[c] = add_located(locator, from, to, c, part[p]);
      ++located[p];
    }
  });
  Triplets t;
  std::size_t total = 0;
  for (const auto& tp : part) total += tp.size();
  t.reserve(total);
  for (int p = 0; p < parts; ++p) {
    t.insert(t.end(), part[p].begin(), part[p].end());
    Triplets().swap(part[p]);
    stats_.cell_pairs += pairs[p], stats_.located_cells += located[p];
  }
  for (double a : located_area) stats_.located_area += a;
  mixed_.resize(to.num_nodes(), from.num_nodes());
  mixed_.setFromTriplets(t.begin(), t.end());
  solver_.compute(mass_);
  if (solver_.info() != Eigen::Success)
    throw std::logic_error("GalerkinTransfer: the P2 mass matrix of the new mesh is not positive definite");
}

Eigen::MatrixXd GalerkinTransfer::apply(const Eigen::MatrixXd& from_values) const {
  if (from_values.rows() != mixed_.cols())
    throw std::logic_error("GalerkinTransfer::apply: " + std::to_string(from_values.rows()) + " rows for a mesh of " +
                           std::to_string(mixed_.cols()) + " nodes");
  return solver_.solve(mixed_ * from_values);
}

}  // namespace valvefsi::mesh
