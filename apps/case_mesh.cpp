#include "apps/case_mesh.hpp"

#include "apps/case_groups.hpp"

#include "mesh/channel_cylinder.hpp"
#include "mesh/conduit_with_bodies.hpp"
#include "mesh/msh_reader.hpp"
#include "mesh/point_locator.hpp"
#include "mesh/quality.hpp"

#include <cstdio>
#include <set>

namespace valvefsi::app {
namespace {

// The key that made a generated mesh's cells invert: its element sizes, scaled.
std::string sizes_key(const cases::MeshConfig& m) {
  using S = cases::MeshSource;
  if (m.size_scale != 1) return "mesh.size_scale";
  switch (m.source) {
    case S::ChannelCylinder: return "mesh.channel_cylinder";
    case S::ValveChannel: return "mesh.valve_channel";
    case S::BlockChannel: return "mesh.block_channel";
    case S::BileafletChannel: return "mesh.bileaflet_channel";
    case S::Geometry: return "mesh.geometry";
    case S::ChannelCylinder3d: return "mesh.channel_cylinder_3d";
    case S::File: break;
  }
  return "mesh";
}

const char* const kTooCoarse = " (the element sizes h_* x mesh.size_scale are too coarse for the curved boundary)";

// The probes a run reads the flow at must lie in the fluid of the mesh at t = 0: outside it a
// valve run read nothing there (forces.pressure_points) or crashed ([indices]' orifice_point,
// found by scripts/mutation_campaign.py). Only the channel_cylinder mesh's probes are checked
// on reading, against its geometry; every mesh's are checked here, against its cells.
void check_probes(const cases::CaseConfig& config, const mesh::Mesh& m) {
  const mesh::PointLocator locator(m);
  auto outside = [&](const std::array<double, 2>& p) { return !locator.locate(Eigen::Vector2d(p[0], p[1])); };
  auto where = [](const std::array<double, 2>& p) {
    char b[96];
    std::snprintf(b, sizeof b, "(%g, %g)", p[0], p[1]);
    return std::string(b);
  };
  const auto& points = config.forces.pressure_points;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (outside(points[i]))
      throw cases::CaseError(config.file.string(), "forces.pressure_points",
                             "point " + std::to_string(i) + " " + where(points[i]) + " is outside the fluid (not in the mesh)");
  if (config.indices.present && outside(config.indices.orifice_point))
    throw cases::CaseError(config.file.string(), "indices.orifice_point",
                           where(config.indices.orifice_point) + " is outside the fluid (not in the mesh)");
}

// A parabolic inflow vanishes at the ends of [profile_from, profile_to] and is clamped to zero
// beyond them, so the segment must lie within the mesh and the boundary on it: profile_to =
// [1e300, 1e300] put every inlet node at s = 0, and a run "completed" with no inflow and no
// Newton iteration (found by scripts/mutation_campaign.py).
void check_profiles(const cases::CaseConfig& config, const mesh::Mesh& m) {
  Eigen::Vector2d lo = m.nodes.front(), hi = m.nodes.front();
  for (const auto& x : m.nodes) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const double slack = 1e-9 * (hi - lo).norm();
  auto fmt = [](const Eigen::Vector2d& p) {
    char b[96];
    std::snprintf(b, sizeof b, "(%g, %g)", p.x(), p.y());
    return std::string(b);
  };
  for (const auto& b : config.boundaries) {
    if (b.type != cases::BoundaryType::Velocity || b.profile != cases::Profile::Parabolic) continue;
    const std::string key = "boundary." + b.name + ".";
    const Eigen::Vector2d a(b.profile_from[0], b.profile_from[1]), c(b.profile_to[0], b.profile_to[1]);
    for (const auto& [end, name] : {std::pair{a, "profile_from"}, std::pair{c, "profile_to"}})
      if ((end.array() < lo.array() - slack).any() || (end.array() > hi.array() + slack).any())
        throw cases::CaseError(config.file.string(), key + name,
                               fmt(end) + " is outside the mesh, which spans " + fmt(lo) + " to " + fmt(hi) +
                                   " (the parabola's segment spans the boundary)");
    for (int node : m.nodes_on(m.tag(b.name))) {
      const double s = (m.nodes[node] - a).dot(c - a) / (c - a).squaredNorm();
      if (!(s >= -1e-6 && s <= 1 + 1e-6))
        throw cases::CaseError(config.file.string(), key + "profile_to",
                               "node " + fmt(m.nodes[node]) + " of boundary '" + b.name + "' lies beyond the segment " +
                                   fmt(a) + "-" + fmt(c) + " (the parabola would be clamped to zero there)");
    }
  }
}

}  // namespace

mesh::Mesh build_case_mesh(const cases::CaseConfig& config) {
  const std::string file = config.file.string();
  const bool from_file = config.mesh.source == cases::MeshSource::File;
  const bool geometry = config.mesh.source == cases::MeshSource::Geometry;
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
    else if (geometry)
      m = mesh::mesh_conduit_with_bodies(cases::scaled_geometry(config.mesh));
    else
      m = mesh::mesh_channel_cylinder(scaled_channel_cylinder(config.mesh));
  } catch (const mesh::InvertedCellError& e) {
    throw cases::CaseError(file, from_file ? "mesh.file" : sizes_key(config.mesh), e.what() + std::string(kTooCoarse));
  } catch (const std::exception& e) {
    throw cases::CaseError(file, from_file ? "mesh.file" : geometry ? "mesh.geometry" : "mesh", e.what());
  }
  // A generated mesh's estimate is checked on reading; a file's or a geometry's cells here.
  if ((from_file || geometry) && m.num_cells() > config.mesh.max_cells)
    throw cases::CaseError(file, from_file ? "mesh.file" : "mesh.geometry",
                           (from_file ? config.mesh.file : config.mesh.geometry.conduit).string() + " has " +
                               std::to_string(m.num_cells()) +
                                                   " cells, more than mesh.max_cells = " +
                                                   std::to_string(config.mesh.max_cells));
  if (config.mesh.order == 1) mesh::straighten(m);
  try {
    mesh::check_cells(m, "mesh");
  } catch (const std::exception& e) {
    throw cases::CaseError(file, config.mesh.order == 1 ? "mesh.order" : from_file ? "mesh.file" : sizes_key(config.mesh),
                           e.what() + std::string(config.mesh.order == 1 ? " (straight-sided, mesh.order = 1)"
                                                  : from_file               ? ""
                                                                            : kTooCoarse));
  }
  require_case_groups(config, m);
  std::set<std::string> named;
  for (const auto& b : config.boundaries) named.insert(b.name);
  check_probes(config, m);
  check_profiles(config, m);
  if (config.body.present) named.insert(config.body.surface);
  if (config.mesh.source == cases::MeshSource::BileafletChannel) named.insert("leaflet_lower");
  if (geometry)
    for (const auto& b : config.mesh.geometry.bodies) named.insert(b.group);
  require_conditions(config, m, named);
  return m;
}

}  // namespace valvefsi::app
