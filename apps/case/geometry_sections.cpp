// The generated mesh's geometry, checked when the case is read, so that Gmsh is never handed
// parameters it aborts on (mesh/geometry_error.hpp): each generator's own check, first on the
// keys as given (a failure names the key), then with the element sizes times mesh.size_scale
// (a failure names size_scale).
#include "apps/case/case_sections.hpp"
#include "apps/case/scaled_geometry.hpp"

#include "mesh/geometry_error.hpp"

namespace valvefsi::cases::detail {
namespace {

// `table` is the generator's table, or nullptr when the case has none (its defaults).
template <class G>
void check_as_given_and_scaled(const Scope& mesh_scope, const Scope* table, const std::string& table_name,
                               const G& given, const G& scaled, double size_scale, void (*check)(const G&)) {
  try {
    check(given);
  } catch (const mesh::GeometryError& e) {
    if (table) table->fail(e.parameter(), e.reason());
    mesh_scope.fail(table_name + "." + e.parameter(), e.reason());
  }
  try {
    check(scaled);
  } catch (const mesh::GeometryError& e) {
    mesh_scope.fail("size_scale", "size_scale x " + table_name + "." + e.parameter() + " " + e.reason() +
                                      " (size_scale = " + fmt(size_scale) + ")");
  }
}

// The 3D channel's cross-section at any z is the 2D channel's geometry: the same rules hold
// (the cylinder strictly inside, h_cylinder <= radius, sizes within the height).
void check_channel_cylinder_3d(const ChannelCylinder3dParams& g) {
  mesh::ChannelCylinderGeometry section;
  section.length = g.length, section.height = g.height, section.center = g.center, section.radius = g.radius;
  section.h_far = g.h_far, section.h_cylinder = g.h_cylinder, section.h_wake = g.h_far;
  section.wake_length = 0, section.refine_distance = g.refine_distance;
  mesh::check_channel_cylinder(section);
}

}  // namespace

void check_generated_geometry(const Scope& mesh_scope, const Scope* table, const CaseConfig& c) {
  const MeshConfig& m = c.mesh;
  const double k = m.size_scale;
  switch (m.source) {
    case MeshSource::ChannelCylinder:
      return check_as_given_and_scaled(mesh_scope, table, "channel_cylinder", m.channel_cylinder,
                                       scaled_channel_cylinder(m), k, &mesh::check_channel_cylinder);
    case MeshSource::ValveChannel:
      return check_as_given_and_scaled(mesh_scope, table, "valve_channel", m.valve_channel, scaled_valve_channel(m), k,
                                       &mesh::check_valve_channel);
    case MeshSource::BlockChannel:
      return check_as_given_and_scaled(mesh_scope, table, "block_channel", m.block_channel, scaled_block_channel(m), k,
                                       &mesh::check_block_channel);
    case MeshSource::BileafletChannel:
      return check_as_given_and_scaled(mesh_scope, table, "bileaflet_channel", m.bileaflet_channel,
                                       scaled_bileaflet_channel(m), k, &mesh::check_bileaflet_conduit);
    case MeshSource::Geometry:
      return check_as_given_and_scaled(mesh_scope, table, "geometry", m.geometry, scaled_geometry(m), k,
                                       &mesh::check_conduit_sizes);
    case MeshSource::ChannelCylinder3d:
      return check_as_given_and_scaled(mesh_scope, table, "channel_cylinder_3d", m.channel_cylinder_3d,
                                       scaled_channel_cylinder_3d(m), k, &check_channel_cylinder_3d);
    case MeshSource::File:
      return;
  }
}

}  // namespace valvefsi::cases::detail
