#include "mesh/bileaflet_channel.hpp"

#include "mesh/geometry_error.hpp"
#include "mesh/gmsh_fields.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/quality.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace valvefsi::mesh {

namespace {
using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
const std::string kWhat = "bileaflet_channel";
// Gap fields give cells of (d_A + d_B) / kCellsAcross: w / 4 across a gap of width w, so
// >= 2 cells across even where Gmsh's edges come out 1.5-2x the target.
constexpr double kCellsAcross = 4;
// Slope of the sizes around the leaflet edges (as valve_channel's hinge field).
constexpr double kGrowth = 0.3;

void require(bool ok, const std::string& reason) {
  if (!ok) throw std::runtime_error(kWhat + ": " + reason);
}

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f mm", v * 1e3);
  return buf;
}

std::string deg(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f deg", rad * 180 / kPi);
  return buf;
}

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Vector2d closest_on_segment(const Vector2d& a, const Vector2d& b, const Vector2d& x) {
  const Vector2d ab = b - a;
  const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return a + s * ab;
}

// One piece of the conduit boundary: the segment a-b, or the minor circular arc from a to
// b about c (radius r).
struct Piece {
  std::string name;
  Vector2d a, b;
  bool arc = false;
  Vector2d c = Vector2d::Zero();
  double r = 0;
};

// Is the direction x - c between the arc's end rays (the arc is shorter than pi)?
bool in_sector(const Piece& p, const Vector2d& x) {
  const Vector2d ua = p.a - p.c, ub = p.b - p.c, v = x - p.c;
  const double s = cross(ua, ub) >= 0 ? 1 : -1;
  return s * cross(ua, v) >= 0 && s * cross(v, ub) >= 0;
}

Vector2d closest_on(const Piece& p, const Vector2d& x) {
  if (!p.arc) return closest_on_segment(p.a, p.b, x);
  const Vector2d v = x - p.c;
  if (v.norm() > 0 && in_sector(p, x)) return p.c + p.r * v.normalized();
  return (x - p.a).norm() <= (x - p.b).norm() ? p.a : p.b;
}

// A point where the segment p0-p1 properly crosses the piece, if any.
std::optional<Vector2d> crossing(const Vector2d& p0, const Vector2d& p1, const Piece& p) {
  const Vector2d D = p1 - p0;
  if (!p.arc) {
    const Vector2d E = p.b - p.a;
    const double den = cross(D, E);
    if (den == 0) return std::nullopt;  // parallel: touching is a zero distance, found below
    const double u = cross(p.a - p0, E) / den, v = cross(p.a - p0, D) / den;
    if (u >= 0 && u <= 1 && v >= 0 && v <= 1) return p0 + u * D;
    return std::nullopt;
  }
  // |p0 + u D - c|^2 = r^2, u in [0, 1], in the arc's sector.
  const Vector2d f = p0 - p.c;
  const double a = D.squaredNorm(), b = f.dot(D), cc = f.squaredNorm() - p.r * p.r;
  const double disc = b * b - a * cc;
  if (disc < 0) return std::nullopt;
  for (double sgn : {-1.0, 1.0}) {
    const double u = (-b + sgn * std::sqrt(disc)) / a;
    const Vector2d x = p0 + u * D;
    if (u >= 0 && u <= 1 && in_sector(p, x)) return x;
  }
  return std::nullopt;
}

struct Closest {
  double d = kInf;
  Vector2d a, b;  // on the first and the second body
};

void keep(Closest& best, const Vector2d& a, const Vector2d& b) {
  const double d = (a - b).norm();
  if (d < best.d) best = {d, a, b};
}

// Distance between the segment p0-p1 and a piece that it does not cross. Candidates: the
// segment's ends to the piece, the piece's ends to the segment and, for an arc, the foot
// of its centre on the segment (where the distance to the circle is extremal).
Closest segment_piece_distance(const Vector2d& p0, const Vector2d& p1, const Piece& p) {
  Closest best;
  keep(best, p0, closest_on(p, p0));
  keep(best, p1, closest_on(p, p1));
  keep(best, closest_on_segment(p0, p1, p.a), p.a);
  keep(best, closest_on_segment(p0, p1, p.b), p.b);
  if (p.arc) {
    const Vector2d f = closest_on_segment(p0, p1, p.c);
    if (in_sector(p, f)) keep(best, f, closest_on(p, f));
  }
  return best;
}

