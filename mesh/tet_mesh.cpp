#include "mesh/tet_mesh.hpp"

#include "fem/lagrange_tetrahedron.hpp"
#include "mesh/boundary_groups.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace valvefsi::mesh {

int TetMesh::tag(const std::string& name) const { return group_tag(*this, name); }

std::vector<int> TetMesh::nodes_on(int t) const { return group_nodes(*this, t); }

namespace {

// The P2 nodes of the box: the lattice of half cubes, (2n+1)^3 points; a vertex of cube corner
// (i, j, k) is lattice point (2i, 2j, 2k), an edge's middle the lattice point between.
struct HalfLattice {
  std::array<int, 3> m;  // points per direction, 2n + 1
  int at(const std::array<int, 3>& p) const { return p[0] + m[0] * (p[1] + m[1] * p[2]); }
};

double signed_volume6(const TetMesh& m, const std::array<int, 10>& c) {
  const Eigen::Vector3d a = m.nodes[c[1]] - m.nodes[c[0]], b = m.nodes[c[2]] - m.nodes[c[0]],
                        d = m.nodes[c[3]] - m.nodes[c[0]];
  return a.cross(b).dot(d);
}

// The boundary triangles of one cube face that lies on the box's side: the two halves of the
// face split along the diagonal through its corners `a` and `c` (what Kuhn's cells give).
void add_face(TetMesh& m, const HalfLattice& L, const std::array<int, 3>& a, const std::array<int, 3>& b,
              const std::array<int, 3>& c, const std::array<int, 3>& d, int tag) {
  const auto mid = [](const std::array<int, 3>& p, const std::array<int, 3>& q) {
    return std::array<int, 3>{(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2};
  };
  for (const auto& [p, q, r] : {std::array{a, b, c}, std::array{a, c, d}}) {
    m.facets.push_back({L.at(p), L.at(q), L.at(r), L.at(mid(p, q)), L.at(mid(q, r)), L.at(mid(r, p))});
    m.facet_group.push_back(tag);
  }
}

}  // namespace

TetMesh box_tet_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const std::array<int, 3>& n) {
  for (int d = 0; d < 3; ++d)
    if (n[d] < 1 || !(hi[d] > lo[d])) throw std::invalid_argument("box_tet_mesh: empty box or no cells");
  const HalfLattice L{{2 * n[0] + 1, 2 * n[1] + 1, 2 * n[2] + 1}};
  TetMesh m;
  m.nodes.resize(static_cast<std::size_t>(L.m[0] * L.m[1] * L.m[2]));
  for (int k = 0; k < L.m[2]; ++k)
    for (int j = 0; j < L.m[1]; ++j)
      for (int i = 0; i < L.m[0]; ++i)
        m.nodes[L.at({i, j, k})] = lo + Eigen::Vector3d(i * (hi[0] - lo[0]) / (L.m[0] - 1),
                                                       j * (hi[1] - lo[1]) / (L.m[1] - 1),
                                                       k * (hi[2] - lo[2]) / (L.m[2] - 1));
  // Kuhn: the six paths from corner 000 to 111 that raise one coordinate at a time.
  static constexpr std::array<std::array<int, 3>, 6> kPaths = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& path : kPaths) {
          std::array<std::array<int, 3>, 4> v;
          v[0] = {2 * i, 2 * j, 2 * k};
          for (int s = 0; s < 3; ++s) v[s + 1] = v[s], v[s + 1][path[s]] += 2;
          std::array<int, 10> c{};
          for (int a = 0; a < 4; ++a) c[a] = L.at(v[a]);
          for (int e = 0; e < 6; ++e) {
            const auto& p = v[fem::P2Tetrahedron::kEdges[e][0]];
            const auto& q = v[fem::P2Tetrahedron::kEdges[e][1]];
            c[4 + e] = L.at({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
          }
          // Positive orientation: swapping vertices 1 and 2 swaps the edges 0-1/2-0 and 2-3/1-3.
          if (signed_volume6(m, c) < 0) c = {c[0], c[2], c[1], c[3], c[6], c[5], c[4], c[7], c[9], c[8]};
          m.cells.push_back(c);
        }
  const char* names[3][2] = {{"x0", "x1"}, {"y0", "y1"}, {"z0", "z1"}};
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side) m.group_tags[names[d][side]] = 1 + 2 * d + side;
  // Each face of the box, cube by cube; the split diagonal of a cube face on the side is the one
  // through the corner nearest the origin (Kuhn's paths all start there).
  for (int d = 0; d < 3; ++d) {
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    for (int side = 0; side < 2; ++side)
      for (int b = 0; b < n[e2]; ++b)
        for (int a = 0; a < n[e1]; ++a) {
          std::array<int, 3> p{};
          p[d] = side * 2 * n[d], p[e1] = 2 * a, p[e2] = 2 * b;
          auto q = p, r = p, s = p;
          q[e1] += 2, r[e1] += 2, r[e2] += 2, s[e2] += 2;
          add_face(m, L, p, q, r, s, 1 + 2 * d + side);
        }
  }
  return m;
}

