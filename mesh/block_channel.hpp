#pragma once
// The finite-element version of the thesis's generic 1D coupling test (ch. VII.2,
// REFERENCE.md §2.1): a 2D channel [0, length] x [0, height] with a rectangular rigid block
// on the centre line that leaves a gap of `gap` above and below it. The block slides along x
// (a prismatic joint); the fluid driven through the channel must squeeze through the gaps,
// which couples the block's acceleration to the flow's as in eq. VII.12.
//
//   y=H  ______________________________________________
//       |                  gap                         |
//  inlet|             |‾‾‾‾‾‾‾‾‾‾‾‾|                    |outlet
//       |             |   block    | (centre x_c, H/2)  |
//       |             |____________|                    |
//       |_________________ gap ________________________|
//   y=0 x=0                                          x=length
//
// Gap fraction a = 2 gap / H (the 2D "area" ratio A_g/A), so eq. VII.14's K = (ρ_f/ρ_s)(1−a)/a.

#include "mesh/mesh.hpp"

namespace valvefsi::mesh {

struct BlockChannelGeometry {
  double length = 0.06;        // channel length [m]
  double height = 0.01;        // H [m]
  double block_length = 0.01;  // L_b along x [m]
  double gap = 0.001;          // gap above and below the block [m]
  double block_x = 0.03;       // x of the block's centre [m]
  double h_far = 0.001;        // element size away from the block [m]
  double h_gap = 0.0002;       // element size on the block and in the gaps [m] (capped at gap/3)
  bool operator==(const BlockChannelGeometry&) const = default;
};

// Checks the channel's parameters (not the block's): positive and finite, the element sizes
// at most height. Throws GeometryError (mesh/geometry_error.hpp) naming the parameter.
void check_block_channel(const BlockChannelGeometry& g);

// Meshes the fluid with 6-node triangles. Groups: "inlet" (x = 0), "outlet" (x = length),
// "wall" (y = 0 and y = H), "block"; surface "fluid". Throws std::runtime_error
// "block_channel: ..." naming the bad parameter (a block that touches a wall or an end).
Mesh mesh_block_channel(const BlockChannelGeometry& g);

}  // namespace valvefsi::mesh
