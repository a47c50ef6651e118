#include "physics/backflow_stabilisation.hpp"

#include "fem/quadrature.hpp"

namespace valvefsi::physics {

BackflowStabilisation::BackflowStabilisation(const TaylorHoodSpace& space, const std::vector<std::string>& groups,
                                             double density, double beta)
    : space_(space), density_(density), beta_(beta),
      facets_(boundary_facets(space.mesh(), groups, "backflow stabilisation")) {}

void BackflowStabilisation::add_couplings(std::vector<std::vector<int>>&) const {
  // A facet's velocity unknowns belong to one cell: the fluid's cell couplings hold them.
}

void BackflowStabilisation::add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  if (beta_ == 0) return;
  const mesh::Mesh& m = space_.mesh();
  const double c = beta_ * density_ / 2;
  for (const BoundaryFacet& f : facets_) {
    int dof[3][2];
    Eigen::Matrix<double, 3, 2> U;
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 2; ++i) dof[a][i] = space_.velocity(f.nodes[a], i), U(a, i) = x[dof[a][i]];
    for (const auto& q : fem::line_rule(5)) {
      const auto [N, n] = facet_point(m, f, q.s);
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
