#include "mesh/conduit_with_bodies.hpp"

#include "mesh/geometry_error.hpp"
#include "mesh/gmsh_fields.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/quality.hpp"

#include <gmsh.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace valvefsi::mesh {
namespace {

namespace fs = std::filesystem;
namespace occ = gmsh::model::occ;
using Eigen::Vector2d;
constexpr const char* kWhat = "geometry";
constexpr const char* kReference = "valvefsi_geometry_uncut";
// Local refinements grow to h_far with this slope (size per distance), as in the generators.
constexpr double kGrowth = 0.3;

std::string where(const Vector2d& x) {
  char b[80];
  const auto clean = [](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; };  // OpenCASCADE's 1e-19 for 0
  std::snprintf(b, sizeof b, "(%.6g, %.6g)", clean(x.x()), clean(x.y()));
  return b;
}

std::string mm(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.3g mm", v * 1e3);
  return b;
}

[[noreturn]] void fail(const fs::path& f, const std::string& why) { throw std::runtime_error(f.string() + ": " + why); }

// After a syntax error Gmsh 4.8's .geo parser keeps the rest of the bad file in its buffer and
// fails on the next files it reads (line 0, on a good file) until that is spent: read an empty
// script until one is read cleanly (the third, in practice).
void spend_parser_buffer() {
  const fs::path empty = fs::temp_directory_path() / ("valvefsi_empty_" + std::to_string(::getpid()) + ".geo");
  std::FILE* f = std::fopen(empty.c_str(), "w");
  if (!f) return;
  std::fputs("// spends Gmsh's parser buffer after a syntax error\n", f);
  std::fclose(f);
  for (int i = 0; i < 8; ++i) {
    try {
      gmsh::model::add("valvefsi_parser_reset");
      gmsh::merge(empty.string());
      gmsh::model::remove();
      break;
    } catch (...) {
      gmsh::model::remove();
    }
  }
  fs::remove(empty);
}

// Gmsh reads a file into the current model; a file it cannot read is named with Gmsh's reason.
void merge_file(const fs::path& f, const char* role) {
  if (!fs::is_regular_file(f)) fail(f, std::string("no such ") + role + " file");
  std::string model;
  gmsh::model::getCurrent(model);
  try {
    gmsh::merge(f.string());
  } catch (...) {
    const std::string why = gmsh_error_message();
    spend_parser_buffer();
    gmsh::model::setCurrent(model);
    fail(f, "Gmsh cannot read it (" + why + ")");
  }
}

// The body's faces, read and moved to its pose in the current model (not yet synchronized).
// What a message about the body names: its shape file, or its URDF box.
fs::path source_of(const PlacedBody& b) { return b.shape.empty() ? fs::path("the box of body '" + b.group + "'") : b.shape; }

// The body's faces as read: its shape file, or its box.
gmsh::vectorpair body_faces(const PlacedBody& b) {
  if (b.shape.empty()) {
    const double l = b.box.x(), t = b.box.y();
    if (!(l > 0 && t > 0))
      throw std::runtime_error("body '" + b.group + "' has neither a shape file nor a box of positive size");
    return {{2, occ::addRectangle(-t / 2, -b.box_offset - l / 2, 0, t, l)}};
  }
  const std::string ext = b.shape.extension().string();
  if (ext != ".brep" && ext != ".step" && ext != ".stp")
    fail(b.shape, "a body's shape is a .brep or .step file (got '" + ext + "')");
  if (!fs::is_regular_file(b.shape)) fail(b.shape, "no such shape file (body '" + b.group + "')");
  gmsh::vectorpair read, faces;
  try {
    occ::importShapes(b.shape.string(), read, true);
  } catch (...) {
    fail(b.shape, "Gmsh cannot read it (" + gmsh_error_message() + ")");
  }
  for (const auto& dt : read)
    if (dt.first == 2) faces.push_back(dt);
  if (faces.empty()) fail(b.shape, "has no face: a body is a planar face in z = 0 (body '" + b.group + "')");
  return faces;
}

gmsh::vectorpair place_body(const PlacedBody& b) {
  const gmsh::vectorpair faces = body_faces(b);
  for (const auto& [dim, tag] : faces) {
    double x0, y0, z0, x1, y1, z1;
    occ::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
    // OpenCASCADE pads its boxes by its tolerance (1e-7 m).
    if (std::abs(z0) > 1e-6 || std::abs(z1) > 1e-6)
      fail(source_of(b), "its face spans z from " + mm(z0) + " to " + mm(z1) + ": a 2D body lies in the plane z = 0");
  }
  occ::rotate(faces, 0, 0, 0, 0, 0, 1, b.shape_yaw);
  occ::translate(faces, b.shape_offset.x(), b.shape_offset.y(), 0);
  occ::rotate(faces, 0, 0, 0, 0, 0, 1, b.angle);
  occ::translate(faces, b.origin.x(), b.origin.y(), 0);
  return faces;
}

std::vector<int> boundary_curves(const gmsh::vectorpair& faces) {
  gmsh::vectorpair all;
  gmsh::model::getBoundary(faces, all, false, false, false);
  std::set<int> tags;
  for (const auto& dt : all) tags.insert(std::abs(dt.second));
  return {tags.begin(), tags.end()};
}

// The uncut conduit's named curve groups and the placed bodies' curves, in the reference model.
struct Uncut {
  fs::path shapes;  // the conduit's OpenCASCADE shapes, without the script's groups (a temporary .brep)
  std::vector<std::string> group_names;
  std::vector<std::vector<int>> group_curves;
  std::vector<std::vector<int>> body_curves;
  double size = 0;  // the conduit's bounding-box diagonal [m]
};

Uncut read_uncut(const ConduitWithBodies& g) {
  Uncut u;
  merge_file(g.conduit, "conduit");
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 1);
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name.empty())
      fail(g.conduit, "physical curve group " + std::to_string(tag) + " has no name (Physical Curve(\"inlet\") = {...}): "
                      "the case's boundaries are named by them");
    if (std::find(u.group_names.begin(), u.group_names.end(), name) != u.group_names.end())
      fail(g.conduit, "two physical curve groups are named '" + name + "'");
    std::vector<int> curves;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, curves);
    u.group_names.push_back(name);
    u.group_curves.push_back(curves);
  }
  if (u.group_names.empty())
    fail(g.conduit, "has no named physical curve groups (Physical Curve(\"inlet\") = {...}): the case's boundaries "
                    "are named by them");
  double x0, y0, z0, x1, y1, z1;
  gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1);
  u.size = std::hypot(x1 - x0, y1 - y0);
  gmsh::vectorpair surfaces;
  occ::getEntities(surfaces, 2);
  if (surfaces.empty())
    fail(g.conduit, "has no OpenCASCADE surface (a .geo conduit starts with SetFactory(\"OpenCASCADE\"))");
  // The fluid model takes the shapes alone: merged there, a script's groups and names would
  // come along, and Gmsh neither forgets a name nor lets it be given to another tag.
  static std::atomic<int> count = 0;
  u.shapes = fs::temp_directory_path() /
             ("valvefsi_conduit_" + std::to_string(::getpid()) + "_" + std::to_string(count++) + ".brep");
  gmsh::write(u.shapes.string());
  for (const auto& b : g.bodies) {
    if (std::find(u.group_names.begin(), u.group_names.end(), b.group) != u.group_names.end())
      fail(g.conduit, "has a group '" + b.group + "', the name of a body's boundary");
    const gmsh::vectorpair faces = place_body(b);
    occ::synchronize();
    u.body_curves.push_back(boundary_curves(faces));
  }
  return u;
}