// Inside the convex counter-clockwise quadrilateral q (strictly).
bool inside_quad(const std::array<Vector2d, 4>& q, const Vector2d& x) {
  for (int i = 0; i < 4; ++i)
    if (cross(q[(i + 1) % 4] - q[i], x - q[i]) <= 0) return false;
  return true;
}

double quad_boundary_distance(const std::array<Vector2d, 4>& q, const Vector2d& x) {
  double d = kInf;
  for (int i = 0; i < 4; ++i) d = std::min(d, (x - closest_on_segment(q[i], q[(i + 1) % 4], x)).norm());
  return d;
}

// The conduit's upper wall from the inlet to the outlet: vertices V[0..n] and, per
// segment V[i]-V[i+1], the arc centre if it is an arc, and a name. The lower wall is the
// mirror image.
struct Profile {
  std::vector<Vector2d> v;
  std::vector<std::optional<Vector2d>> centre;
  std::vector<std::string> name;
};

struct Layout {
  BileafletChannelPoints pts;
  bool expanding = false;
  Profile upper;
  std::vector<Piece> pieces;  // the whole conduit boundary
};

Layout layout(const BileafletChannelGeometry& g) {
  Layout L;
  auto& p = L.pts;
  p.valve_plane_x = g.upstream_length;
  p.pivot_upper = {g.upstream_length, g.pivot_y};
  p.pivot_lower = {g.upstream_length, -g.pivot_y};
  p.inlet_radius = g.inlet_diameter / 2;
  p.outlet_radius = g.outlet_diameter / 2;
  p.orifice_radius = g.orifice_diameter / 2;
  p.housing_start = g.upstream_length - g.housing_length / 2;
  p.housing_end = g.upstream_length + g.housing_length / 2;
  p.total_length = g.upstream_length + g.downstream_length;
  L.expanding = g.outlet_diameter != g.inlet_diameter;
  p.expansion_end = L.expanding ? p.housing_end + g.expansion_length : p.housing_end;
  // Reverse curve: each arc turns by alpha, tan(alpha / 2) = dR / L_e, rho sin(alpha) = L_e / 2.
  const double dR = p.outlet_radius - p.inlet_radius;
  const double alpha = 2 * std::atan2(dR, g.expansion_length);
  p.expansion_arc_radius = L.expanding ? g.expansion_length / (2 * std::sin(alpha)) : 0;
  const double rho = p.expansion_arc_radius;
  p.expansion_arc_centers[0] = {p.housing_end, p.inlet_radius + rho};
  p.expansion_arc_centers[1] = {p.expansion_end, p.outlet_radius - rho};

  Profile& u = L.upper;
  auto add = [&](Vector2d x, std::optional<Vector2d> c, const char* name) {
    u.v.push_back(x);
    u.centre.push_back(c);
    u.name.push_back(name);
  };
  const double Rin = p.inlet_radius, Ro = p.orifice_radius, ch = g.housing_chamfer;
  u.v.push_back({0, Rin});
  add({p.housing_start, Rin}, std::nullopt, "upstream wall");
  add({p.housing_start + ch, Ro}, std::nullopt, "housing");
  add({p.housing_end - ch, Ro}, std::nullopt, "housing");
  add({p.housing_end, Rin}, std::nullopt, "housing");
  if (L.expanding) {
    add({p.housing_end + g.expansion_length / 2, 0.5 * (Rin + p.outlet_radius)},
        p.expansion_arc_centers[0], "expansion");
    add({p.expansion_end, p.outlet_radius}, p.expansion_arc_centers[1], "expansion");
  }
  add({p.total_length, p.outlet_radius}, std::nullopt, "downstream wall");

  const auto mirror = [](const Vector2d& x) { return Vector2d(x.x(), -x.y()); };
  for (int side : {1, -1})
    for (std::size_t i = 0; i + 1 < u.v.size(); ++i) {
      Piece piece{u.name[i], u.v[i], u.v[i + 1]};
      if (u.centre[i]) piece.arc = true, piece.c = *u.centre[i], piece.r = rho;
      if (side < 0) piece.a = mirror(piece.a), piece.b = mirror(piece.b), piece.c = mirror(piece.c);
      L.pieces.push_back(piece);
    }
  L.pieces.push_back({"inlet", mirror(u.v.front()), u.v.front()});
  L.pieces.push_back({"outlet", mirror(u.v.back()), u.v.back()});
  return L;
}

