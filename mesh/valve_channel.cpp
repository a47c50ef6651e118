#include "mesh/valve_channel.hpp"

#include "mesh/geometry_error.hpp"
#include "mesh/gmsh_fields.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/msh_reader.hpp"
#include "mesh/quality.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace valvefsi::mesh {

namespace {
using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;
const std::string kWhat = "valve_channel";

void require(bool ok, const std::string& reason) {
  if (!ok) throw std::runtime_error(kWhat + ": " + reason);
}

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f mm", v * 1e3);
  return buf;
}

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Vector2d leaflet_dir(double theta) { return {std::sin(theta), -std::cos(theta)}; }
Vector2d leaflet_normal(double theta) { return {std::cos(theta), std::sin(theta)}; }

double hinge_x_of(const ValveChannelGeometry& g) {
  return g.hinge_x ? *g.hinge_x : g.inflow_length;
}

std::vector<double> segment_angles(const ValveChannelGeometry& g) {
  return g.leaflet_angles.empty() ? std::vector<double>{g.theta} : g.leaflet_angles;
}

// The leaflet outline without the root disc: the centre line offset by ±t/2, mitred at the
// joints, as one closed polygon (upper face from the root to the tip, the tip edge, the lower
// face back), with each vertex's arc length along the centre line.
struct Outline {
  std::vector<Vector2d> points;
  std::vector<double> s;
};

Outline leaflet_outline(const ValveChannelGeometry& g, const Vector2d& H) {
  const auto th = segment_angles(g);
  const int N = int(th.size());
  const double dl = g.leaflet_length / N, t = g.leaflet_thickness;
  std::vector<Vector2d> J = {H};
  for (double a : th) J.push_back(J.back() + dl * leaflet_dir(a));
  Outline o;
  for (int side : {1, -1}) {
    std::vector<Vector2d> face;
    std::vector<double> fs;
    for (int i = 0; i <= N; ++i) {
      Vector2d m;
      if (i == 0) m = leaflet_normal(th[0]);
      else if (i == N) m = leaflet_normal(th[N - 1]);
      else {  // mitre: along the bisector of the two normals, long enough to keep the offset t/2
        const Vector2d a = leaflet_normal(th[i - 1]), b = leaflet_normal(th[i]);
        m = (a + b) / (1 + a.dot(b));
      }
      face.push_back(J[i] + side * 0.5 * t * m);
      fs.push_back(i * dl);
    }
    if (side < 0) std::reverse(face.begin(), face.end()), std::reverse(fs.begin(), fs.end());
    o.points.insert(o.points.end(), face.begin(), face.end());
    o.s.insert(o.s.end(), fs.begin(), fs.end());
  }
  return o;
}

double segment_distance(const Vector2d& a, const Vector2d& b, const Vector2d& x) {
  const Vector2d ab = b - a;
  const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (x - (a + s * ab)).norm();
}

// One piece of the rigid boundary: a segment a-b, or an arc of (centre, radius) between
// the polar angles [a0, a1] (a0 < a1).
struct Piece {
  const char* name;
  bool arc;
  Vector2d a, b;  // segment ends, or (centre, unused)
  double r = 0, a0 = 0, a1 = 0;
};