// Points along a curve at the parameters (i + 1/2) / n, i < n.
std::vector<Vector2d> curve_points(int curve, int n) {
  std::vector<double> lo, hi, u, xyz;
  gmsh::model::getParametrizationBounds(1, curve, lo, hi);
  for (int i = 0; i < n; ++i) u.push_back(lo[0] + (i + 0.5) / n * (hi[0] - lo[0]));
  gmsh::model::getValue(1, curve, u, xyz);
  std::vector<Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(xyz[3 * i], xyz[3 * i + 1]);
  return p;
}

// The largest distance from the points to the curve, in the current model.
double distance_to(int curve, const std::vector<Vector2d>& p) {
  std::vector<double> xyz, closest, param;
  for (const auto& x : p) xyz.insert(xyz.end(), {x.x(), x.y(), 0.0});
  gmsh::model::getClosestPoint(1, curve, xyz, closest, param);
  double d = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    d = std::max(d, (p[i] - Vector2d(closest[3 * i], closest[3 * i + 1])).norm());
  return d;
}

// Which group (conduit groups first, then bodies) each fluid curve lies on; -1: none.
struct Classes {
  std::vector<int> curve, group;  // fluid curve tag, its group index
  int groups = 0;
};

Classes classify(const ConduitWithBodies& g, const Uncut& u, const std::vector<int>& curves,
                 const std::string& fluid_model) {
  std::vector<std::vector<Vector2d>> pts;
  for (int c : curves) pts.push_back(curve_points(c, 3));
  gmsh::model::setCurrent(kReference);
  std::vector<const std::vector<int>*> owners;
  for (const auto& gc : u.group_curves) owners.push_back(&gc);
  for (const auto& bc : u.body_curves) owners.push_back(&bc);
  const double tol = 1e-6 * u.size;
  Classes k;
  k.groups = int(owners.size());
  for (std::size_t i = 0; i < curves.size(); ++i) {
    int found = -1;
    for (int o = 0; o < k.groups && found < 0; ++o)
      for (int c : *owners[o])
        if (distance_to(c, pts[i]) < tol) {
          found = o;
          break;
        }
    k.curve.push_back(curves[i]), k.group.push_back(found);
  }
  gmsh::model::setCurrent(fluid_model);
  for (std::size_t i = 0; i < curves.size(); ++i)
    if (k.group[i] < 0)
      fail(g.conduit, "the boundary curve through " + where(pts[i][1]) +
                          " is in no physical curve group (every boundary of the conduit needs a name)");
  return k;
}

