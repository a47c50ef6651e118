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

mesh::Mesh build_case_mesh(const cases::CaseConfig& config) {
  const std::string file = config.file.string();
  mesh::Mesh m;
  try {
    if (config.mesh.source == cases::MeshSource::File)
      m = mesh::read_msh(config.mesh.file);
    else
      m = mesh::mesh_channel_cylinder(config.mesh.channel_cylinder);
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
  for (const auto& [name, tag] : m.group_tags)
    if (!named.count(name) && !m.nodes_on(tag).empty())
      throw cases::CaseError(file, "boundary", "mesh boundary '" + name + "' has no [boundary." + name + "] condition");
  return m;
}

}  // namespace valvefsi::app