// The upper wall's y at x (the profile is a graph over x; a chamfer of zero length is a
// vertical step, taken at its upper end).
double wall_radius(const Layout& L, double x) {
  const Profile& u = L.upper;
  for (std::size_t i = 0; i + 1 < u.v.size(); ++i) {
    const Vector2d a = u.v[i], b = u.v[i + 1];
    if (x < a.x() || x > b.x() || b.x() == a.x()) continue;
    if (!u.centre[i]) return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
    const Vector2d c = *u.centre[i];
    const double rho = L.pts.expansion_arc_radius;
    const double s = std::sqrt(std::max(0.0, rho * rho - (x - c.x()) * (x - c.x())));
    return c.y() > a.y() ? c.y() - s : c.y() + s;  // centre outside (first) or inside (second arc)
  }
  return u.v.back().y();
}

bool inside_conduit(const Layout& L, const Vector2d& x) {
  return x.x() > 0 && x.x() < L.pts.total_length && std::abs(x.y()) < wall_radius(L, x.x());
}

// Signed gap between a leaflet and the conduit boundary.
BileafletGap boundary_gap(const Layout& L, const std::array<Vector2d, 4>& q) {
  // Overlap: a corner outside the fluid, a boundary vertex inside the leaflet, or a crossing.
  bool overlap = false;
  double depth = 0;
  BileafletGap hit{0, q[0], q[0], ""};
  auto nearest_piece = [&](const Vector2d& x) {
    const Piece* best = &L.pieces.front();
    for (const auto& p : L.pieces)
      if ((x - closest_on(p, x)).norm() < (x - closest_on(*best, x)).norm()) best = &p;
    return best;
  };
  for (const auto& x : q)
    if (!inside_conduit(L, x)) {
      const Piece* p = nearest_piece(x);
      const double d = (x - closest_on(*p, x)).norm();
      if (!overlap || d > depth) hit = {0, x, x, p->name};
      overlap = true, depth = std::max(depth, d);
    }
  for (const auto& p : L.pieces)
    for (const Vector2d& x : {p.a, p.b})
      if (inside_quad(q, x)) {
        const double d = quad_boundary_distance(q, x);
        if (!overlap || d > depth) hit = {0, x, x, p.name};
        overlap = true, depth = std::max(depth, d);
      }
  // An arc bulging into an edge without a corner on either side: its deepest point is where
  // its tangent is parallel to that edge.
  for (const auto& p : L.pieces)
    for (int i = 0; i < 4 && p.arc; ++i) {
      const Vector2d e = q[(i + 1) % 4] - q[i], n = Vector2d(e.y(), -e.x()).normalized();
      for (const auto& x : std::array<Vector2d, 2>{p.c + p.r * n, p.c - p.r * n})
        if (in_sector(p, x) && inside_quad(q, x)) {
          const double d = quad_boundary_distance(q, x);
          if (!overlap || d > depth) hit = {0, x, x, p.name};
          overlap = true, depth = std::max(depth, d);
        }
    }
  for (int i = 0; i < 4 && !overlap; ++i)
    for (const auto& p : L.pieces)
      if (const auto x = crossing(q[i], q[(i + 1) % 4], p)) {
        hit = {0, *x, *x, p.name};
        overlap = true;
        break;
      }
  if (overlap) {
    hit.value = -depth;
    return hit;
  }
  BileafletGap best{kInf, q[0], q[0], ""};
  for (int i = 0; i < 4; ++i)
    for (const auto& p : L.pieces) {
      const Closest c = segment_piece_distance(q[i], q[(i + 1) % 4], p);
      if (c.d < best.value) best = {c.d, c.a, c.b, p.name};
    }
  return best;
}

