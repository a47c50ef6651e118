#include "physics/boundary_facets_3d.hpp"

#include "fem/lagrange_triangle.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace valvefsi::physics {
namespace {

using Face = std::array<int, 3>;

Face sorted(Face f) {
  std::sort(f.begin(), f.end());
  return f;
}

// Each cell face (sorted vertices) and the cell's vertex off it: which side is the fluid's.
std::map<Face, int> faces_with_opposite_vertex(const mesh::TetMesh& m) {
  static constexpr int kFaces[4][4] = {{1, 2, 3, 0}, {0, 2, 3, 1}, {0, 1, 3, 2}, {0, 1, 2, 3}};
  std::map<Face, int> faces;
  for (const auto& c : m.cells)
    for (const auto& f : kFaces) faces[sorted({c[f[0]], c[f[1]], c[f[2]]})] = c[f[3]];
  return faces;
}

}  // namespace

std::vector<BoundaryFacet3> boundary_facets_3d(const mesh::TetMesh& m, const std::vector<std::string>& groups,
                                               const std::string& what) {
  const auto faces = faces_with_opposite_vertex(m);
  std::vector<BoundaryFacet3> out;
  for (const std::string& g : groups) {
    const int tag = m.tag(g);
    for (std::size_t k = 0; k < m.facets.size(); ++k) {
      if (m.facet_group[k] != tag) continue;
      auto f = m.facets[k];
      const auto at = faces.find(sorted({f[0], f[1], f[2]}));
      if (at == faces.end()) throw std::runtime_error(what + ": a facet of '" + g + "' is no cell's face");
      const Eigen::Vector3d& x0 = m.nodes[f[0]];
      const Eigen::Vector3d n = (m.nodes[f[1]] - x0).cross(m.nodes[f[2]] - x0);
      // Turned over (v1 <-> v2, and the mids with them) when it faces the cell.
      if (n.dot(m.nodes[at->second] - x0) > 0) f = {f[0], f[2], f[1], f[5], f[4], f[3]};
      out.push_back({f});
    }
  }
  return out;
}

FacetPoint3 facet_point(const mesh::TetMesh& m, const BoundaryFacet3& f, const Eigen::Vector2d& xi) {
  using fem::P2Triangle;
  const P2Triangle::Values N = P2Triangle::values(xi);
  const P2Triangle::Gradients G = P2Triangle::gradients(xi);
  Eigen::Matrix<double, 3, 2> dx = Eigen::Matrix<double, 3, 2>::Zero();
  for (int a = 0; a < 6; ++a) dx += m.nodes[f.nodes[a]] * G.row(a);
  return {N, dx.col(0).cross(dx.col(1))};
}

}  // namespace valvefsi::physics
