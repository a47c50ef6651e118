#include "mesh/msh_reader.hpp"

#include "mesh/gmsh_session.hpp"
#include "mesh/mesh_validation.hpp"
#include "mesh/msh_preflight.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <unordered_map>

namespace valvefsi::mesh {

namespace {
// Gmsh element type codes.
constexpr int kLine3 = 8;
constexpr int kTriangle3 = 2;
constexpr int kTriangle6 = 9;

double signed_area2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

Mesh extract(const std::string& what, const TagNames& names) {
  std::vector<std::size_t> cell_tags, cell_nodes;
  gmsh::model::mesh::getElementsByType(kTriangle6, cell_tags, cell_nodes);
  if (cell_tags.empty()) throw std::runtime_error(what + ": mesh has no triangles");

  std::vector<std::size_t> node_tags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(node_tags, coords, params, -1, -1, false, false);
  std::unordered_map<std::size_t, std::size_t> slot;  // Gmsh node tag -> position in coords
  for (std::size_t i = 0; i < node_tags.size(); ++i) slot[node_tags[i]] = i;

  // Keep only nodes on triangles (drops e.g. a circle's centre point), in Gmsh tag order.
  std::vector<std::size_t> used(cell_nodes);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::unordered_map<std::size_t, int> index;
  Mesh m;
  m.nodes.reserve(used.size());
  for (std::size_t t : used) {
    auto it = slot.find(t);
    if (it == slot.end())
      throw std::runtime_error(what + ": triangle refers to unknown node " + std::to_string(t));
    const double* x = &coords[3 * it->second];
    // Gmsh reads "nan" and "inf" as coordinates; its cells were then reported as inverted. (Not
    // named by tag: Gmsh renumbers the nodes it reads.)
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) {
      char xyz[96];
      std::snprintf(xyz, sizeof xyz, "(%g, %g, %g)", x[0], x[1], x[2]);
      throw std::runtime_error(what + ": a node's coordinates are not finite: " + xyz);
    }
    if (std::abs(x[2]) > 1e-12 * (1.0 + std::abs(x[0]) + std::abs(x[1])))
      throw std::runtime_error(what + ": node " + std::to_string(t) + " is not in the plane z = 0");
    index[t] = static_cast<int>(m.nodes.size());
    m.nodes.emplace_back(x[0], x[1]);
  }

  m.cells.resize(cell_tags.size());
  for (std::size_t c = 0; c < cell_tags.size(); ++c) {
    auto& cell = m.cells[c];
    for (int k = 0; k < 6; ++k) cell[k] = index.at(cell_nodes[6 * c + k]);
    const double a2 = signed_area2(m.nodes[cell[0]], m.nodes[cell[1]], m.nodes[cell[2]]);
    if (a2 == 0.0)
      throw std::runtime_error(what + ": triangle " + std::to_string(cell_tags[c]) +
                               " has zero area");
    // Clockwise: vertices (0,1,2) -> (0,2,1); mids 01,12,20 become 02(=old 20),21,10(=old 01).
    if (a2 < 0) cell = {cell[0], cell[2], cell[1], cell[5], cell[4], cell[3]};
  }

  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 1);
  for (const auto& [dim, ptag] : groups) {
    std::string name;
    if (auto it = names.find(ptag); it != names.end()) {
      name = it->second;
    } else {
      gmsh::model::getPhysicalName(dim, ptag, name);
      if (name.empty()) name = std::to_string(ptag);
    }
    if (!m.group_tags.emplace(name, ptag).second)
      throw std::runtime_error(what + ": two boundary groups are named '" + name + "'");
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, ptag, entities);
    for (int e : entities) {
      std::vector<std::size_t> edge_tags, edge_nodes;
      gmsh::model::mesh::getElementsByType(kLine3, edge_tags, edge_nodes, e);
      for (std::size_t k = 0; k < edge_tags.size(); ++k) {
        std::array<int, 3> f{};
        for (int j = 0; j < 3; ++j) {
          auto it = index.find(edge_nodes[3 * k + j]);
          if (it == index.end())
            throw std::runtime_error(what + ": boundary edge " + std::to_string(edge_tags[k]) +
                                     " of group '" + name + "' is not on any triangle");
          f[j] = it->second;
        }
        m.facets.push_back(f);
        m.facet_group.push_back(ptag);
      }
    }
  }
  return m;
}
}  // namespace

Mesh mesh_from_gmsh_model(const std::string& what, const TagNames& names) {
  try {
    return extract(what, names);
  } catch (const std::runtime_error&) {
    throw;
  } catch (...) {  // Gmsh throws std::string; give callers one exception type
    throw std::runtime_error(what + ": cannot extract mesh from Gmsh (" + gmsh_error_message() +
                             ")");
  }
}

Mesh read_msh(const std::filesystem::path& file, const TagNames& names) {
  const std::string what = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw std::runtime_error(what + ": no such mesh file");
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // gmsh::merge runs a file that does not start as a mesh as a .geo script, which can run shell
  // commands (SystemCall): only a MSH file is handed to it.
  if (bytes.compare(0, 11, "$MeshFormat") != 0)
    throw std::runtime_error(what + ": cannot read mesh (not a MSH file: it does not start with $MeshFormat)");

  // Gmsh trusts the counts a file declares: they are checked against its size first.
  if (const std::string problem = msh_count_problem(bytes); !problem.empty())
    throw std::runtime_error(what + ": cannot read mesh (" + problem + ")");

  GmshSession session;
  GmshModel model("valvefsi_read_msh");
  try {
    gmsh::merge(what);
  } catch (...) {
    throw std::runtime_error(what + ": cannot read mesh (" + gmsh_error_message() + ")");
  }

  check_no_volume_elements(what);
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, 2);  // cannot fail once a model is loaded
  if (types.empty()) throw std::runtime_error(what + ": mesh has no triangles");
  for (int t : types)
    if (t != kTriangle3 && t != kTriangle6)
      throw std::runtime_error(what + ": unsupported 2D element type " + std::to_string(t) +
                               " (only 3- and 6-node triangles)");
  // Raise linear meshes only: redoing an order-2 mesh would straighten its curved edges.
  if (std::find(types.begin(), types.end(), kTriangle3) != types.end()) {
    try {
      gmsh::model::mesh::setOrder(2);
    } catch (...) {
      throw std::runtime_error(what + ": cannot raise mesh to order 2 (" + gmsh_error_message() +
                               ")");
    }
  }
  Mesh m = mesh_from_gmsh_model(what, names);
  check_mesh_topology(m, what);
  return m;
}

}  // namespace valvefsi::mesh
