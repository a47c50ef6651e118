#include "physics/boundary_pressure_3d.hpp"

#include "fem/quadrature.hpp"

namespace valvefsi::physics {

BoundaryPressure3::BoundaryPressure3(const TaylorHoodSpace3& space, const std::vector<std::string>& groups)
    : space_(space), facets_(boundary_facets_3d(space.mesh(), groups, "boundary pressure")) {}

void BoundaryPressure3::add(const Eigen::VectorXd&, Eigen::VectorXd& F, fem::CscMatrix*) const {
  if (pressure_ == 0) return;
  // N n is of degree 4 on a curved facet: N and the scaled normal are both quadratic.
  for (const BoundaryFacet3& f : facets_)
    for (const auto& q : fem::triangle_rule(4)) {
      const FacetPoint3 p = facet_point(space_.mesh(), f, q.xi);
      for (int a = 0; a < 6; ++a)
        for (int i = 0; i < 3; ++i) F[space_.velocity(f.nodes[a], i)] += q.weight * pressure_ * p.N[a] * p.n[i];
    }
}

}  // namespace valvefsi::physics
