#pragma once
// Lagrange shape functions on the reference tetrahedron, node order as Gmsh's 10-node
// tetrahedron: vertices (0,0,0), (1,0,0), (0,1,0), (0,0,1), then the mid-edge nodes of the
// edges 0-1, 1-2, 2-0, 0-3, 2-3, 1-3 (kEdges). VTK's quadratic tetrahedron (cell type 24)
// numbers the last two the other way round. The same members as P2Triangle.

#include <Eigen/Core>

#include <array>

namespace valvefsi::fem {

struct P2Tetrahedron {
  static constexpr int dim = 3;
  static constexpr int num_nodes = 10;
  static constexpr int num_vertices = 4;
  using Point = Eigen::Matrix<double, dim, 1>;
  using Values = Eigen::Matrix<double, num_nodes, 1>;
  using Gradients = Eigen::Matrix<double, num_nodes, dim>;  // row a = ∇ξ N_a
  using VertexValues = Eigen::Matrix<double, num_vertices, 1>;
  using VertexGradients = Eigen::Matrix<double, num_vertices, dim>;
  // The vertices of mid-edge node 4 + e.
  static constexpr std::array<std::array<int, 2>, 6> kEdges = {{{0, 1}, {1, 2}, {2, 0}, {0, 3}, {2, 3}, {1, 3}}};

  static VertexValues vertex_values(const Point& xi) {
    return VertexValues(1 - xi[0] - xi[1] - xi[2], xi[0], xi[1], xi[2]);
  }
  static VertexGradients vertex_gradients() {
    VertexGradients g;
    g << -1, -1, -1, 1, 0, 0, 0, 1, 0, 0, 0, 1;
    return g;
  }

  static Values values(const Point& xi) {
    const VertexValues l = vertex_values(xi);
    Values n;
    for (int v = 0; v < 4; ++v) n[v] = l[v] * (2 * l[v] - 1);
    for (int e = 0; e < 6; ++e) n[4 + e] = 4 * l[kEdges[e][0]] * l[kEdges[e][1]];
    return n;
  }

  static Gradients gradients(const Point& xi) {
    const VertexValues l = vertex_values(xi);
    const VertexGradients d = vertex_gradients();
    Gradients g;
    for (int v = 0; v < 4; ++v) g.row(v) = (4 * l[v] - 1) * d.row(v);
    for (int e = 0; e < 6; ++e) {
      const int i = kEdges[e][0], j = kEdges[e][1];
      g.row(4 + e) = 4 * (l[i] * d.row(j) + l[j] * d.row(i));
    }
    return g;
  }

  // ∂²N_a/∂ξ_k∂ξ_l, constant: 4 ∇L_i ∇L_iᵀ at a vertex, 4 (∇L_i ∇L_jᵀ + ∇L_j ∇L_iᵀ) at edge i–j.
  static const std::array<Eigen::Matrix3d, num_nodes>& hessians() {
    static const std::array<Eigen::Matrix3d, num_nodes> h = [] {
      const VertexGradients d = vertex_gradients();
      std::array<Eigen::Matrix3d, num_nodes> r;
      for (int v = 0; v < 4; ++v) r[v] = 4 * d.row(v).transpose() * d.row(v);
      for (int e = 0; e < 6; ++e) {
        const int i = kEdges[e][0], j = kEdges[e][1];
        r[4 + e] = 4 * (d.row(i).transpose() * d.row(j) + d.row(j).transpose() * d.row(i));
      }
      return r;
    }();
    return h;
  }

  static Point node(int a) {
    static const double c[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    if (a < 4) return Point(c[a][0], c[a][1], c[a][2]);
    const auto& e = kEdges[a - 4];
    return 0.5 * (Point(c[e[0]][0], c[e[0]][1], c[e[0]][2]) + Point(c[e[1]][0], c[e[1]][1], c[e[1]][2]));
  }
};

}  // namespace valvefsi::fem
