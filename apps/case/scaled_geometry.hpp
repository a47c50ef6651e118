#pragma once
// The generators' parameters as a case meshes them: every element size h_* multiplied by
// mesh.size_scale (the one knob of a mesh study). The case reader checks these, the runs mesh
// them.

#include "apps/case/case_config.hpp"

namespace valvefsi::cases {

mesh::ChannelCylinderGeometry scaled_channel_cylinder(const MeshConfig& m);
mesh::ValveChannelGeometry scaled_valve_channel(const MeshConfig& m);
mesh::BlockChannelGeometry scaled_block_channel(const MeshConfig& m);
mesh::BileafletChannelGeometry scaled_bileaflet_channel(const MeshConfig& m);

}  // namespace valvefsi::cases