double dist_to(const Piece& p, const Vector2d& x) {
  if (!p.arc) {
    const Vector2d ab = p.b - p.a;
    const double s = std::clamp((x - p.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (x - (p.a + s * ab)).norm();
  }
  const Vector2d v = x - p.a;
  double phi = std::atan2(v.y(), v.x());
  if (phi < p.a0 - 1e-12) phi += 2 * kPi;
  if (phi >= p.a0 && phi <= p.a1) return std::abs(v.norm() - p.r);
  const Vector2d e0 = p.a + p.r * Vector2d(std::cos(p.a0), std::sin(p.a0));
  const Vector2d e1 = p.a + p.r * Vector2d(std::cos(p.a1), std::sin(p.a1));
  return std::min((x - e0).norm(), (x - e1).norm());
}

struct Layout {
  ValveChannelPoints pts;
  double alpha = 0;          // polar angle of the sinus/fillet tangent point about C
  double px = 0;             // x of the fillet's tangent point on y = h
  std::vector<Piece> walls;  // the rigid boundary before the leaflet is cut out
};

Layout layout(const ValveChannelGeometry& g) {
  Layout L;
  const double h = g.channel_height, r1 = g.sinus_radius, r2 = g.transition_radius;
  const double l1 = g.inflow_length;
  L.pts.total_length = l1 + 2 * r1 + g.outflow_length;
  L.pts.sinus_center = {l1 + r1, h};
  const double dfx = std::sqrt((r1 + r2) * (r1 + r2) - r2 * r2);
  L.pts.fillet_center = {l1 + r1 + dfx, h + r2};
  L.pts.hinge = {hinge_x_of(g), h - g.hinge_offset};
  L.alpha = std::atan2(r2, dfx);
  L.px = l1 + r1 + dfx;
  const double Lt = L.pts.total_length;
  const Vector2d C = L.pts.sinus_center, F = L.pts.fillet_center;
  L.walls = {
      {"bottom wall", false, {0, 0}, {Lt, 0}},
      {"outlet", false, {Lt, 0}, {Lt, h}},
      {"top wall downstream", false, {L.px, h}, {Lt, h}},
      {"rounded transition", true, F, Vector2d::Zero(), r2, kPi + L.alpha, 1.5 * kPi},
      {"sinus", true, C, Vector2d::Zero(), r1, L.alpha, kPi},
      {"top wall upstream", false, {0, h}, {l1, h}},
      {"inlet", false, {0, 0}, {0, h}},
  };
  if (g.hinge_offset > 0) {
    const double t = g.leaflet_thickness, xh = L.pts.hinge.x();
    L.walls.push_back({"hinge post", false, {xh - t / 2, h - g.hinge_offset}, {xh - t / 2, h}});
    L.walls.push_back({"hinge post", false, {xh + t / 2, h - g.hinge_offset}, {xh + t / 2, h}});
  }
  return L;
}

// Inside the fluid domain before the leaflet is cut out (post excluded).
bool inside_domain(const ValveChannelGeometry& g, const Layout& L, const Vector2d& x) {
  const double h = g.channel_height;
  if (g.hinge_offset > 0) {
    const double xh = L.pts.hinge.x(), t = g.leaflet_thickness;
    if (std::abs(x.x() - xh) < t / 2 && x.y() > h - g.hinge_offset && x.y() < h) return false;
  }
  if (x.x() > 0 && x.x() < L.pts.total_length && x.y() > 0 && x.y() < h) return true;
  if (x.y() < h) return false;
  const Vector2d C = L.pts.sinus_center, F = L.pts.fillet_center;
  if ((x - C).norm() < g.sinus_radius) return true;
  // The corner between the sinus, y = h and the fillet: triangle C, (px, h), F minus discs.
  return x.x() <= L.px && cross(F - C, x - C) < 0 && (x - F).norm() > g.transition_radius;
}

struct Gap {
  double value;
  const char* wall;
  Vector2d where;
};

// Signed distance from the free leaflet outline to the rigid boundary.
Gap gap_of(const ValveChannelGeometry& g) {
  const Layout L = layout(g);
  const Layout& layout_ = L;
  const double len = g.leaflet_length, t = g.leaflet_thickness;
  const Vector2d H = L.pts.hinge;
  const Outline o = leaflet_outline(g, H);
  std::vector<Vector2d> samples;
  const double s0 = 2 * t;
  Gap best{std::numeric_limits<double>::infinity(), "", H};
  // Along each outline edge (faces and tip). The outer half of the leaflet (s >= L/2) counts
  // as a gap; nearer the hinge (2 t <= s < L/2) only whether the faces stay inside the fluid
  // counts: their distance to the wall corner they are attached to is not a gap.
  const int per_edge = std::max(20, 1600 / int(o.points.size()));
  for (std::size_t e = 0; e + 1 < o.points.size(); ++e)
    for (int k = 0; k <= per_edge; ++k) {
      const double f = double(k) / per_edge;
      const Vector2d x = (1 - f) * o.points[e] + f * o.points[e + 1];
      const double sx = (1 - f) * o.s[e] + f * o.s[e + 1];
      if (sx >= 0.5 * len - 1e-12 || (sx >= s0 && !inside_domain(g, layout_, x))) samples.push_back(x);
    }
  for (const auto& x : samples) {
    double dmin = std::numeric_limits<double>::infinity();
    const char* name = "";
    for (const auto& p : L.walls) {
      const double dist = dist_to(p, x);
      if (dist < dmin) dmin = dist, name = p.name;
    }
    const double signed_d = inside_domain(g, L, x) ? dmin : -dmin;
    if (signed_d < best.value) best = {signed_d, name, x};
  }
  return best;
}

void validate(const ValveChannelGeometry& g, const Gap& gap) {
  check_valve_channel(g);
  require(g.leaflet_length > 0 && g.leaflet_thickness > 0,
          "leaflet_length and leaflet_thickness must be positive");
  require(g.leaflet_length > 3 * g.leaflet_thickness,
          "leaflet_length must exceed 3 leaflet_thickness");
  require(std::isfinite(g.theta), "theta must be finite");
  for (double a : g.leaflet_angles) require(std::isfinite(a), "leaflet_angles must be finite");
  const auto th = segment_angles(g);
  for (std::size_t i = 1; i < th.size(); ++i)
    require(std::abs(th[i] - th[i - 1]) < 0.5 * kPi, "neighbouring leaflet segments must differ by less than 90 deg");
  require(g.hinge_offset >= 0 && g.hinge_offset < g.channel_height,
          "hinge_offset must be in [0, channel_height)");
  const double xh = hinge_x_of(g);
  require(xh >= g.leaflet_thickness && xh <= g.inflow_length,
          "hinge_x must lie on the upstream top wall, in [leaflet_thickness, inflow_length]");
  if (gap.value < g.min_gap) {
    const Vector2d tip = leaflet_tip(g);
    throw std::runtime_error(
        kWhat + ": leaflet-to-wall gap " + mm(gap.value) + " at the " + gap.wall +
        " is below min_gap " + mm(g.min_gap) + " (leaflet " + mm(g.leaflet_length) +
        " at theta " + std::to_string(g.theta) + " rad, tip at x " + mm(tip.x()) + ", y " +
        mm(tip.y()) + "; shorten the leaflet or change theta)");
  }
}

// Distance to the leaflet's outline (the mitred polygon or the root disc's circle).
double leaflet_outline_distance(const ValveChannelGeometry& g, const Vector2d& H, const Vector2d& x) {
  const Outline o = leaflet_outline(g, H);
  double d = std::abs((x - H).norm() - g.leaflet_thickness / 2);
  for (std::size_t e = 0; e < o.points.size(); ++e)
    d = std::min(d, segment_distance(o.points[e], o.points[(e + 1) % o.points.size()], x));
  return d;
}

struct Curves {
  std::vector<int> leaflet, sinus, fillet;
};

Curves build_geometry(const ValveChannelGeometry& g, const Layout& L) {
  namespace occ = gmsh::model::occ;
  const double h = g.channel_height, Lt = L.pts.total_length, l1 = g.inflow_length;
  const Vector2d C = L.pts.sinus_center, F = L.pts.fillet_center;
  const Vector2d T1 = C + g.sinus_radius * Vector2d(std::cos(L.alpha), std::sin(L.alpha));
  const int p0 = occ::addPoint(0, 0, 0), p1 = occ::addPoint(Lt, 0, 0), p2 = occ::addPoint(Lt, h, 0);
  const int pt2 = occ::addPoint(L.px, h, 0), pt1 = occ::addPoint(T1.x(), T1.y(), 0);
  const int pf = occ::addPoint(F.x(), F.y(), 0), pc = occ::addPoint(C.x(), C.y(), 0);
  const int ph = occ::addPoint(l1, h, 0), p4 = occ::addPoint(0, h, 0);
  const std::vector<int> loop = {
      occ::addLine(p0, p1),          occ::addLine(p1, p2),         occ::addLine(p2, pt2),
      occ::addCircleArc(pt2, pf, pt1), occ::addCircleArc(pt1, pc, ph), occ::addLine(ph, p4),
      occ::addLine(p4, p0)};
  const int surf = occ::addPlaneSurface({occ::addCurveLoop(loop)});

  const Vector2d H = L.pts.hinge;
  const double t = g.leaflet_thickness;
  const Outline o = leaflet_outline(g, H);
  std::vector<int> corners, edges;
  for (const auto& q : o.points) corners.push_back(occ::addPoint(q.x(), q.y(), 0));
  for (std::size_t e = 0; e < corners.size(); ++e) edges.push_back(occ::addLine(corners[e], corners[(e + 1) % corners.size()]));
  const int body = occ::addPlaneSurface({occ::addCurveLoop(edges)});
  gmsh::vectorpair tools = {{2, body}, {2, occ::addDisk(H.x(), H.y(), 0, t / 2, t / 2)}};
  if (g.hinge_offset > 0)
    tools.push_back({2, occ::addRectangle(H.x() - t / 2, H.y(), 0, t, g.hinge_offset)});
  gmsh::vectorpair fluid;
  std::vector<gmsh::vectorpair> map;
  occ::cut({{2, surf}}, tools, fluid, map);
  occ::synchronize();
  require(fluid.size() == 1, "cutting the leaflet out did not leave one fluid surface");
  const double tol = 1e-8;
  std::map<int, std::vector<int>> groups;
  Curves out;
  gmsh::vectorpair all;
  gmsh::model::getBoundary(fluid, all, false, false, false);
  for (const auto& dt : all) {
    const int c = std::abs(dt.second);
    std::vector<double> lo, hi, xyz;
    gmsh::model::getParametrizationBounds(1, c, lo, hi);
    gmsh::model::getValue(1, c, {0.5 * (lo[0] + hi[0])}, xyz);
    const Vector2d x(xyz[0], xyz[1]);
    int tag = kValveWall;
    if (std::abs(x.x()) < tol) {
      tag = kValveInlet;
    } else if (std::abs(x.x() - Lt) < tol) {
      tag = kValveOutlet;
    } else if (leaflet_outline_distance(g, H, x) < tol &&
               !(g.hinge_offset > 0 && std::abs(std::abs(x.x() - H.x()) - t / 2) < tol &&
                 x.y() > H.y() - tol)) {
      tag = kValveLeaflet;
    } else if (std::abs((x - C).norm() - g.sinus_radius) < tol && x.y() > h + tol) {
      out.sinus.push_back(c);
    } else if (std::abs((x - F).norm() - g.transition_radius) < tol) {
      out.fillet.push_back(c);
    }
    groups[tag].push_back(c);
  }
  add_physical_groups(kWhat, {{kValveInlet, "inlet"}, {kValveOutlet, "outlet"}, {kValveWall, "wall"}, {kValveLeaflet, "leaflet"}},
                      groups, fluid[0].second, kValveFluid);
  out.leaflet = groups[kValveLeaflet];
  return out;
}

int distance_to_curves(const std::vector<int>& curves, double length, double size) {
  namespace field = gmsh::model::mesh::field;
  const int dist = field::add("Distance");
  field::setNumbers(dist, "CurvesList", std::vector<double>(curves.begin(), curves.end()));
  // Sample at about half the target size, so the distance is accurate near the curves.
  field::setNumber(dist, "NumPointsPerCurve", std::ceil(2 * length / size) + 2);
  return dist;
}

// Background size: the minimum of
//  * leaflet surface: h_leaflet, growing to h_far over refine_distance;
//  * tip and tip-to-wall gap: h_gap (at most gap / 3, so a gap has >= 3 cells) within
//    min(gap, 2 t) + h_gap of the tip, then growing;
//  * root disc (radius t / 2): min(h_leaflet, t / 16), i.e. <= 0.125 rad per P2 edge, so
//    the parabolic edges follow the arc to ~1e-10 m; growing with slope 0.3;
//  * sinus arc h_sinus, fillet arc h_sinus r2 / r1 (the same angle per edge).
void set_size_fields(const ValveChannelGeometry& g, const Layout& L, const Curves& c,
                     double gap) {
  namespace field = gmsh::model::mesh::field;
  const double t = g.leaflet_thickness, R = g.refine_distance;
  std::vector<double> list;
  list.push_back(threshold_field(distance_to_curves(c.leaflet, g.leaflet_length + t, g.h_leaflet),
                           g.h_leaflet, g.h_far, 0, R));
  const double h_gap = std::min(g.h_gap, gap / 3);
  const double r_gap = std::min(gap, 2 * t) + h_gap;
  list.push_back(threshold_field(distance_to_point_field(leaflet_tip(g)), h_gap, g.h_far, r_gap, r_gap + R));
  const double h_hinge = std::min(g.h_leaflet, t / 16);
  list.push_back(threshold_field(distance_to_point_field(L.pts.hinge), h_hinge, g.h_far, t / 2,
                           t / 2 + (g.h_far - h_hinge) / 0.3));
  if (!c.sinus.empty())
    list.push_back(threshold_field(distance_to_curves(c.sinus, kPi * g.sinus_radius, g.h_sinus),
                             g.h_sinus, g.h_far, 0, R));
  if (!c.fillet.empty()) {
    const double hf = g.h_sinus * g.transition_radius / g.sinus_radius;
    list.push_back(threshold_field(distance_to_curves(c.fillet, kPi / 2 * g.transition_radius, hf),
                             hf, g.h_far, 0, R));
  }
  const int min = field::add("Min");
  field::setNumbers(min, "FieldsList", list);
  field::setAsBackgroundMesh(min);
}
}  // namespace

void check_valve_channel(const ValveChannelGeometry& g) {
  const std::pair<const char*, double> positive[] = {
      {"channel_height", g.channel_height}, {"inflow_length", g.inflow_length}, {"outflow_length", g.outflow_length},
      {"sinus_radius", g.sinus_radius},     {"transition_radius", g.transition_radius},
      {"h_far", g.h_far},                   {"h_leaflet", g.h_leaflet},        {"h_gap", g.h_gap},
      {"h_sinus", g.h_sinus},               {"refine_distance", g.refine_distance}};
  for (const auto& [name, v] : positive) require_positive(kWhat, name, v);
  require_positive(kWhat, "min_gap", g.min_gap, true);
  // The fillet of radius r2 touches the top wall sqrt(r1² + 2 r1 r2) − r1 past the sinus's
  // downstream edge; beyond the outlet the wall would run backwards.
  const double r1 = g.sinus_radius, r2 = g.transition_radius;
  const double reach = std::sqrt(r1 * r1 + 2 * r1 * r2) - r1;
  if (!(reach < g.outflow_length))
    throw GeometryError(kWhat, "transition_radius",
                        "must let the rounded transition end before the outlet: it meets the top wall "
                        "sqrt(r1^2 + 2 r1 r2) - r1 = " + geometry_number(reach) + " m past the sinus (r1 = sinus_radius = " +
                            geometry_number(r1) + " m), beyond outflow_length = " + geometry_number(g.outflow_length) +
                            " m (make it smaller or outflow_length longer), got " + geometry_number(r2));
  for (const auto& [name, h] : {std::pair{"h_far", g.h_far}, std::pair{"h_leaflet", g.h_leaflet},
                                std::pair{"h_gap", g.h_gap}, std::pair{"h_sinus", g.h_sinus}})
    require_size_within(kWhat, name, h, "channel_height", g.channel_height);
}

ValveChannelPoints valve_channel_points(const ValveChannelGeometry& g) { return layout(g).pts; }

Eigen::Vector2d leaflet_tip(const ValveChannelGeometry& g) {
  return leaflet_joints(g).back();
}

std::vector<Eigen::Vector2d> leaflet_joints(const ValveChannelGeometry& g) {
  const auto th = segment_angles(g);
  std::vector<Vector2d> J = {Vector2d(hinge_x_of(g), g.channel_height - g.hinge_offset)};
  for (double a : th) J.push_back(J.back() + g.leaflet_length / double(th.size()) * leaflet_dir(a));
  return J;
}

double leaflet_wall_gap(const ValveChannelGeometry& g) { return gap_of(g).value; }

Mesh mesh_valve_channel(const ValveChannelGeometry& g) {
  const Gap gap = gap_of(g);
  validate(g, gap);
  const Layout L = layout(g);
  Mesh m = mesh_with_gmsh(kWhat, [&] {
    const Curves curves = build_geometry(g, L);
    set_size_fields(g, L, curves, gap.value);
    generate_curved_triangles_from_fields();
  });
  check_cells(m, kWhat);
  return m;
}

}  // namespace valvefsi::mesh
