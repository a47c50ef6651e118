#include "physics/backflow_stabilisation.hpp"

#include "fem/quadrature.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace valvefsi::physics {

BackflowStabilisation::BackflowStabilisation(const TaylorHoodSpace& space, const std::vector<std::string>& groups,
                                             double density, double beta)
    : space_(space), density_(density), beta_(beta) {
  const mesh::Mesh& m = space.mesh();
  // Edge (sorted vertex pair) -> the third vertex of its cell; boundary edges have one cell.
  std::map<std::pair<int, int>, int> third;
  for (const auto& c : m.cells)
    for (int e = 0; e < 3; ++e) {
      const int a = c[e], b = c[(e + 1) % 3];
      third[{std::min(a, b), std::max(a, b)}] = c[(e + 2) % 3];
    }
  for (const auto& g : groups) {
    const int tag = m.tag(g);
    for (std::size_t f = 0; f < m.facets.size(); ++f) {
      if (m.facet_group[f] != tag) continue;
      const auto& fn = m.facets[f];
      const auto it = third.find({std::min(fn[0], fn[1]), std::max(fn[0], fn[1])});
      if (it == third.end()) throw std::runtime_error("backflow stabilisation: facet of '" + g + "' has no cell");
      facets_.push_back({{fn[0], fn[1], fn[2]}, it->second});
    }
  }
}

void BackflowStabilisation::add_couplings(std::vector<std::vector<int>>&) const {
  // A facet's velocity unknowns belong to one cell: the fluid's cell couplings hold them.
}

void BackflowStabilisation::add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  if (beta_ == 0) return;
  const mesh::Mesh& m = space_.mesh();
  const double c = beta_ * density_ / 2;
  for (const Facet& f : facets_) {
    const Eigen::Vector2d &x0 = m.nodes[f.nodes[0]], &x1 = m.nodes[f.nodes[1]], &xm = m.nodes[f.nodes[2]];
    const double side = (0.5 * (x0 + x1) - m.nodes[f.interior]).dot(Eigen::Vector2d(x1[1] - x0[1], x0[0] - x1[0]));
    int dof[3][2];
    Eigen::Matrix<double, 3, 2> U;
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 2; ++i) dof[a][i] = space_.velocity(f.nodes[a], i), U(a, i) = x[dof[a][i]];
    for (const auto& q : fem::line_rule(5)) {
      const double s = q.s;
      // P2 shape functions on the edge in the facet's node order v0, v1, mid.
      const Eigen::Vector3d N((1 - s) * (1 - 2 * s), s * (2 * s - 1), 4 * s * (1 - s));
      const Eigen::Vector2d dx = (4 * s - 3) * x0 + (4 * s - 1) * x1 + (4 - 8 * s) * xm;  // dx/ds
      Eigen::Vector2d n(dx[1], -dx[0]);  // |n| = |dx/ds|: carries the length element
      if (side < 0) n = -n;
      const Eigen::Vector2d u = U.transpose() * N;
      const double un = u.dot(n);  // (u·n̂) ds/ds-scaled
      if (un >= 0) continue;
      const double w = q.weight;
      for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 2; ++i) {
          F[dof[a][i]] -= w * c * un * u[i] * N[a];
          if (!J) continue;
          // d/du_{b,j} of un u_i = N_b (n_j u_i + un δ_ij)
          for (int b = 0; b < 3; ++b)
            for (int j = 0; j < 2; ++j)
              J->add(dof[a][i], dof[b][j], -w * c * N[a] * N[b] * (n[j] * u[i] + (i == j ? un : 0.0)));
        }
    }
  }
}

}  // namespace valvefsi::physics
