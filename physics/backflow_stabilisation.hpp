#pragma once
// Directional do-nothing outlet (backflow stabilisation): on an open boundary the traction
// t = β (ρ/2) min(u·n, 0) u is prescribed instead of zero. Where the flow leaves (u·n ≥ 0)
// nothing changes; where it comes back in, the term removes the kinetic energy the
// convective flux would carry in, ρ/2 |u|² |u·n|, which is what makes the plain do-nothing
// condition blow up under backflow at moderate Reynolds numbers (Bazilevs et al. 2009;
// Moghadam et al. 2011, Comput. Mech. 48). β = 1 cancels that energy flux exactly.
//
// Residual contribution: F_v −= ∫_Γ β (ρ/2) min(u·n, 0) u·v ds over the facets of the
// given boundary groups, on the current (possibly moved) node positions, with the exact
// Jacobian (the kink at u·n = 0 is taken on the outflow side).

#include "fem/residual_model.hpp"
#include "physics/boundary_facets.hpp"
#include "physics/taylor_hood_space.hpp"

#include <string>
#include <vector>

namespace valvefsi::physics {

class BackflowStabilisation final : public fem::ResidualModel {
 public:
  // Throws std::out_of_range naming a group the mesh does not have.
  BackflowStabilisation(const TaylorHoodSpace& space, const std::vector<std::string>& groups, double density,
                        double beta = 1.0);

  void add_couplings(std::vector<std::vector<int>>& groups) const override;
  void add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const override;

 private:
  const TaylorHoodSpace& space_;
  double density_, beta_;
  std::vector<BoundaryFacet> facets_;
};

}  // namespace valvefsi::physics
