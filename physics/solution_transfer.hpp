#pragma once
// Moves a Taylor–Hood velocity field from one mesh to another of the same domain (after a
// remesh): either every node of the new mesh is located in the old one and the old P2 field
// evaluated there (interpolation), or the field is projected in L2 over the meshes'
// intersection (mesh/galerkin_transfer.hpp: exact for what the new space holds, ∫u kept).
// The pressure is not transferred: incompressible flow determines it from the velocity, and
// the next solve recomputes it.

#include "mesh/galerkin_transfer.hpp"
#include "physics/taylor_hood_space.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace valvefsi::physics {

struct TransferReport {
  int nodes = 0;
  int outside = 0;              // new nodes outside the old mesh (taken from the nearest cell)
  double max_outside_distance = 0;  // [m]
  int located_cells = 0;            // projection: new cells integrated by point location
};

// Returns a vector laid out for `to` (pressure entries zero). `open_groups`: the boundaries
// where no velocity is imposed, free in the divergence-free projection (the valve cases'
// zero-traction outlet is "outlet").
Eigen::VectorXd transfer_velocity(const TaylorHoodSpace& from, const Eigen::VectorXd& x_from, const TaylorHoodSpace& to,
                                  int to_size, mesh::TransferMethod method = mesh::TransferMethod::Interpolation,
                                  TransferReport* report = nullptr,
                                  const std::vector<std::string>& open_groups = {"outlet"});

}  // namespace valvefsi::physics