// Signed gap between two convex counter-clockwise quadrilaterals: the separating-axis test
// over the edge normals gives the penetration depth when they overlap; otherwise the
// distance is attained between a vertex of one and an edge of the other.
BileafletGap leaflet_gap(const std::array<Vector2d, 4>& A, const std::array<Vector2d, 4>& B) {
  double depth = kInf;
  bool separated = false;
  for (int k = 0; k < 2 && !separated; ++k) {
    const auto& P = k == 0 ? A : B;
    const auto& Q = k == 0 ? B : A;
    for (int i = 0; i < 4; ++i) {
      const Vector2d e = P[(i + 1) % 4] - P[i];
      const Vector2d n = Vector2d(e.y(), -e.x()).normalized();  // outward for CCW
      double sep = kInf;
      for (const auto& x : Q) sep = std::min(sep, n.dot(x - P[i]));
      if (sep > 0) {
        separated = true;
        break;
      }
      depth = std::min(depth, -sep);
    }
  }
  if (!separated) {  // a = b: the corner deepest inside the other leaflet (A[0] if none is)
    Vector2d x = A[0];
    double deepest = -1;
    for (int k = 0; k < 2; ++k)
      for (const auto& v : k == 0 ? A : B)
        if (const auto& other = k == 0 ? B : A; inside_quad(other, v) && quad_boundary_distance(other, v) > deepest)
          deepest = quad_boundary_distance(other, v), x = v;
    return {-depth, x, x, "leaflet_lower"};
  }
  BileafletGap best{kInf, A[0], B[0], "leaflet_lower"};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vector2d pb = closest_on_segment(B[j], B[(j + 1) % 4], A[i]);
      if ((A[i] - pb).norm() < best.value) best.value = (A[i] - pb).norm(), best.a = A[i], best.b = pb;
      const Vector2d pa = closest_on_segment(A[j], A[(j + 1) % 4], B[i]);
      if ((B[i] - pa).norm() < best.value) best.value = (B[i] - pa).norm(), best.a = pa, best.b = B[i];
    }
  return best;
}

// Throws GeometryError naming `name` unless `ok`.
void require_that(bool ok, const char* name, const std::string& reason) {
  if (!ok) throw GeometryError(kWhat, name, reason);
}

void validate_dimensions(const BileafletChannelGeometry& g) {
  check_bileaflet_conduit(g);
  require(g.leaflet_chord > 0, "leaflet_chord must be positive");
  require(g.leaflet_thickness > 0, "leaflet_thickness must be positive");
  require(g.leaflet_thickness < g.leaflet_chord, "leaflet_thickness must be below leaflet_chord");
  require(g.pivot_offset >= 0 && g.pivot_offset <= g.leaflet_chord,
          "pivot_offset must be in [0, leaflet_chord]");
  require(g.pivot_y > 0 && g.pivot_y < g.orifice_diameter / 2,
          "pivot_y must be in (0, orifice_diameter / 2)");
  require(std::isfinite(g.phi_upper), "phi_upper must be finite");
  require(std::isfinite(g.phi_lower), "phi_lower must be finite");
}

void validate_gaps(const BileafletChannelGeometry& g, const BileafletGaps& gaps) {
  const std::string angles = "phi_upper " + deg(g.phi_upper) + ", phi_lower " + deg(g.phi_lower);
  require(gaps.leaflets.value >= 0,
          "the leaflets overlap by " + mm(-gaps.leaflets.value) + " (" + angles +
              "; change phi_upper/phi_lower, leaflet_chord or pivot_y)");
  require(gaps.leaflets.value >= g.min_gap, "leaflet-to-leaflet gap " + mm(gaps.leaflets.value) +
                                                " is below min_gap " + mm(g.min_gap) + " (" + angles + ")");
  for (const auto& [gap, name, phi, angle] :
       {std::tuple{gaps.upper_wall, "leaflet_upper", "phi_upper", g.phi_upper},
        std::tuple{gaps.lower_wall, "leaflet_lower", "phi_lower", g.phi_lower}}) {
    const std::string at = std::string(phi) + " " + deg(angle);
    require(gap.value >= 0, std::string(name) + " overlaps the " + gap.where + " by " + mm(-gap.value) +
                                " (" + at + "; change " + phi + ", pivot_y, pivot_offset or leaflet_chord)");
    require(gap.value >= g.min_gap, std::string(name) + "-to-wall gap " + mm(gap.value) + " at the " +
                                        gap.where + " is below min_gap " + mm(g.min_gap) + " (" + at + ")");
  }
}

struct Curves {
  std::vector<int> upper, lower, walls, housing;  // walls: every non-leaflet boundary curve
  double longest_wall = 0;
};

// The end points of a set of curves (for Distance fields, which sample curves without
// their ends).
std::vector<double> end_points(const std::vector<int>& curves) {
  gmsh::vectorpair dt, pts;
  for (int c : curves) dt.push_back({1, c});
  gmsh::model::getBoundary(dt, pts, false, false, false);
  std::vector<double> tags;
  for (const auto& p : pts) tags.push_back(std::abs(p.second));
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  return tags;
}

