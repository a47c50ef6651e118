#pragma once
// The generators' parameters as a case meshes them: every element size h_* multiplied by
// mesh.size_scale (the one knob of a mesh study). The case reader checks these, the runs mesh
// them.

#include "apps/case/case_config.hpp"
#include "mesh/cell_estimate.hpp"

namespace valvefsi::cases {

mesh::ChannelCylinderGeometry scaled_channel_cylinder(const MeshConfig& m);
ChannelCylinder3dParams scaled_channel_cylinder_3d(const MeshConfig& m);
// The 3D channel's cells, estimated as mesh/cell_estimate.hpp does in 2D (cell_limit.cpp).
mesh::CellEstimate estimate_cells(const ChannelCylinder3dParams& g);
mesh::ValveChannelGeometry scaled_valve_channel(const MeshConfig& m);
mesh::BlockChannelGeometry scaled_block_channel(const MeshConfig& m);
mesh::BileafletChannelGeometry scaled_bileaflet_channel(const MeshConfig& m);
// The sizes times size_scale: h_far, h_body, h_gap and wall_arc_angle. Not body_arc_angle: a
// hinged leaflet's rounded root leaves, near the open stop, a sliver of fluid a few µm wide
// between its root and the wall that only the root's own fine edges keep meshable (the
// valve_channel generator likewise keeps its root size t/16 at every size_scale).
mesh::ConduitWithBodies scaled_geometry(const MeshConfig& m);

}  // namespace valvefsi::cases