std::vector<int> curves_of(const Classes& k, int group) {
  std::vector<int> out;
  for (std::size_t i = 0; i < k.curve.size(); ++i)
    if (k.group[i] == group) out.push_back(k.curve[i]);
  return out;
}

std::vector<Vector2d> end_points(int curve) {
  gmsh::vectorpair ends;
  gmsh::model::getBoundary({{1, curve}}, ends, false, false, false);
  std::vector<Vector2d> p;
  for (const auto& e : ends) {
    std::vector<double> xyz;
    gmsh::model::getValue(0, std::abs(e.second), {}, xyz);
    p.emplace_back(xyz[0], xyz[1]);
  }
  return p;
}

// Where body `b`'s outline meets curves that are not its own: only near its joint.
std::vector<Vector2d> junctions(const ConduitWithBodies& g, const Classes& k, int b, int nconduit) {
  const std::vector<int> own = curves_of(k, nconduit + b);
  std::vector<Vector2d> own_ends, other_ends, out;
  for (int c : own)
    for (const auto& p : end_points(c)) own_ends.push_back(p);
  for (std::size_t i = 0; i < k.curve.size(); ++i)
    if (k.group[i] != nconduit + b)
      for (const auto& p : end_points(k.curve[i])) other_ends.push_back(p);
  double extent = 0;
  for (int c : own)
    for (const auto& p : curve_points(c, 8)) extent = std::max(extent, (p - g.bodies[b].origin).norm());
  for (const auto& p : own_ends)
    for (const auto& q : other_ends)
      if ((p - q).norm() < 1e-9 * (1 + extent)) {
        const double r = (p - g.bodies[b].origin).norm();
        if (r > 0.1 * extent)
          fail(source_of(g.bodies[b]), "body '" + g.bodies[b].group + "' crosses the conduit's boundary (or another body) at " +
                                      where(p) + ", " + mm(r) + " from its joint origin " + where(g.bodies[b].origin) +
                                      ": a body may meet the walls only at its joint (within a tenth of its extent, " +
                                      mm(0.1 * extent) + ")");
        out.push_back(p);
      }
  return out;
}

