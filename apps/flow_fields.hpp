#pragma once
// One time step of a flow as ParaView output: DIR/fields_NNNNNN.vtu with the P2 velocity and
// the P1 pressure (interpolated to the mid-edge nodes) on the mesh as it is now (for a
// moving mesh: its current positions).

#include "physics/taylor_hood_space.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <string>

namespace valvefsi::app {

// Returns the file name written (relative to dir), for the .pvd collection.
std::string write_flow_fields(const std::filesystem::path& dir, int step, const physics::TaylorHoodSpace& space,
                              const Eigen::VectorXd& x);

}  // namespace valvefsi::app
