#include "mesh/tet_mesh_gmsh.hpp"

#include "fem/lagrange_tetrahedron.hpp"
#include "mesh/gmsh_fields.hpp"
#include "mesh/gmsh_session.hpp"

#include <Eigen/Geometry>
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

namespace valvefsi::mesh {
namespace {

constexpr int kTriangle6 = 9, kTetrahedron4 = 4, kTetrahedron10 = 11;

std::unordered_map<std::size_t, int> read_nodes(const std::string& what, const std::vector<std::size_t>& cell_nodes,
                                                TetMesh& m) {
  std::vector<std::size_t> tags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(tags, coords, params, -1, -1, false, false);
  std::unordered_map<std::size_t, std::size_t> slot;
  for (std::size_t i = 0; i < tags.size(); ++i) slot[tags[i]] = i;
  std::vector<std::size_t> used(cell_nodes);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::unordered_map<std::size_t, int> index;
  for (std::size_t t : used) {
    const auto it = slot.find(t);
    if (it == slot.end()) throw std::runtime_error(what + ": a tetrahedron refers to unknown node " + std::to_string(t));
    const double* x = &coords[3 * it->second];
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      throw std::runtime_error(what + ": a node's coordinates are not finite");
    index[t] = m.num_nodes();
    m.nodes.emplace_back(x[0], x[1], x[2]);
  }
  return index;
}

void read_cells(const std::string& what, const std::vector<std::size_t>& tags, const std::vector<std::size_t>& nodes,
                const std::unordered_map<std::size_t, int>& index, TetMesh& m) {
  m.cells.resize(tags.size());
  for (std::size_t c = 0; c < tags.size(); ++c) {
    auto& cell = m.cells[c];
    for (int k = 0; k < 10; ++k) cell[k] = index.at(nodes[10 * c + k]);
    const Eigen::Vector3d a = m.nodes[cell[1]] - m.nodes[cell[0]], b = m.nodes[cell[2]] - m.nodes[cell[0]],
                          d = m.nodes[cell[3]] - m.nodes[cell[0]];
    const double v6 = a.cross(b).dot(d);
    if (!(std::abs(v6) > 1e-14 * std::pow(a.norm() + b.norm() + d.norm(), 3)))
      throw std::runtime_error(what + ": tetrahedron " + std::to_string(tags[c]) + " is degenerate (zero volume)");
    // Swapping vertices 1 and 2 swaps the mid nodes of edges 0-1 and 2-0, and of 2-3 and 1-3.
    if (v6 < 0) cell = {cell[0], cell[2], cell[1], cell[3], cell[6], cell[5], cell[4], cell[7], cell[9], cell[8]};
  }
}

void read_boundary_groups(const std::string& what, const std::unordered_map<std::size_t, int>& index, TetMesh& m) {
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 2);
  for (const auto& [dim, ptag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, ptag, name);
    if (name.empty()) name = std::to_string(ptag);
    if (!m.group_tags.emplace(name, ptag).second)
      throw std::runtime_error(what + ": two boundary groups are named '" + name + "'");
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, ptag, entities);
    for (int e : entities) {
      std::vector<std::size_t> tri_tags, tri_nodes;
      gmsh::model::mesh::getElementsByType(kTriangle6, tri_tags, tri_nodes, e);
      for (std::size_t k = 0; k < tri_tags.size(); ++k) {
        std::array<int, 6> f{};
        for (int j = 0; j < 6; ++j) {
          const auto it = index.find(tri_nodes[6 * k + j]);
          if (it == index.end())
            throw std::runtime_error(what + ": boundary triangle " + std::to_string(tri_tags[k]) + " of group '" +
                                     name + "' is not on any tetrahedron");
          f[j] = it->second;
        }
        m.facets.push_back(f);
        m.facet_group.push_back(ptag);
      }
    }
  }
}

}  // namespace

TetMesh tet_mesh_from_gmsh_model(const std::string& what) {
  try {
    std::vector<std::size_t> tags, nodes;
    gmsh::model::mesh::getElementsByType(kTetrahedron10, tags, nodes);
    if (tags.empty())
      throw std::runtime_error(what + ": the mesh has no 10-node tetrahedra (a 2D mesh, or a 3D one not of order 2)");
    TetMesh m;
    const auto index = read_nodes(what, nodes, m);
    read_cells(what, tags, nodes, index, m);
    read_boundary_groups(what, index, m);
    return m;
  } catch (const std::runtime_error&) {
    throw;
  } catch (...) {
    throw std::runtime_error(what + ": cannot extract the mesh from Gmsh (" + gmsh_error_message() + ")");
  }
}

