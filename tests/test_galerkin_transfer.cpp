// The L2 projection between meshes (mesh/galerkin_transfer): exact where it must be (a field
// the new space holds, between non-nested straight-sided meshes), conservative (∫u), and of
// the projection's order (h³ in L2) where the boundary is curved.

#include "fem/lagrange_triangle.hpp"
#include "fem/quadrature.hpp"
#include "mesh/block_channel.hpp"
#include "mesh/channel_cylinder.hpp"
#include "mesh/galerkin_transfer.hpp"
#include "mesh/quality.hpp"
#include "mesh/triangle_intersection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace valvefsi::mesh;
using Eigen::Vector2d;

namespace {

using Field = std::function<double(const Vector2d&)>;

Eigen::VectorXd nodal(const Mesh& m, const Field& f) {
  Eigen::VectorXd v(m.num_nodes());
  for (int i = 0; i < m.num_nodes(); ++i) v[i] = f(m.nodes[i]);
  return v;
}

// ‖u_h − f‖ in L2 over the mesh, with the isoparametric map.
double l2_error(const Mesh& m, const Eigen::VectorXd& u, const Field& f) {
  double e = 0;
  for (int c = 0; c < m.num_cells(); ++c) {
    const auto X = cell_nodes(m, c);
    for (const auto& q : valvefsi::fem::triangle_rule(6)) {
      const auto N = valvefsi::fem::P2Triangle::values(q.xi);
      Vector2d x = Vector2d::Zero();
      double uh = 0;
      for (int a = 0; a < 6; ++a) x += N[a] * X[a], uh += N[a] * u[m.cells[c][a]];
      e += q.weight * p2_jacobian_det(X, q.xi[0], q.xi[1]) * std::pow(uh - f(x), 2);
    }
  }
  return std::sqrt(e);
}

Mesh block(double h) {
  BlockChannelGeometry g;
  g.h_far = h, g.h_gap = h / 2;
  return mesh_block_channel(g);
}

Mesh cylinder(double h) {
  ChannelCylinderGeometry g;
  g.h_far = h, g.h_wake = h, g.h_cylinder = h / 3;
  return mesh_channel_cylinder(g);
}

}  // namespace

TEST(TriangleIntersection, AreasOfOverlapTouchAndContainment) {
  const Triangle a{Vector2d(0, 0), Vector2d(1, 0), Vector2d(0, 1)};
  // The same triangle reversed: the whole of it.
  EXPECT_NEAR(polygon_area(intersect(a, {a[0], a[2], a[1]})), 0.5, 1e-15);
  // Shifted by half along x: a triangle of legs 1/2.
  const Triangle b{Vector2d(0.5, 0), Vector2d(1.5, 0), Vector2d(0.5, 1)};
  EXPECT_NEAR(polygon_area(intersect(a, b)), 0.125, 1e-15);
  // Sharing only the edge x + y = 1: nothing.
  const Triangle c{Vector2d(1, 0), Vector2d(1, 1), Vector2d(0, 1)};
  EXPECT_TRUE(intersect(a, c).empty());
  // A small triangle inside: itself.
  const Triangle d{Vector2d(0.1, 0.1), Vector2d(0.2, 0.1), Vector2d(0.1, 0.2)};
  EXPECT_NEAR(polygon_area(intersect(a, d)), 0.005, 1e-16);
  // The hexagon of a triangle and its point reflection through the centroid: 2/3 of it.
  const Vector2d g(1.0 / 3, 1.0 / 3);
  const Triangle r{2 * g - a[0], 2 * g - a[1], 2 * g - a[2]};
  const auto hex = intersect(a, r);
  EXPECT_EQ(hex.size(), 6u);
  EXPECT_NEAR(polygon_area(hex), 0.5 * 2.0 / 3, 1e-15);
}

TEST(GalerkinTransfer, AQuadraticIsReproducedBetweenNonNestedStraightMeshesAndTheIntegralIsKept) {
  const Mesh from = block(0.0011), to = block(0.0007);
  const GalerkinTransfer transfer(from, to);
  EXPECT_EQ(transfer.stats().located_cells, 0);  // every new cell by its intersections
  EXPECT_GT(transfer.stats().cell_pairs, 3 * to.num_cells());
  const Field q = [](const Vector2d& x) { return 1 + 300 * x[0] - 2e4 * x[0] * x[1] + 5e4 * x[1] * x[1]; };
  const Eigen::VectorXd u = transfer.apply(nodal(from, q));
  EXPECT_LT((u - nodal(to, q)).lpNorm<Eigen::Infinity>(), 1e-10 * nodal(to, q).lpNorm<Eigen::Infinity>());
  // A rough field (random nodal values) has its integral kept: 1ᵀ M_to u_to = ∫ u_from.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::VectorXd r(from.num_nodes());
  for (auto& v : r) v = U(rng);
  const Eigen::VectorXd ones_to = Eigen::VectorXd::Ones(to.num_nodes()), ones_from = Eigen::VectorXd::Ones(from.num_nodes());
  const Eigen::VectorXd r_to = transfer.apply(r);
  const double before = ones_from.dot(p2_mass_matrix(from) * r), after = ones_to.dot(transfer.mass() * r_to);
  EXPECT_NEAR(after, before, 1e-12 * p2_mass_matrix(from).sum());
}

TEST(GalerkinTransfer, OnACurvedBoundaryTheErrorIsOfTheProjectionsOrder) {
  // sin/cos field projected from a mesh onto a non-nested one of about the same size, at two
  // resolutions: the L2 error falls as h³ (P2), with the new cells on the cylinder located.
  const Field f = [](const Vector2d& x) { return std::sin(6 * x[0]) * std::cos(9 * x[1]); };
  double err[2];
  for (int k = 0; k < 2; ++k) {
    const double h = 0.08 / (1 << k);
    const Mesh from = cylinder(h), to = cylinder(0.77 * h);
    const GalerkinTransfer transfer(from, to);
    EXPECT_GT(transfer.stats().located_cells, 0);
    err[k] = l2_error(to, transfer.apply(nodal(from, f)), f);
  }
  const double order = std::log2(err[0] / err[1]);
  EXPECT_GT(order, 2.6) << err[0] << " " << err[1];
  EXPECT_LT(order, 3.6) << err[0] << " " << err[1];
}
