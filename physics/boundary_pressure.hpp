#pragma once
// A prescribed pressure on an open boundary: the traction (−pI + μ∇u) n = −p_b n, the
// do-nothing condition with the pressure level p_b(t) instead of 0. With pressure on both
// ends of a conduit, the flow is driven by p_in − p_out, and it can reverse: a valve closes
// under a diastolic back pressure and its leakage is a result, where a velocity inlet would
// prescribe it.
//
// Residual contribution: F_v += ∫_Γ p_b n·v ds over the facets of the given groups, on the
// current node positions. It does not depend on (u, p): no Jacobian entries.

#include "fem/residual_model.hpp"
#include "physics/boundary_facets.hpp"
#include "physics/taylor_hood_space.hpp"

#include <string>
#include <vector>

namespace valvefsi::physics {

class BoundaryPressure final : public fem::ResidualModel {
 public:
  // Throws std::out_of_range naming a group the mesh does not have.
  BoundaryPressure(const TaylorHoodSpace& space, const std::vector<std::string>& groups);
  void set_pressure(double p) { pressure_ = p; }  // p_b [Pa], for the coming assemblies
  double pressure() const { return pressure_; }

  void add_couplings(std::vector<std::vector<int>>&) const override {}
  void add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const override;

 private:
  const TaylorHoodSpace& space_;
  std::vector<BoundaryFacet> facets_;
  double pressure_ = 0;
};

}  // namespace valvefsi::physics