Curves build_geometry(const BileafletChannelGeometry& g, const Layout& L) {
  namespace occ = gmsh::model::occ;
  const Profile& u = L.upper;
  const std::size_t n = u.v.size();
  std::vector<int> top, bottom;
  for (const auto& v : u.v) {
    top.push_back(occ::addPoint(v.x(), v.y(), 0));
    bottom.push_back(occ::addPoint(v.x(), -v.y(), 0));
  }
  auto piece = [&](int from, int to, std::size_t i, double side) {
    if (!u.centre[i]) return occ::addLine(from, to);
    return occ::addCircleArc(from, occ::addPoint(u.centre[i]->x(), side * u.centre[i]->y(), 0), to);
  };
  std::vector<int> loop;  // counter-clockwise: lower wall, outlet, upper wall, inlet
  for (std::size_t i = 0; i + 1 < n; ++i) loop.push_back(piece(bottom[i], bottom[i + 1], i, -1));
  loop.push_back(occ::addLine(bottom[n - 1], top[n - 1]));
  for (std::size_t i = n - 1; i-- > 0;) loop.push_back(piece(top[i + 1], top[i], i, 1));
  loop.push_back(occ::addLine(top[0], bottom[0]));
  const int conduit = occ::addPlaneSurface({occ::addCurveLoop(loop)});

  const auto qu = bileaflet_outline(g, BileafletLeaflet::upper);
  const auto ql = bileaflet_outline(g, BileafletLeaflet::lower);
  gmsh::vectorpair tools;
  for (const auto* q : {&qu, &ql}) {
    std::vector<int> corners, edges;
    for (const auto& x : *q) corners.push_back(occ::addPoint(x.x(), x.y(), 0));
    for (int i = 0; i < 4; ++i) edges.push_back(occ::addLine(corners[i], corners[(i + 1) % 4]));
    tools.push_back({2, occ::addPlaneSurface({occ::addCurveLoop(edges)})});
  }
  gmsh::vectorpair fluid;
  std::vector<gmsh::vectorpair> map;
  occ::cut({{2, conduit}}, tools, fluid, map);
  occ::synchronize();
  require(fluid.size() == 1, "cutting the leaflets out did not leave one fluid surface");

  const double tol = 1e-9, Lt = L.pts.total_length;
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
    int tag = kBileafletWall;
    if (std::abs(x.x()) < tol) tag = kBileafletInlet;
    else if (std::abs(x.x() - Lt) < tol) tag = kBileafletOutlet;
    else if (quad_boundary_distance(qu, x) < tol) tag = kBileafletLeafletUpper;
    else if (quad_boundary_distance(ql, x) < tol) tag = kBileafletLeafletLower;
    groups[tag].push_back(c);
    if (tag == kBileafletLeafletUpper) out.upper.push_back(c);
    else if (tag == kBileafletLeafletLower) out.lower.push_back(c);
    else {
      out.walls.push_back(c);
      double x0, y0, z0, x1, y1, z1;
      gmsh::model::getBoundingBox(1, c, x0, y0, z0, x1, y1, z1);
      out.longest_wall = std::max(out.longest_wall, std::hypot(x1 - x0, y1 - y0));
      if (tag == kBileafletWall && x.x() > L.pts.housing_start && x.x() < L.pts.housing_end)
        out.housing.push_back(c);
    }
  }
  add_physical_groups(kWhat,
                      {{kBileafletInlet, "inlet"},
                       {kBileafletOutlet, "outlet"},
                       {kBileafletWall, "wall"},
                       {kBileafletLeafletUpper, "leaflet_upper"},
                       {kBileafletLeafletLower, "leaflet_lower"}},
                      groups, fluid[0].second, kBileafletFluid);
  return out;
}

// Distance to a set of curves and their end points, the curves sampled at `spacing` (the
// longest one is `length` long); capped at 20000 samples per curve.
int distance_to_curves(const std::vector<int>& curves, double length, double spacing) {
  namespace field = gmsh::model::mesh::field;
  const int dist = field::add("Distance");
  field::setNumbers(dist, "CurvesList", std::vector<double>(curves.begin(), curves.end()));
  field::setNumbers(dist, "PointsList", end_points(curves));
  field::setNumber(dist, "NumPointsPerCurve", std::min(20000.0, std::ceil(length / spacing) + 2));
  return dist;
}

