#include "apps/case_mesh.hpp"

#include "mesh/channel_cylinder.hpp"
#include "mesh/msh_reader.hpp"
#include "mesh/quality.hpp"

#include <set>

namespace valvefsi::app {
namespace {

// Order 1: keep the quadratic elements (P2 velocity needs the mid nodes) but put the mid
// nodes on the straight edges, i.e. straight-sided cells.
void straighten(mesh::Mesh& m) {
  static const int edge[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (const auto& c : m.cells)
    for (int e = 0; e < 3; ++e) m.nodes[c[3 + e]] = 0.5 * (m.nodes[c[edge[e][0]]] + m.nodes[c[edge[e][1]]]);
}

}  // namespace

mesh::ChannelCylinderGeometry scaled_channel_cylinder(const cases::MeshConfig& m) {
  auto g = m.channel_cylinder;
  g.h_far *= m.size_scale, g.h_cylinder *= m.size_scale, g.h_wake *= m.size_scale;
  return g;
}

mesh::ValveChannelGeometry scaled_valve_channel(const cases::MeshConfig& m) {
  auto g = m.valve_channel;
  g.h_far *= m.size_scale, g.h_leaflet *= m.size_scale, g.h_gap *= m.size_scale, g.h_sinus *= m.size_scale;
  return g;
}

mesh::BlockChannelGeometry scaled_block_channel(const cases::MeshConfig& m) {
  auto g = m.block_channel;
  g.h_far *= m.size_scale, g.h_gap *= m.size_scale;
  return g;
}

mesh::BileafletChannelGeometry scaled_bileaflet_channel(const cases::MeshConfig& m) {
  auto g = m.bileaflet_channel;
  g.h_far *= m.size_scale, g.h_leaflet *= m.size_scale, g.h_gap *= m.size_scale, g.h_housing *= m.size_scale;
  return g;
}

mesh::Mesh build_case_mesh(const cases::CaseConfig& config) {
  const std::string file = config.file.string();
  mesh::Mesh m;
  try {
    if (config.mesh.source == cases::MeshSource::File)
      m = mesh::read_msh(config.mesh.file);
    else if (config.mesh.source == cases::MeshSource::ValveChannel)
      m = mesh::mesh_valve_channel(scaled_valve_channel(config.mesh));
    else if (config.mesh.source == cases::MeshSource::BlockChannel)
      m = mesh::mesh_block_channel(scaled_block_channel(config.mesh));
    else if (config.mesh.source == cases::MeshSource::BileafletChannel)
      m = mesh::mesh_bileaflet_channel(scaled_bileaflet_channel(config.mesh));
    else
      m = mesh::mesh_channel_cylinder(scaled_channel_cylinder(config.mesh));
  } catch (const std::exception& e) {
    throw cases::CaseError(file, config.mesh.source == cases::MeshSource::File ? "mesh.file" : "mesh",
                           e.what());
  }
  if (config.mesh.order == 1) straighten(m);
  try {
    mesh::check_cells(m, "mesh");
  } catch (const std::exception& e) {
    throw cases::CaseError(file, "mesh", e.what());
  }
  std::set<std::string> named;
  for (const auto& b : config.boundaries) {
    named.insert(b.name);
    if (!m.group_tags.count(b.name)) {
      std::string known;
      for (const auto& [n, t] : m.group_tags) known += (known.empty() ? "" : ", ") + n;
      throw cases::CaseError(file, "boundary." + b.name, "the mesh has no boundary of that name (it has: " + known + ")");
    }
  }
  if (config.body.present) named.insert(config.body.surface);
  if (config.mesh.source == cases::MeshSource::BileafletChannel) named.insert("leaflet_lower");
  for (const auto& [name, tag] : m.group_tags)
    if (!named.count(name) && !m.nodes_on(tag).empty())
      throw cases::CaseError(file, "boundary", "mesh boundary '" + name + "' has no [boundary." + name + "] condition");
  return m;
}

}  // namespace valvefsi::app