struct Gap {
  double width = std::numeric_limits<double>::infinity();
  Vector2d on_body = Vector2d::Zero(), across = Vector2d::Zero();
};

// Body `b`'s gaps, away from its junctions: the narrowest to each curve that is not its own,
// the narrowest of all first.
std::vector<Gap> gaps_across(const ConduitWithBodies& g, const Classes& k, int b, int nconduit,
                             const std::vector<Vector2d>& junction) {
  std::vector<Gap> gaps(k.curve.size());
  for (int c : curves_of(k, nconduit + b)) {
    double length = 0;
    occ::getMass(1, c, length);
    const std::vector<Vector2d> samples = curve_points(c, std::max(8, int(std::ceil(2 * length / g.h_body))));
    std::vector<double> xyz;
    for (const auto& x : samples) xyz.insert(xyz.end(), {x.x(), x.y(), 0.0});
    for (std::size_t i = 0; i < k.curve.size(); ++i) {
      if (k.group[i] == nconduit + b) continue;
      std::vector<double> closest, param;
      gmsh::model::getClosestPoint(1, k.curve[i], xyz, closest, param);
      for (std::size_t s = 0; s < samples.size(); ++s) {
        const Vector2d q(closest[3 * s], closest[3 * s + 1]);
        const double d = (samples[s] - q).norm();
        double r = std::numeric_limits<double>::infinity();
        for (const auto& j : junction) r = std::min(r, (samples[s] - j).norm());
        if (d < 0.5 * r && d < gaps[i].width) gaps[i] = {d, samples[s], q};
      }
    }
  }
  std::erase_if(gaps, [](const Gap& x) { return !std::isfinite(x.width); });
  std::sort(gaps.begin(), gaps.end(), [](const Gap& x, const Gap& y) { return x.width < y.width; });
  return gaps;
}

// The vertices where two of the curves meet at an angle (turning by more than 30°): a body's
// corners, where the flow separates (a leaflet's tip).
std::vector<std::pair<Vector2d, double>> sharp_corners(const std::vector<int>& curves) {
  std::map<int, std::vector<Vector2d>> tangents;  // vertex tag -> unit tangents of the curves there
  std::map<int, Vector2d> position;
  std::map<int, double> edge;  // vertex tag -> the shortest curve ending there [m]
  for (int c : curves) {
    double length = 0;
    occ::getMass(1, c, length);
    gmsh::vectorpair ends;
    gmsh::model::getBoundary({{1, c}}, ends, false, false, false);
    std::vector<double> lo, hi;
    gmsh::model::getParametrizationBounds(1, c, lo, hi);
    for (std::size_t e = 0; e < ends.size() && e < 2; ++e) {
      std::vector<double> d, xyz;
      const double u = e == 0 ? lo[0] : hi[0];
      gmsh::model::getDerivative(1, c, {u}, d);
      gmsh::model::getValue(1, c, {u}, xyz);
      const int v = std::abs(ends[e].second);
      tangents[v].push_back(Vector2d(d[0], d[1]).normalized());
      position[v] = Vector2d(xyz[0], xyz[1]);
      edge[v] = edge.count(v) ? std::min(edge[v], length) : length;
    }
  }
  std::vector<std::pair<Vector2d, double>> out;
  for (const auto& [v, t] : tangents)
    if (t.size() == 2 && std::abs(t[0].dot(t[1])) < std::cos(M_PI / 6)) out.emplace_back(position[v], edge[v]);
  return out;
}

