#pragma once
// Quantities of interest of a Taylor–Hood flow solution.

#include "mesh/point_locator.hpp"
#include "physics/boundary_facets.hpp"
#include "physics/taylor_hood_space.hpp"

#include <Eigen/Core>

#include <vector>

namespace valvefsi::physics {

// Force of the fluid on a boundary [N per metre of depth in 2D], from the unreduced
// momentum residual R (assembled without Dirichlet rows): F = −Σ_{i ∈ nodes} R_u,i.
// This is the volume (test-function) form: the residual tested with a field equal to a
// unit vector on the boundary and zero elsewhere; it is exact for the discrete solution
// and more accurate than integrating σ·n over the curve.
Eigen::Vector2d boundary_force(const TaylorHoodSpace& space, const Eigen::VectorXd& raw_residual,
                               const std::vector<int>& boundary_nodes);

// Pressure [Pa] (P1) at a located point.
double pressure_at(const TaylorHoodSpace& space, const Eigen::VectorXd& x, const mesh::CellPoint& at);

// Velocity [m/s] (P2) at a located point.
Eigen::Vector2d velocity_at(const TaylorHoodSpace& space, const Eigen::VectorXd& x, const mesh::CellPoint& at);

// Volume flow rate out of boundary groups, Q = ∫ u·n ds [m²/s per metre of depth in 2D],
// on the current node positions (exact for P2 on straight facets: Gauss with 3 points).
class BoundaryFlowRate {
 public:
  BoundaryFlowRate(const TaylorHoodSpace& space, const std::vector<std::string>& groups)
      : space_(space), facets_(boundary_facets(space.mesh(), groups, "flow rate")) {}
  double operator()(const Eigen::VectorXd& x) const;
  double length() const;  // ∫ ds [m]

 private:
  const TaylorHoodSpace& space_;
  std::vector<BoundaryFacet> facets_;
};

}  // namespace valvefsi::physics
