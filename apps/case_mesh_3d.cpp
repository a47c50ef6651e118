// A 3D case's mesh: the Schäfer–Turek 3D channel or a .msh file of 10-node tetrahedra, with
// the checks build_case_mesh makes in 2D.
#include "apps/boundary_data.hpp"
#include "apps/case_groups.hpp"
#include "apps/case_mesh.hpp"
#include "mesh/tet_mesh_gmsh.hpp"

#include <cstdio>
#include <set>

namespace valvefsi::app {
namespace {

mesh::TetMesh make_tet_mesh(const cases::CaseConfig& config) {
  const std::string file = config.file.string();
  const bool from_file = config.mesh.source == cases::MeshSource::File;
  try {
    if (from_file) return mesh::read_tet_msh(config.mesh.file);
    const auto p = cases::scaled_channel_cylinder_3d(config.mesh);
    mesh::ChannelCylinder3dGeometry g;
    g.length = p.length, g.height = p.height, g.radius = p.radius, g.center = {p.center[0], p.center[1]};
    g.h_far = p.h_far, g.h_cylinder = p.h_cylinder, g.refine_distance = p.refine_distance;
    return mesh::channel_cylinder_3d(g);
  } catch (const std::exception& e) {
    throw cases::CaseError(file, from_file ? "mesh.file" : "mesh.channel_cylinder_3d", e.what());
  }
}

// Every boundary the case names is a group of the mesh, every group has its condition, and
// every velocity inlet is a plane face (boundary_data.hpp).
void check_groups_3d(const cases::CaseConfig& config, const mesh::TetMesh& m) {
  require_case_groups(config, m);
  std::set<std::string> named;
  for (const auto& b : config.boundaries) {
    named.insert(b.name);
    if (b.type == cases::BoundaryType::Velocity) try {
        plane_inlet(m, b.name);
      } catch (const std::invalid_argument& e) {
        throw cases::CaseError(config.file.string(), "boundary." + b.name, e.what());
      }
  }
  require_conditions(config, m, named);
}

void check_probes_3d(const cases::CaseConfig& config, const mesh::TetMesh& m) {
  const auto& points = config.forces.pressure_points_3d;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!mesh::locate(m, Eigen::Vector3d(points[i][0], points[i][1], points[i][2]))) {
      char b[128];
      std::snprintf(b, sizeof b, "point %zu (%g, %g, %g) is outside the fluid (not in the mesh)", i, points[i][0],
                    points[i][1], points[i][2]);
      throw cases::CaseError(config.file.string(), "forces.pressure_points_3d", b);
    }
}

}  // namespace

mesh::TetMesh build_case_tet_mesh(const cases::CaseConfig& config) {
  const std::string file = config.file.string();
  const bool from_file = config.mesh.source == cases::MeshSource::File;
  mesh::TetMesh m = make_tet_mesh(config);
  if (from_file && m.num_cells() > config.mesh.max_cells)
    throw cases::CaseError(file, "mesh.file", config.mesh.file.string() + " has " + std::to_string(m.num_cells()) +
                                                  " cells, more than mesh.max_cells = " +
                                                  std::to_string(config.mesh.max_cells));
  if (config.mesh.order == 1) mesh::straighten(m);
  try {
    mesh::check_tet_cells(m, from_file ? config.mesh.file.string() : "mesh");
  } catch (const std::exception& e) {
    throw cases::CaseError(file, config.mesh.order == 1 ? "mesh.order" : from_file ? "mesh.file" : "mesh.channel_cylinder_3d",
                           e.what());
  }
  check_groups_3d(config, m);
  check_probes_3d(config, m);
  return m;
}

}  // namespace valvefsi::app