// Background size: the minimum of
//  * leaflet faces h_leaflet and housing h_housing, growing to h_far over refine_distance;
//  * leaflet edges (inner and outer): h_gap within t of the edge's midpoint (the corners
//    lie t/2 from it), growing with slope kGrowth;
//  * per pair of bodies (A, B) = (upper, lower), (upper, walls), (lower, walls):
//    (d_A + d_B) / kCellsAcross. In a gap of width w, d_A + d_B ~ w along the gap, so the
//    gap gets cells of w / 4; elsewhere the sum grows, so the field is local to narrow gaps
//    whatever their shape (corner to corner, corner to wall, or a long parallel slit). The
//    distances are sampled every w_A / 4 (at most h_leaflet, h_housing) along the curves,
//    w_A the smallest gap of that body, and include the curves' end points (the corners),
//    so the sampled sum overestimates a throat's width by < 3 %.
void set_size_fields(const BileafletChannelGeometry& g, const Curves& c, const BileafletGaps& gaps) {
  namespace field = gmsh::model::mesh::field;
  const double t = g.leaflet_thickness, R = g.refine_distance, chord = g.leaflet_chord;
  std::vector<int> leaflets = c.upper;
  leaflets.insert(leaflets.end(), c.lower.begin(), c.lower.end());
  std::vector<double> list;
  list.push_back(threshold_field(distance_to_curves(leaflets, chord, g.h_leaflet / 2), g.h_leaflet, g.h_far, 0, R));
  if (!c.housing.empty())
    list.push_back(threshold_field(distance_to_curves(c.housing, g.housing_length, g.h_housing / 2), g.h_housing,
                             g.h_far, 0, R));
  for (auto which : {BileafletLeaflet::upper, BileafletLeaflet::lower}) {
    const auto q = bileaflet_outline(g, which);
    for (const auto& mid : std::array<Vector2d, 2>{0.5 * (q[0] + q[3]), 0.5 * (q[1] + q[2])})
      list.push_back(threshold_field(distance_to_point_field(mid), g.h_gap, g.h_far, t,
                               t + (g.h_far - g.h_gap) / kGrowth));
  }
  // A gap of width 0 (min_gap = 0) still samples at a finite spacing.
  const double w_floor = 1e-4 * chord;
  const double w_upper = std::max(w_floor, std::min(gaps.leaflets.value, gaps.upper_wall.value));
  const double w_lower = std::max(w_floor, std::min(gaps.leaflets.value, gaps.lower_wall.value));
  const double w_walls = std::max(w_floor, std::min(gaps.upper_wall.value, gaps.lower_wall.value));
  const int du = distance_to_curves(c.upper, chord, std::min(g.h_leaflet, w_upper / 4));
  const int dl = distance_to_curves(c.lower, chord, std::min(g.h_leaflet, w_lower / 4));
  const int dw = distance_to_curves(c.walls, c.longest_wall, std::min(g.h_housing, w_walls / 4));
  for (const auto& [a, b] : {std::pair{du, dl}, std::pair{du, dw}, std::pair{dl, dw}}) {
    const int f = field::add("MathEval");
    field::setString(f, "F", "(F" + std::to_string(a) + "+F" + std::to_string(b) + ")/" +
                                 std::to_string(int(kCellsAcross)));
    list.push_back(f);
  }
  const int min = field::add("Min");
  field::setNumbers(min, "FieldsList", list);
  field::setAsBackgroundMesh(min);
}
}  // namespace

BileafletChannelPoints bileaflet_channel_points(const BileafletChannelGeometry& g) {
  return layout(g).pts;
}