TetMesh tet_mesh_with_gmsh(const std::string& what, const std::function<void()>& build) {
  return with_gmsh_model(what, build, [&] { return tet_mesh_from_gmsh_model(what); });
}

TetMesh read_tet_msh(const std::filesystem::path& file) {
  const std::string what = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw std::runtime_error(what + ": no such mesh file");
  return tet_mesh_with_gmsh("msh", [&] {
    try {
      gmsh::merge(file.string());
    } catch (...) {
      throw std::runtime_error(what + ": cannot read mesh (" + gmsh_error_message() + ")");
    }
    std::vector<std::size_t> t10, n10, t4, n4;
    gmsh::model::mesh::getElementsByType(kTetrahedron10, t10, n10);
    gmsh::model::mesh::getElementsByType(kTetrahedron4, t4, n4);
    if (t10.empty() && t4.empty()) throw std::runtime_error(what + ": the mesh has no tetrahedra (a 2D mesh?)");
    if (t10.empty()) gmsh::model::mesh::setOrder(2);
  });
}

namespace {

// The box's faces by where their centre of mass lies; the cylinder's is inside the box.
void name_channel_faces(const ChannelCylinder3dGeometry& g) {
  gmsh::vectorpair faces;
  gmsh::model::getEntities(faces, 2);
  std::vector<int> inlet, outlet, walls, cylinder;
  const double eps = 1e-6 * g.length;
  for (const auto& [dim, tag] : faces) {
    double x, y, z;
    gmsh::model::occ::getCenterOfMass(dim, tag, x, y, z);
    if (std::abs(x) < eps) inlet.push_back(tag);
    else if (std::abs(x - g.length) < eps) outlet.push_back(tag);
    else if (std::abs(y) < eps || std::abs(y - g.height) < eps || std::abs(z) < eps || std::abs(z - g.height) < eps)
      walls.push_back(tag);
    else cylinder.push_back(tag);
  }
  int tag = 1;
  for (const auto& [name, list] : {std::pair{"inlet", inlet}, {"outlet", outlet}, {"walls", walls}, {"cylinder", cylinder}}) {
    if (list.empty()) throw std::runtime_error(std::string("channel_cylinder_3d: no face for ") + name);
    gmsh::model::addPhysicalGroup(2, list, tag);
    gmsh::model::setPhysicalName(2, tag++, name);
  }
}

}  // namespace

TetMesh channel_cylinder_3d(const ChannelCylinder3dGeometry& g) {
  return tet_mesh_with_gmsh("channel_cylinder_3d", [&] {
    const int box = gmsh::model::occ::addBox(0, 0, 0, g.length, g.height, g.height);
    const int cyl = gmsh::model::occ::addCylinder(g.center[0], g.center[1], 0, 0, 0, g.height, g.radius);
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    gmsh::model::occ::cut({{3, box}}, {{3, cyl}}, out, map);
    gmsh::model::occ::synchronize();
    name_channel_faces(g);
    gmsh::model::addPhysicalGroup(3, {out.at(0).second}, 10);
    // The size: the exact distance to the cylinder's surface (a MathEval field, not a sampled
    // Distance), h_cylinder on it, growing to h_far at refine_distance.
    const int dist = gmsh::model::mesh::field::add("MathEval");
    char f[160];
    std::snprintf(f, sizeof f, "Sqrt((x-(%.17g))^2+(y-(%.17g))^2)-(%.17g)", g.center[0], g.center[1], g.radius);
    gmsh::model::mesh::field::setString(dist, "F", f);
    const int size = threshold_field(dist, g.h_cylinder, g.h_far, 0.0, g.refine_distance);
    gmsh::model::mesh::field::setAsBackgroundMesh(size);
    ScopedOption from_points("Mesh.MeshSizeFromPoints", 0), from_curvature("Mesh.MeshSizeFromCurvature", 0),
        extend("Mesh.MeshSizeExtendFromBoundary", 0);
    gmsh::model::mesh::generate(3);
    gmsh::model::mesh::setOrder(2);
    if (!g.msh_file.empty()) {
      ScopedOption version("Mesh.MshFileVersion", 4.1), binary("Mesh.Binary", 0);
      gmsh::write(g.msh_file.string());
    }
  });
}

}  // namespace valvefsi::mesh
