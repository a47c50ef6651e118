#pragma once
// Moves a Taylor–Hood velocity field from one mesh to another of the same domain (after a
// remesh): every node of the new mesh is located in the old one and the old P2 field is
// evaluated there. The pressure is not transferred: incompressible flow determines it from
// the velocity, and the next solve recomputes it.

#include "physics/taylor_hood_space.hpp"

#include <Eigen/Core>

namespace valvefsi::physics {

struct TransferReport {
  int nodes = 0;
  int outside = 0;              // new nodes outside the old mesh (taken from the nearest cell)
  double max_outside_distance = 0;  // [m]
};

// Returns a vector laid out for `to` (pressure entries zero).
Eigen::VectorXd transfer_velocity(const TaylorHoodSpace& from, const Eigen::VectorXd& x_from, const TaylorHoodSpace& to,
                                  int to_size, TransferReport* report = nullptr);

}  // namespace valvefsi::physics
