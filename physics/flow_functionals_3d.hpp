#pragma once
// What a 3D flow gives its users: the force on a boundary by the volume (residual) form, and
// the pressure at a point.

#include "physics/taylor_hood_space_3d.hpp"

#include <Eigen/Core>

#include <optional>

namespace valvefsi::physics {

// The force of the fluid on the boundary group `tag` [N]: −Σ_{i∈Γ} R_u,i, the unreduced
// momentum residual (before Dirichlet rows replace it) at the group's nodes. For Taylor–Hood
// this consistent reaction is more accurate than a surface integral of σ·n on the same mesh.
Eigen::Vector3d boundary_reaction(const TaylorHoodSpace3& space, const Eigen::VectorXd& residual, int tag);

// p_h at a located point (mesh::locate), the P1 pressure of its cell.
double pressure_at(const TaylorHoodSpace3& space, const Eigen::VectorXd& x, const mesh::TetPoint& at);
// p_h at x, located first; nullopt if no cell holds x.
std::optional<double> pressure_at(const TaylorHoodSpace3& space, const Eigen::VectorXd& x, const Eigen::Vector3d& point);

}  // namespace valvefsi::physics
