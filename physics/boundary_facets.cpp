#include "physics/boundary_facets.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace valvefsi::physics {

std::vector<BoundaryFacet> boundary_facets(const mesh::Mesh& m, const std::vector<std::string>& groups,
                                           const std::string& what) {
  // Edge (sorted vertex pair) -> the third vertex of its cell; boundary edges have one cell.
  std::map<std::pair<int, int>, int> third;
  for (const auto& c : m.cells)
    for (int e = 0; e < 3; ++e) {
      const int a = c[e], b = c[(e + 1) % 3];
      third[{std::min(a, b), std::max(a, b)}] = c[(e + 2) % 3];
    }
  std::vector<BoundaryFacet> out;
  for (const auto& g : groups) {
    const int tag = m.tag(g);
    for (std::size_t f = 0; f < m.facets.size(); ++f) {
      if (m.facet_group[f] != tag) continue;
      const auto& fn = m.facets[f];
      const auto it = third.find({std::min(fn[0], fn[1]), std::max(fn[0], fn[1])});
      if (it == third.end()) throw std::runtime_error(what + ": facet of '" + g + "' has no cell");
      out.push_back({{fn[0], fn[1], fn[2]}, it->second});
    }
  }
  return out;
}

FacetPoint facet_point(const mesh::Mesh& m, const BoundaryFacet& f, double s) {
  const Eigen::Vector2d &x0 = m.nodes[f.nodes[0]], &x1 = m.nodes[f.nodes[1]], &xm = m.nodes[f.nodes[2]];
  const double side = (0.5 * (x0 + x1) - m.nodes[f.interior]).dot(Eigen::Vector2d(x1[1] - x0[1], x0[0] - x1[0]));
  FacetPoint p;
  p.N = Eigen::Vector3d((1 - s) * (1 - 2 * s), s * (2 * s - 1), 4 * s * (1 - s));
  const Eigen::Vector2d dx = (4 * s - 3) * x0 + (4 * s - 1) * x1 + (4 - 8 * s) * xm;  // dx/ds
  p.n = Eigen::Vector2d(dx[1], -dx[0]);  // |n| = |dx/ds|: carries the length element
  if (side < 0) p.n = -p.n;
  return p;
}

}  // namespace valvefsi::physics