namespace {
// The reference point of `point` in cell c, by Newton on x(ξ) = point from the centroid;
// nullopt if it does not converge or lies outside the cell.
std::optional<Eigen::Vector3d> locate_in(const TetMesh& m, int c, const Eigen::Vector3d& point) {
  Eigen::Matrix<double, 10, 3> X;
  for (int a = 0; a < 10; ++a) X.row(a) = m.nodes[m.cells[c][a]].transpose();
  fem::P2Tetrahedron::Point xi(0.25, 0.25, 0.25);
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector3d r = X.transpose() * fem::P2Tetrahedron::values(xi) - point;
    const Eigen::Matrix3d J = X.transpose() * fem::P2Tetrahedron::gradients(xi);
    const Eigen::Vector3d d = J.lu().solve(r);
    xi -= d;
    if (d.norm() < 1e-13) break;
  }
  const double tol = 1e-10;
  if (!(xi.minCoeff() >= -tol && xi.sum() <= 1 + tol)) return std::nullopt;
  if ((X.transpose() * fem::P2Tetrahedron::values(xi) - point).norm() > 1e-10 * (1 + point.norm())) return std::nullopt;
  return xi;
}

}  // namespace

std::optional<TetPoint> locate(const TetMesh& m, const Eigen::Vector3d& point) {
  for (int c = 0; c < m.num_cells(); ++c) {
    Eigen::Vector3d lo = m.nodes[m.cells[c][0]], hi = lo;
    for (int a = 1; a < 10; ++a) lo = lo.cwiseMin(m.nodes[m.cells[c][a]]), hi = hi.cwiseMax(m.nodes[m.cells[c][a]]);
    const double pad = 1e-9 * (hi - lo).norm();
    if ((point.array() < lo.array() - pad).any() || (point.array() > hi.array() + pad).any()) continue;
    if (const auto xi = locate_in(m, c, point)) return TetPoint{c, *xi};
  }
  return std::nullopt;
}

void check_tet_cells(const TetMesh& m, const std::string& what) {
  using fem::P2Tetrahedron;
  std::array<P2Tetrahedron::Point, 11> at;  // the nodes' reference points, then the centroid
  at[0] = {0, 0, 0}, at[1] = {1, 0, 0}, at[2] = {0, 1, 0}, at[3] = {0, 0, 1};
  for (int e = 0; e < 6; ++e) at[4 + e] = 0.5 * (at[P2Tetrahedron::kEdges[e][0]] + at[P2Tetrahedron::kEdges[e][1]]);
  at[10] = {0.25, 0.25, 0.25};
  for (int c = 0; c < m.num_cells(); ++c) {
    Eigen::Matrix<double, 10, 3> X;
    for (int a = 0; a < 10; ++a) X.row(a) = m.nodes[m.cells[c][a]].transpose();
    for (const auto& xi : at) {
      const double det = (X.transpose() * P2Tetrahedron::gradients(xi)).determinant();
      if (det > 0) continue;
      const Eigen::Vector3d& v = m.nodes[m.cells[c][0]];
      char b[320];
      std::snprintf(b, sizeof b, ": cell %d is inverted (det J = %.3g at its reference point (%g, %g, %g); vertex 0 at (%g, %g, %g))",
                    c, det, xi[0], xi[1], xi[2], v[0], v[1], v[2]);
      throw std::runtime_error(what + b);
    }
  }
}

void straighten(TetMesh& m) {
  for (const auto& c : m.cells)
    for (int e = 0; e < 6; ++e)
      m.nodes[c[4 + e]] = 0.5 * (m.nodes[c[fem::P2Tetrahedron::kEdges[e][0]]] + m.nodes[c[fem::P2Tetrahedron::kEdges[e][1]]]);
}

}  // namespace valvefsi::mesh