void check_bileaflet_conduit(const BileafletChannelGeometry& g) {
  const std::pair<const char*, double> positive[] = {
      {"inlet_diameter", g.inlet_diameter},     {"outlet_diameter", g.outlet_diameter},
      {"upstream_length", g.upstream_length},   {"downstream_length", g.downstream_length},
      {"expansion_length", g.expansion_length}, {"orifice_diameter", g.orifice_diameter},
      {"housing_length", g.housing_length},     {"h_far", g.h_far},
      {"h_leaflet", g.h_leaflet},               {"h_gap", g.h_gap},
      {"h_housing", g.h_housing},               {"refine_distance", g.refine_distance}};
  for (const auto& [name, v] : positive) require_positive(kWhat, name, v);
  require_positive(kWhat, "housing_chamfer", g.housing_chamfer, true);
  require_positive(kWhat, "min_gap", g.min_gap, true);
  const auto n = [](double v) { return geometry_number(v); };
  require_that(g.orifice_diameter < g.inlet_diameter, "orifice_diameter",
               "must be below inlet_diameter (" + n(g.inlet_diameter) + " m: the housing steps in), got " +
                   n(g.orifice_diameter));
  require_that(g.outlet_diameter >= g.inlet_diameter, "outlet_diameter",
               "must be >= inlet_diameter (" + n(g.inlet_diameter) + " m: a straight or expanding conduit), got " +
                   n(g.outlet_diameter));
  require_that(2 * g.housing_chamfer < g.housing_length, "housing_chamfer",
               "must be below housing_length / 2 (" + n(g.housing_length / 2) + " m), got " + n(g.housing_chamfer));
  require_that(g.housing_length / 2 < g.upstream_length, "housing_length",
               "must be below 2 upstream_length (" + n(2 * g.upstream_length) + " m: the housing starts after the "
               "inlet), got " + n(g.housing_length));
  const bool expanding = g.outlet_diameter != g.inlet_diameter;
  const double dr = (g.outlet_diameter - g.inlet_diameter) / 2;
  require_that(!expanding || g.expansion_length > dr, "expansion_length",
               "must exceed (outlet_diameter - inlet_diameter) / 2 = " + n(dr) + " m (arcs turning < 90 deg), got " +
                   n(g.expansion_length));
  const double needed = g.housing_length / 2 + (expanding ? g.expansion_length : 0.0);
  require_that(needed < g.downstream_length, "downstream_length",
               "must exceed housing_length / 2" + std::string(expanding ? " + expansion_length" : "") + " = " +
                   n(needed) + " m, got " + n(g.downstream_length));
  for (const auto& [name, h] : {std::pair{"h_far", g.h_far}, std::pair{"h_leaflet", g.h_leaflet},
                                std::pair{"h_gap", g.h_gap}, std::pair{"h_housing", g.h_housing}})
    require_size_within(kWhat, name, h, "orifice_diameter", g.orifice_diameter);
}

BileafletClosingFit bileaflet_closing_fit(const BileafletChannelGeometry& g, double phi_closed,
                                          double tip_gap, double outer_clearance) {
  const double Ro = g.orifice_diameter / 2, t = g.leaflet_thickness, e = g.pivot_offset;
  const double s = std::sin(phi_closed), c = std::cos(phi_closed);
  return {(Ro - outer_clearance - tip_gap / 2 - t * s) / c, Ro - outer_clearance - e * c - t / 2 * s};
}

std::array<Eigen::Vector2d, 4> bileaflet_outline(const BileafletChannelGeometry& g,
                                                 BileafletLeaflet which) {
  const bool up = which == BileafletLeaflet::upper;
  const double phi = up ? g.phi_upper : g.phi_lower;
  const Vector2d P(g.upstream_length, up ? g.pivot_y : -g.pivot_y);
  const Vector2d d(std::sin(phi), up ? -std::cos(phi) : std::cos(phi));
  const Vector2d n(-d.y(), d.x());
  const double e = g.pivot_offset, in = g.leaflet_chord - g.pivot_offset, h = g.leaflet_thickness / 2;
  return {P - e * d - h * n, P + in * d - h * n, P + in * d + h * n, P - e * d + h * n};
}

BileafletGaps bileaflet_gaps(const BileafletChannelGeometry& g) {
  const Layout L = layout(g);
  const auto qu = bileaflet_outline(g, BileafletLeaflet::upper);
  const auto ql = bileaflet_outline(g, BileafletLeaflet::lower);
  return {leaflet_gap(qu, ql), boundary_gap(L, qu), boundary_gap(L, ql)};
}

Mesh mesh_bileaflet_channel(const BileafletChannelGeometry& g) {
  validate_dimensions(g);
  const BileafletGaps gaps = bileaflet_gaps(g);
  validate_gaps(g, gaps);
  const Layout L = layout(g);
  Mesh m = mesh_with_gmsh(kWhat, [&] {
    const Curves curves = build_geometry(g, L);
    set_size_fields(g, curves, gaps);
    generate_curved_triangles_from_fields();
  });
  check_cells(m, kWhat);
  return m;
}

}  // namespace valvefsi::mesh