int distance_to_curves(const std::vector<int>& curves, double size) {
  namespace field = gmsh::model::mesh::field;
  double length = 0;
  for (int c : curves) {
    double l = 0;
    occ::getMass(1, c, l);
    length = std::max(length, l);
  }
  const int dist = field::add("Distance");
  field::setNumbers(dist, "CurvesList", std::vector<double>(curves.begin(), curves.end()));
  field::setNumber(dist, "NumPointsPerCurve", std::ceil(2 * length / size) + 2);
  return dist;
}

// Curves whose curvature asks for smaller edges than `base`: one threshold each.
void add_arc_sizes(const std::vector<int>& curves, double angle, double base, double h_far, double grow,
                   std::vector<double>& fields) {
  for (int c : curves) {
    std::vector<double> lo, hi, kappa;
    gmsh::model::getParametrizationBounds(1, c, lo, hi);
    gmsh::model::getCurvature(1, c, {0.5 * (lo[0] + hi[0])}, kappa);
    const double k = kappa.empty() ? 0 : std::abs(kappa[0]);
    if (!(k > 0) || angle / k >= base) continue;
    const double h = angle / k;
    const double reach = grow > 0 ? grow : (h_far - h) / 0.3;
    fields.push_back(threshold_field(distance_to_curves({c}, h), h, h_far, 0, reach));
  }
}

void set_sizes(const ConduitWithBodies& g, const Classes& k, int nconduit, const std::vector<std::vector<Gap>>& gaps) {
  namespace field = gmsh::model::mesh::field;
  std::vector<double> fields;
  std::vector<int> conduit;
  for (int o = 0; o < nconduit; ++o)
    for (int c : curves_of(k, o)) conduit.push_back(c);
  add_arc_sizes(conduit, g.wall_arc_angle, g.h_far, g.h_far, g.refine_distance, fields);
  for (std::size_t b = 0; b < g.bodies.size(); ++b) {
    const std::vector<int> own = curves_of(k, nconduit + int(b));
    fields.push_back(threshold_field(distance_to_curves(own, g.h_body), g.h_body, g.h_far, 0, g.refine_distance));
    add_arc_sizes(own, g.body_arc_angle, g.h_body, g.h_far, 0, fields);
    for (const auto& [corner, edge] : sharp_corners(own)) {
      const double r = std::min(g.refine_distance / 5, edge) + g.h_gap;
      fields.push_back(threshold_field(distance_to_point_field(corner), g.h_gap, g.h_far, r, r + (g.h_far - g.h_gap) / kGrowth));
    }
    // Every gap that h_body would cross with fewer than three cells: three across it.
    for (const Gap& gap : gaps[b]) {
      if (gap.width >= 3 * g.h_body) break;
      const double h = gap.width / 3, r = std::min(gap.width, g.refine_distance / 5) + h;
      fields.push_back(threshold_field(distance_to_point_field(gap.on_body), h, g.h_far, r, r + (g.h_far - h) / kGrowth));
    }
  }
  const int min = field::add("Min");
  field::setNumbers(min, "FieldsList", fields);
  field::setAsBackgroundMesh(min);
}

// Removes the reference model at the end of the build, also on errors.
struct ReferenceModel {
  std::string fluid;
  explicit ReferenceModel(std::string f) : fluid(std::move(f)) { gmsh::model::add(kReference); }
  ~ReferenceModel() {
    try {
      gmsh::model::setCurrent(kReference);
      gmsh::model::remove();
      gmsh::model::setCurrent(fluid);
    } catch (...) {  // nothing sensible to do in a destructor
    }
  }
};

