#include "apps/case/scaled_geometry.hpp"

namespace valvefsi::cases {

mesh::ChannelCylinderGeometry scaled_channel_cylinder(const MeshConfig& m) {
  auto g = m.channel_cylinder;
  g.h_far *= m.size_scale, g.h_cylinder *= m.size_scale, g.h_wake *= m.size_scale;
  return g;
}

ChannelCylinder3dParams scaled_channel_cylinder_3d(const MeshConfig& m) {
  auto g = m.channel_cylinder_3d;
  g.h_far *= m.size_scale, g.h_cylinder *= m.size_scale;
  return g;
}

mesh::ValveChannelGeometry scaled_valve_channel(const MeshConfig& m) {
  auto g = m.valve_channel;
  g.h_far *= m.size_scale, g.h_leaflet *= m.size_scale, g.h_gap *= m.size_scale, g.h_sinus *= m.size_scale;
  return g;
}

mesh::BlockChannelGeometry scaled_block_channel(const MeshConfig& m) {
  auto g = m.block_channel;
  g.h_far *= m.size_scale, g.h_gap *= m.size_scale;
  return g;
}

mesh::BileafletChannelGeometry scaled_bileaflet_channel(const MeshConfig& m) {
  auto g = m.bileaflet_channel;
  g.h_far *= m.size_scale, g.h_leaflet *= m.size_scale, g.h_gap *= m.size_scale, g.h_housing *= m.size_scale;
  return g;
}

mesh::ConduitWithBodies scaled_geometry(const MeshConfig& m) {
  auto g = m.geometry;
  g.h_far *= m.size_scale, g.h_body *= m.size_scale, g.h_gap *= m.size_scale;
  g.wall_arc_angle *= m.size_scale;  // body_arc_angle is not scaled: see the header
  return g;
}

}  // namespace valvefsi::cases
