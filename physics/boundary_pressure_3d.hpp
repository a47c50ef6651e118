#pragma once
// A prescribed pressure on an open boundary of a tetrahedral mesh: the traction −p_b n
// (physics/boundary_pressure.hpp, in 3D). F_v += ∫_Γ p_b n·v dA over the facets of the groups;
// no Jacobian entries.

#include "fem/residual_model.hpp"
#include "physics/boundary_facets_3d.hpp"
#include "physics/taylor_hood_space_3d.hpp"

#include <string>
#include <vector>

namespace valvefsi::physics {

class BoundaryPressure3 final : public fem::ResidualModel {
 public:
  // Throws std::out_of_range naming a group the mesh does not have.
  BoundaryPressure3(const TaylorHoodSpace3& space, const std::vector<std::string>& groups);
  void set_pressure(double p) { pressure_ = p; }  // p_b [Pa], for the coming assemblies
  double pressure() const { return pressure_; }

  void add_couplings(std::vector<std::vector<int>>&) const override {}
  void add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const override;

 private:
  const TaylorHoodSpace3& space_;
  std::vector<BoundaryFacet3> facets_;
  double pressure_ = 0;
};

}  // namespace valvefsi::physics