// The fluid faces: the conduit's minus the placed bodies, in the current model.
gmsh::vectorpair cut_bodies(const ConduitWithBodies& g, const Uncut& u) {
  gmsh::vectorpair conduit, bodies, fluid;
  occ::importShapes(u.shapes.string(), conduit, true);
  for (const auto& b : g.bodies)
    for (const auto& f : place_body(b)) bodies.push_back(f);
  std::vector<gmsh::vectorpair> map;
  if (!bodies.empty()) occ::cut(conduit, bodies, fluid, map);
  else fluid = conduit;
  occ::synchronize();

  if (fluid.size() != conduit.size())
    fail(g.conduit, "cutting the bodies out leaves " + std::to_string(fluid.size()) + " fluid surfaces, not " +
                        std::to_string(conduit.size()) + ": a body splits the fluid region");
  return fluid;
}

void build(const ConduitWithBodies& g) {
  std::string fluid_model;
  gmsh::model::getCurrent(fluid_model);
  ReferenceModel reference(fluid_model);
  const Uncut u = read_uncut(g);
  gmsh::model::setCurrent(fluid_model);
  gmsh::vectorpair fluid;
  try {
    fluid = cut_bodies(g, u);
  } catch (...) {
    fs::remove(u.shapes);
    throw;
  }
  fs::remove(u.shapes);
  const Classes k = classify(g, u, boundary_curves(fluid), fluid_model);
  const int nconduit = int(u.group_names.size());
  std::vector<std::vector<Gap>> gaps;
  for (std::size_t b = 0; b < g.bodies.size(); ++b) {
    if (curves_of(k, nconduit + int(b)).empty())
      fail(source_of(g.bodies[b]), "body '" + g.bodies[b].group + "' at " + where(g.bodies[b].origin) +
                                  " lies outside the conduit " + g.conduit.filename().string());
    std::vector<Gap> across = gaps_across(g, k, int(b), nconduit, junctions(g, k, int(b), nconduit));
    const Gap gap = across.empty() ? Gap{} : across.front();
    if (gap.width < g.min_gap)
      fail(source_of(g.bodies[b]), "body '" + g.bodies[b].group + "' at angle " + std::to_string(g.bodies[b].angle) +
                                  " rad leaves a gap of " + mm(gap.width) + " between " + where(gap.on_body) + " and " +
                                  where(gap.across) + ", below min_gap " + mm(g.min_gap));
    gaps.push_back(std::move(across));
  }
  for (int o = 0; o < k.groups; ++o) {
    const std::string name = o < nconduit ? u.group_names[o] : g.bodies[o - nconduit].group;
    const std::vector<int> curves = curves_of(k, o);
    if (curves.empty()) continue;  // a conduit group the bodies cover entirely
    gmsh::model::addPhysicalGroup(1, curves, o + 2);
    gmsh::model::setPhysicalName(1, o + 2, name);
  }
  std::vector<int> faces;
  for (const auto& f : fluid) faces.push_back(f.second);
  gmsh::model::addPhysicalGroup(2, faces, 1);
  gmsh::model::setPhysicalName(2, 1, "fluid");
  set_sizes(g, k, nconduit, gaps);
  generate_curved_triangles_from_fields();
}

}  // namespace

void check_conduit_sizes(const ConduitWithBodies& g) {
  const std::pair<const char*, double> positive[] = {{"h_far", g.h_far},   {"h_body", g.h_body},
                                                     {"h_gap", g.h_gap},   {"refine_distance", g.refine_distance},
                                                     {"min_gap", g.min_gap}};
  for (const auto& [name, v] : positive) require_positive(kWhat, name, v);
  for (const auto& [name, a] : {std::pair{"wall_arc_angle", g.wall_arc_angle}, std::pair{"body_arc_angle", g.body_arc_angle}})
    if (!(a > 0 && a <= 1))
      throw GeometryError(kWhat, name, "must be in (0, 1] rad, got " + geometry_number(a));
}

Mesh mesh_conduit_with_bodies(const ConduitWithBodies& g) {
  check_conduit_sizes(g);
  Mesh m = mesh_with_gmsh(kWhat, [&] { build(g); });
  check_cells(m, kWhat);
  return m;
}

}  // namespace valvefsi::mesh
