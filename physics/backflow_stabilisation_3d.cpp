#include "physics/backflow_stabilisation_3d.hpp"

#include "fem/quadrature.hpp"

namespace valvefsi::physics {

BackflowStabilisation3::BackflowStabilisation3(const TaylorHoodSpace3& space, const std::vector<std::string>& groups,
                                               double density, double beta)
    : space_(space), density_(density), beta_(beta),
      facets_(boundary_facets_3d(space.mesh(), groups, "backflow stabilisation")) {}

void BackflowStabilisation3::add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  if (beta_ == 0) return;
  const double c = beta_ * density_ / 2;
  for (const BoundaryFacet3& f : facets_) {
    int dof[6][3];
    Eigen::Matrix<double, 6, 3> U;
    for (int a = 0; a < 6; ++a)
      for (int i = 0; i < 3; ++i) dof[a][i] = space_.velocity(f.nodes[a], i), U(a, i) = x[dof[a][i]];
    // The highest rule: min(u·n, 0) has a kink, no rule is exact across it.
    for (const auto& q : fem::triangle_rule(6)) {
      const FacetPoint3 p = facet_point(space_.mesh(), f, q.xi);
      const Eigen::Vector3d u = U.transpose() * p.N;
      const double un = u.dot(p.n);  // u·n̂ times the area element
      if (un >= 0) continue;
      for (int a = 0; a < 6; ++a)
        for (int i = 0; i < 3; ++i) {
          F[dof[a][i]] -= q.weight * c * un * u[i] * p.N[a];
          if (!J) continue;
          // d/du_{b,j} of un u_i = N_b (n_j u_i + un δ_ij)
          for (int b = 0; b < 6; ++b)
            for (int j = 0; j < 3; ++j)
              J->add(dof[a][i], dof[b][j], -q.weight * c * p.N[a] * p.N[b] * (p.n[j] * u[i] + (i == j ? un : 0.0)));
        }
    }
  }
}

}  // namespace valvefsi::physics
