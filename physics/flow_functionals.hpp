#pragma once
// Quantities of interest of a Taylor–Hood flow solution.

#include "mesh/point_locator.hpp"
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

}  // namespace valvefsi::physics
