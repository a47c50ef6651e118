#include "mesh/measure.hpp"

#include "mesh/quality.hpp"

namespace valvefsi::mesh {

double p2_area(const Mesh& m) {
  const double q[3][2] = {{1. / 6, 1. / 6}, {2. / 3, 1. / 6}, {1. / 6, 2. / 3}};
  double a = 0;
  for (int c = 0; c < m.num_cells(); ++c) {
    const auto x = cell_nodes(m, c);
    for (const auto& p : q) a += p2_jacobian_det(x, p[0], p[1]) / 6;
  }
  return a;
}

double p2_length(const Mesh& m, int tag) {
  const double gs[5] = {0.0469100770306680, 0.2307653449471585, 0.5, 0.7692346550528415, 0.9530899229693320};
  const double gw[5] = {0.1184634425280945, 0.2393143352496832, 0.2844444444444444, 0.2393143352496832,
                        0.1184634425280945};
  double len = 0;
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    if (m.facet_group[f] != tag) continue;
    const Eigen::Vector2d &v0 = m.nodes[m.facets[f][0]], &v1 = m.nodes[m.facets[f][1]], &mid = m.nodes[m.facets[f][2]];
    for (int k = 0; k < 5; ++k) {
      const double s = gs[k];
      len += gw[k] * ((4 * s - 3) * v0 + (4 * s - 1) * v1 + (4 - 8 * s) * mid).norm();
    }
  }
  return len;
}

}  // namespace valvefsi::mesh
