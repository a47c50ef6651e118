#pragma once
// Lagrange shape functions on the reference triangle, node order as Gmsh/VTK:
// vertices (0,0), (1,0), (0,1), then the mid-edge nodes of edges 0-1, 1-2, 2-0.
// A 3D tetrahedron would be a second traits struct with the same members.

#include <Eigen/Core>

#include <array>

namespace valvefsi::fem {

struct P2Triangle {
  static constexpr int dim = 2;
  static constexpr int num_nodes = 6;         // quadratic (velocity and geometry) nodes
  static constexpr int num_vertices = 3;      // linear (pressure) nodes
  using Point = Eigen::Matrix<double, dim, 1>;
  using Values = Eigen::Matrix<double, num_nodes, 1>;
  using Gradients = Eigen::Matrix<double, num_nodes, dim>;  // row a = ∇ξ N_a
  using VertexValues = Eigen::Matrix<double, num_vertices, 1>;
  using VertexGradients = Eigen::Matrix<double, num_vertices, dim>;

  static Values values(const Point& xi) {
    const double l0 = 1 - xi[0] - xi[1], l1 = xi[0], l2 = xi[1];
    Values n;
    n << l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1), 4 * l0 * l1, 4 * l1 * l2,
        4 * l2 * l0;
    return n;
  }

  static Gradients gradients(const Point& xi) {
    const double l0 = 1 - xi[0] - xi[1], l1 = xi[0], l2 = xi[1];
    const Eigen::RowVector2d d0(-1, -1), d1(1, 0), d2(0, 1);
    Gradients g;
    g.row(0) = (4 * l0 - 1) * d0;
    g.row(1) = (4 * l1 - 1) * d1;
    g.row(2) = (4 * l2 - 1) * d2;
    g.row(3) = 4 * (l1 * d0 + l0 * d1);
    g.row(4) = 4 * (l2 * d1 + l1 * d2);
    g.row(5) = 4 * (l0 * d2 + l2 * d0);
    return g;
  }

  // Second derivatives ∂²N_a/∂ξ_k∂ξ_l, constant on the reference cell: 4 ∇L_i ∇L_iᵀ at a
  // vertex, 4 (∇L_i ∇L_jᵀ + ∇L_j ∇L_iᵀ) at the middle of edge i–j.
  static const std::array<Eigen::Matrix2d, num_nodes>& hessians() {
    static const std::array<Eigen::Matrix2d, num_nodes> h = [] {
      std::array<Eigen::Matrix2d, num_nodes> r;
      r[0] << 4, 4, 4, 4;
      r[1] << 4, 0, 0, 0;
      r[2] << 0, 0, 0, 4;
      r[3] << -8, -4, -4, 0;
      r[4] << 0, 4, 4, 0;
      r[5] << 0, -4, -4, -8;
      return r;
    }();
    return h;
  }
  static VertexValues vertex_values(const Point& xi) {
    return VertexValues(1 - xi[0] - xi[1], xi[0], xi[1]);
  }

  static VertexGradients vertex_gradients() {
    VertexGradients g;
    g << -1, -1, 1, 0, 0, 1;
    return g;
  }

  // Reference coordinates of node a (for interpolation tests and output).
  static Point node(int a) {
    static const double c[6][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
    return Point(c[a][0], c[a][1]);
  }
};

}  // namespace valvefsi::fem
