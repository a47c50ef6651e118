#include "mesh/channel_cylinder.hpp"

#include "mesh/geometry_error.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/msh_reader.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace valvefsi::mesh {

namespace {
const std::string kWhat = "channel_cylinder";

std::string point_text(const std::array<double, 2>& p) {
  return "[" + geometry_number(p[0]) + ", " + geometry_number(p[1]) + "]";
}

}  // namespace

void check_channel_cylinder(const ChannelCylinderGeometry& g) {
  const std::pair<const char*, double> positive[] = {
      {"length", g.length}, {"height", g.height}, {"radius", g.radius}, {"h_far", g.h_far},
      {"h_cylinder", g.h_cylinder}, {"h_wake", g.h_wake}, {"refine_distance", g.refine_distance}};
  for (const auto& [name, v] : positive) require_positive(kWhat, name, v);
  require_positive(kWhat, "wake_length", g.wake_length, true);
  const auto [x, y] = g.center;
  if (!(x > 0 && x < g.length && y > 0 && y < g.height))
    throw GeometryError(kWhat, "center", "must lie inside the channel (0 < x < length = " + geometry_number(g.length) +
                                             ", 0 < y < height = " + geometry_number(g.height) + "), got " +
                                             point_text(g.center));
  // The disc must be strictly inside, else the cut changes the boundary topology.
  const double r = g.radius;
  if (!(x - r > 0 && x + r < g.length && y - r > 0 && y + r < g.height))
    throw GeometryError(kWhat, "radius", "must keep the cylinder inside the channel: at " + point_text(g.center) +
                                             " it leaves the channel (length " + geometry_number(g.length) + ", height " +
                                             geometry_number(g.height) + "), got " + geometry_number(r));
  if (g.h_cylinder > g.radius)
    throw GeometryError(kWhat, "h_cylinder", "must be <= radius (" + geometry_number(g.radius) + "), got " +
                                                 geometry_number(g.h_cylinder));
  require_size_within(kWhat, "h_far", g.h_far, "height", g.height);
  require_size_within(kWhat, "h_wake", g.h_wake, "height", g.height);
}

namespace {

// The boundary curve a cut curve belongs to, from its centre of mass.
int classify_curve(const ChannelCylinderGeometry& g, int curve) {
  double x, y, z;
  gmsh::model::occ::getCenterOfMass(1, curve, x, y, z);
  const double tol = 1e-9 * std::max(g.length, g.height);
  if (std::abs(x) < tol) return kInlet;
  if (std::abs(x - g.length) < tol) return kOutlet;
  if (std::abs(y) < tol || std::abs(y - g.height) < tol) return kWalls;
  if (std::hypot(x - g.center[0], y - g.center[1]) < tol) return kCylinder;
  throw std::runtime_error(kWhat + ": curve " + std::to_string(curve) +
                           " is on no known boundary");
}

void build_geometry(const ChannelCylinderGeometry& g, std::vector<int>& cylinder_curves) {
  namespace occ = gmsh::model::occ;
  const int rect = occ::addRectangle(0, 0, 0, g.length, g.height);
  const int disk = occ::addDisk(g.center[0], g.center[1], 0, g.radius, g.radius);
  gmsh::vectorpair fluid;
  std::vector<gmsh::vectorpair> map;
  occ::cut({{2, rect}}, {{2, disk}}, fluid, map);
  occ::synchronize();
  if (fluid.size() != 1) throw std::runtime_error(kWhat + ": cut did not give one surface");

  std::map<int, std::vector<int>> curves;
  gmsh::vectorpair all;
  gmsh::model::getEntities(all, 1);
  for (const auto& dt : all) curves[classify_curve(g, dt.second)].push_back(dt.second);
  const std::pair<int, const char*> groups[] = {
      {kInlet, "inlet"}, {kOutlet, "outlet"}, {kWalls, "walls"}, {kCylinder, "cylinder"}};
  for (const auto& [tag, name] : groups) {
    if (curves[tag].empty()) throw std::runtime_error(kWhat + ": no curve for " + name);
    gmsh::model::addPhysicalGroup(1, curves[tag], tag);
    gmsh::model::setPhysicalName(1, tag, name);
  }
  gmsh::model::addPhysicalGroup(2, {fluid[0].second}, kFluid);
  gmsh::model::setPhysicalName(2, kFluid, "fluid");
  cylinder_curves = curves[kCylinder];
}

// Background size: min(threshold on the distance to the cylinder, wake box).
void set_size_fields(const ChannelCylinderGeometry& g, const std::vector<int>& cylinder) {
  namespace field = gmsh::model::mesh::field;
  const int dist = field::add("Distance");
  field::setNumbers(dist, "CurvesList", std::vector<double>(cylinder.begin(), cylinder.end()));
  // Sample the circle at about half the target size, so the distance is accurate near it.
  const double perimeter = 2 * std::numbers::pi * g.radius;
  field::setNumber(dist, "NumPointsPerCurve", std::ceil(2 * perimeter / g.h_cylinder));

  const int thr = field::add("Threshold");
  field::setNumber(thr, "InField", dist);
  field::setNumber(thr, "SizeMin", g.h_cylinder);
  field::setNumber(thr, "SizeMax", g.h_far);
  field::setNumber(thr, "DistMin", 0);
  field::setNumber(thr, "DistMax", g.refine_distance);

  // Wake: from the cylinder centre downstream, two radii either side of the axis, where
  // the vortex street lives; the Thickness blends to h_far instead of a size jump.
  const int box = field::add("Box");
  field::setNumber(box, "VIn", g.h_wake);
  field::setNumber(box, "VOut", g.h_far);
  field::setNumber(box, "XMin", g.center[0]);
  field::setNumber(box, "XMax", g.center[0] + g.wake_length);
  field::setNumber(box, "YMin", g.center[1] - 2 * g.radius);
  field::setNumber(box, "YMax", g.center[1] + 2 * g.radius);
  field::setNumber(box, "ZMin", -1);
  field::setNumber(box, "ZMax", 1);
  field::setNumber(box, "Thickness", g.radius);

  const int min = field::add("Min");
  field::setNumbers(min, "FieldsList", {double(thr), double(box)});
  field::setAsBackgroundMesh(min);
}
}  // namespace

Mesh mesh_channel_cylinder(const ChannelCylinderGeometry& g) {
  check_channel_cylinder(g);
  return mesh_with_gmsh(kWhat, [&] {
    std::vector<int> cylinder;
    build_geometry(g, cylinder);
    set_size_fields(g, cylinder);
    generate_curved_triangles_from_fields();
  });
}

}  // namespace valvefsi::mesh
