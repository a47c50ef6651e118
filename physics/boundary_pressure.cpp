#include "physics/boundary_pressure.hpp"

#include "fem/quadrature.hpp"

namespace valvefsi::physics {

BoundaryPressure::BoundaryPressure(const TaylorHoodSpace& space, const std::vector<std::string>& groups)
    : space_(space), facets_(boundary_facets(space.mesh(), groups, "boundary pressure")) {}

void BoundaryPressure::add(const Eigen::VectorXd&, Eigen::VectorXd& F, fem::CscMatrix*) const {
  if (pressure_ == 0) return;
  const mesh::Mesh& m = space_.mesh();
  for (const BoundaryFacet& f : facets_)
    for (const auto& q : fem::line_rule(3)) {
      const auto [N, n] = facet_point(m, f, q.s);
      for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 2; ++i) F[space_.velocity(f.nodes[a], i)] += q.weight * pressure_ * N[a] * n[i];
    }
}

}  // namespace valvefsi::physics
