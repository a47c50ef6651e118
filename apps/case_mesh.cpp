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

// The key that made a generated mesh's cells invert: its element sizes, scaled.
std::string sizes_key(const cases::MeshConfig& m) {
  using S = cases::MeshSource;
  if (m.size_scale != 1) return "mesh.size_scale";
  switch (m.source) {
    case S::ChannelCylinder: return "mesh.channel_cylinder";
    case S::ValveChannel: return "mesh.valve_channel";
    case S::BlockChannel: return "mesh.block_channel";
    case S::BileafletChannel: return "mesh.bileaflet_channel";
    case S::File: break;
  }
  return "mesh";
}

const char* const kTooCoarse = " (the element sizes h_* x mesh.size_scale are too coarse for the curved boundary)";

}  // namespace

mesh::Mesh build_case_mesh(const cases::CaseConfig& config) {
  const std::string file = config.file.string();
  const bool from_file = config.mesh.source == cases::MeshSource::File;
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
  } catch (const mesh::InvertedCellError& e) {
    throw cases::CaseError(file, from_file ? "mesh.file" : sizes_key(config.mesh), e.what() + std::string(kTooCoarse));
  } catch (const std::exception& e) {
    throw cases::CaseError(file, from_file ? "mesh.file" : "mesh", e.what());
  }
  if (from_file && m.num_cells() > config.mesh.max_cells)  // a generated mesh's estimate is checked on reading
    throw cases::CaseError(file, "mesh.file", config.mesh.file.string() + " has " + std::to_string(m.num_cells()) +
                                                   " cells, more than mesh.max_cells = " +
                                                   std::to_string(config.mesh.max_cells));
  if (config.mesh.order == 1) straighten(m);
  try {
    mesh::check_cells(m, "mesh");
  } catch (const std::exception& e) {
    throw cases::CaseError(file, config.mesh.order == 1 ? "mesh.order" : from_file ? "mesh.file" : sizes_key(config.mesh),
                           e.what() + std::string(config.mesh.order == 1 ? " (straight-sided, mesh.order = 1)"
                                                  : from_file               ? ""
                                                                            : kTooCoarse));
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
