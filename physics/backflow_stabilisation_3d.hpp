#pragma once
// The directional do-nothing outlet of physics/backflow_stabilisation.hpp on tetrahedra: the
// traction β (ρ/2) min(u·n, 0) u on the facets of open boundaries, which removes the kinetic
// energy backflow would carry in. F_v −= ∫_Γ β (ρ/2) min(u·n, 0) u·v dA, exact Jacobian.

#include "fem/residual_model.hpp"
#include "physics/boundary_facets_3d.hpp"
#include "physics/taylor_hood_space_3d.hpp"

#include <string>
#include <vector>

namespace valvefsi::physics {

class BackflowStabilisation3 final : public fem::ResidualModel {
 public:
  // Throws std::out_of_range naming a group the mesh does not have.
  BackflowStabilisation3(const TaylorHoodSpace3& space, const std::vector<std::string>& groups, double density,
                         double beta);

  // A facet's velocity unknowns belong to one cell: the fluid's cell couplings hold them.
  void add_couplings(std::vector<std::vector<int>>&) const override {}
  void add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const override;

 private:
  const TaylorHoodSpace3& space_;
  double density_, beta_;
  std::vector<BoundaryFacet3> facets_;
};

}  // namespace valvefsi::physics
