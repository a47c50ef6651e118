// The bileaflet valve mesh, checked by what it measures: the closing geometry of the
// defaults, the gaps against closed forms, and per mesh (closed, open, and one leaflet
// half open, in the straight and the expanding conduit) the fluid area and boundary lengths
// against closed forms, the groups, the cell quality and the cells across every gap.

#include "mesh/bileaflet_channel.hpp"
#include "mesh/measure.hpp"
#include "mesh/mesh_validation.hpp"
#include "mesh/quality.hpp"

#include "tests/support/message_of.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <ostream>
#include <string>
#include <utility>

using namespace valvefsi::mesh;
using valvefsi::testsupport::message_of;
using Eigen::Vector2d;

namespace {

constexpr double kPi = std::numbers::pi;
double rad(double deg) { return deg * kPi / 180; }
double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

BileafletChannelGeometry geometry(bool expanding, double phi_upper_deg, double phi_lower_deg) {
  BileafletChannelGeometry g;
  if (expanding) g.outlet_diameter = 0.040;
  g.phi_upper = rad(phi_upper_deg);
  g.phi_lower = rad(phi_lower_deg);
  return g;
}

// The expansion's reverse curve, computed here from its definition: arcs of radius rho
// turning by alpha, tan(alpha / 2) = dR / L_e, rho sin(alpha) = L_e / 2.
struct Ramp {
  double alpha, rho;
  Vector2d c1, c2;  // upper wall's arc centres
};
Ramp ramp(const BileafletChannelGeometry& g) {
  const double Rin = g.inlet_diameter / 2, Rout = g.outlet_diameter / 2, Le = g.expansion_length;
  const double x0 = g.upstream_length + g.housing_length / 2;
  const double alpha = 2 * std::atan((Rout - Rin) / Le), rho = Le / (2 * std::sin(alpha));
  return {alpha, rho, {x0, Rin + rho}, {x0 + Le, Rout - rho}};
}

// Conduit minus housing minus the two leaflet rectangles, in closed form.
double exact_fluid_area(const BileafletChannelGeometry& g) {
  const double Rin = g.inlet_diameter / 2, Rout = g.outlet_diameter / 2, Ro = g.orifice_diameter / 2;
  const double L = g.upstream_length + g.downstream_length, x1 = g.upstream_length + g.housing_length / 2;
  // Housing ring, per side: a trapezoid of height Rin - Ro, parallel sides Lh and Lh - 2 ch.
  const double housing = (Rin - Ro) * (g.housing_length - g.housing_chamfer);
  // Upper half: Rin up to the housing's end, then straight, or the point-symmetric ramp
  // (mean radius over L_e) and Rout to the outlet.
  const double half = g.outlet_diameter == g.inlet_diameter
                          ? Rin * L - housing
                          : Rin * x1 - housing + g.expansion_length * (Rin + Rout) / 2 +
                                Rout * (L - x1 - g.expansion_length);
  return 2 * half - 2 * g.leaflet_chord * g.leaflet_thickness;
}

double exact_wall_length(const BileafletChannelGeometry& g) {
  const double Rin = g.inlet_diameter / 2, Ro = g.orifice_diameter / 2, ch = g.housing_chamfer;
  const double L = g.upstream_length + g.downstream_length, Lh = g.housing_length;
  const double x0 = g.upstream_length - Lh / 2, x1 = g.upstream_length + Lh / 2;
  const double housing = 2 * std::hypot(ch, Rin - Ro) + Lh - 2 * ch;
  const double downstream = g.outlet_diameter == g.inlet_diameter
                                ? L - x1
                                : 2 * ramp(g).rho * ramp(g).alpha + L - x1 - g.expansion_length;
  return 2 * (x0 + housing + downstream);
}

// P2 area minus exact area from the edges on one circle (centre c, radius r): each replaces
// its circular segment by the parabolic one (4/3 of the triangle v0, mid, v1); `sign` +1
// when the segment lies outside the fluid (centre outside), -1 when inside.
struct ArcDefect {
  double defect = 0;
  int edges = 0;
};
ArcDefect p2_arc_defect(const Mesh& m, const Vector2d& c, double r, double sign) {
  ArcDefect d;
  const int wall = m.tag("wall");
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    if (m.facet_group[f] != wall) continue;
    const Vector2d &v0 = m.nodes[m.facets[f][0]], &v1 = m.nodes[m.facets[f][1]], &mid = m.nodes[m.facets[f][2]];
    if (std::abs((v0 - c).norm() - r) > 1e-12 || std::abs((v1 - c).norm() - r) > 1e-12 ||
        std::abs((mid - c).norm() - r) > 1e-12)
      continue;
    const double th = 2 * std::asin((v1 - v0).norm() / (2 * r));
    d.defect += sign * (0.5 * r * r * (th - std::sin(th)) - 4.0 / 3 * 0.5 * std::abs(cross(v1 - v0, mid - v0)));
    ++d.edges;
  }
  return d;
}

double polygon_distance(const std::array<Vector2d, 4>& q, const Vector2d& x) {
  double d = 1e300;
  for (int i = 0; i < 4; ++i) {
    const Vector2d a = q[i], b = q[(i + 1) % 4];
    const double s = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    d = std::min(d, (x - a - s * (b - a)).norm());
  }
  return d;
}

bool segments_cross(const Vector2d& p0, const Vector2d& p1, const Vector2d& q0, const Vector2d& q1) {
  const double d1 = cross(p1 - p0, q0 - p0), d2 = cross(p1 - p0, q1 - p0);
  const double d3 = cross(q1 - q0, p0 - q0), d4 = cross(q1 - q0, p1 - q0);
  return d1 * d2 < 0 && d3 * d4 < 0;
}

bool in_triangle(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& x) {
  return cross(b - a, x - a) > 0 && cross(c - b, x - b) > 0 && cross(a - c, x - c) > 0;
}

// The cells the open segment a-b (the gap) passes through, and the longest vertex edge among
// them: a gap of width w with cells of edges <= w / 2 has >= 2 cells across on every path.
// The cells at a gap are straight (leaflets and housing are polygons), so the vertex
// triangles are the cells.
struct Across {
  int cells = 0;
  double h_max = 0;
};
Across cells_across(const Mesh& m, const Vector2d& a, const Vector2d& b) {
  const Vector2d p = a + 1e-6 * (b - a), q = b - 1e-6 * (b - a);  // off the bodies
  Across r;
  for (int c = 0; c < m.num_cells(); ++c) {
    const Vector2d &x0 = m.nodes[m.cells[c][0]], &x1 = m.nodes[m.cells[c][1]], &x2 = m.nodes[m.cells[c][2]];
    const bool hit = in_triangle(x0, x1, x2, p) || in_triangle(x0, x1, x2, q) || segments_cross(p, q, x0, x1) ||
                     segments_cross(p, q, x1, x2) || segments_cross(p, q, x2, x0);
    if (!hit) continue;
    ++r.cells;
    r.h_max = std::max({r.h_max, (x1 - x0).norm(), (x2 - x1).norm(), (x0 - x2).norm()});
  }
  return r;
}

}  // namespace

TEST(BileafletChannel, DefaultsCloseTheFullSizeValve) {
  const BileafletChannelGeometry g;  // straight, both leaflets closed at 25°
  EXPECT_DOUBLE_EQ(g.phi_upper, rad(25));
  const auto fit = bileaflet_closing_fit(g, rad(25), 5e-5, 5e-5);
  std::printf("[ measure  ] closing fit: chord %.9f mm, pivot_y %.9f mm, e/c %.4f\n",
              1e3 * fit.leaflet_chord, 1e3 * fit.pivot_y, g.pivot_offset / fit.leaflet_chord);
  // The defaults are the fit rounded down to 1 nm.
  EXPECT_LE(g.leaflet_chord, fit.leaflet_chord);
  EXPECT_GT(g.leaflet_chord, fit.leaflet_chord - 1e-9);
  EXPECT_LE(g.pivot_y, fit.pivot_y);
  EXPECT_GT(g.pivot_y, fit.pivot_y - 1e-9);
  EXPECT_NEAR(fit.leaflet_chord, (0.0104 - 5e-5 - 2.5e-5 - 7e-4 * std::sin(rad(25))) / std::cos(rad(25)), 1e-15);
  const double e = g.pivot_offset / g.leaflet_chord;
  EXPECT_GT(e, 0.15);
  EXPECT_LT(e, 0.20);

  const auto p = bileaflet_channel_points(g);
  EXPECT_DOUBLE_EQ(p.total_length, 0.1);
  EXPECT_DOUBLE_EQ(p.orifice_radius, 0.0104);
  EXPECT_DOUBLE_EQ(p.pivot_upper.x(), 0.05);
  EXPECT_DOUBLE_EQ(p.pivot_lower.y(), -g.pivot_y);
  EXPECT_GT(p.pivot_upper.x(), p.housing_start);  // the pivot lies in the housing
  EXPECT_LT(p.pivot_upper.x(), p.housing_end);

  // Closed: the inner corners nearest the centre line ([1] upper, [2] lower, mirror images)
  // leave the tip gap, the outer ones the clearance to the orifice wall.
  const auto gaps = bileaflet_gaps(g);
  const auto qu = bileaflet_outline(g, BileafletLeaflet::upper);
  const auto ql = bileaflet_outline(g, BileafletLeaflet::lower);
  std::printf("[ measure  ] closed: tip gap %.6e m, clearance %.6e / %.6e m\n", gaps.leaflets.value,
              gaps.upper_wall.value, gaps.lower_wall.value);
  EXPECT_GE(gaps.leaflets.value, 5e-5);
  EXPECT_LT(gaps.leaflets.value, 5e-5 + 3e-9);
  EXPECT_NEAR(gaps.leaflets.value, 2 * qu[1].y(), 1e-18);
  EXPECT_NEAR((gaps.leaflets.a - qu[1]).norm(), 0, 1e-18);
  EXPECT_NEAR((gaps.leaflets.b - ql[2]).norm(), 0, 1e-18);
  for (const auto& w : {gaps.upper_wall, gaps.lower_wall}) {
    EXPECT_GE(w.value, 5e-5);
    EXPECT_LT(w.value, 5e-5 + 3e-9);
    EXPECT_EQ(w.where, "housing");
  }
  EXPECT_NEAR(gaps.upper_wall.value, 0.0104 - qu[3].y(), 1e-18);

  // Opening widens every gap (the corner heights fall monotonically above 25°), and the open
  // valve stays clear of the housing and of the other leaflet, in both conduits.
  double last_leaflets = 0, last_wall = 0;
  for (int deg = 25; deg <= 85; ++deg) {
    for (bool expanding : {false, true}) {
      const auto gg = bileaflet_gaps(geometry(expanding, deg, deg));
      EXPECT_GE(gg.leaflets.value, gaps.leaflets.value) << deg;
      EXPECT_GE(gg.upper_wall.value, gaps.upper_wall.value) << deg;
      EXPECT_NEAR(gg.upper_wall.value, gg.lower_wall.value, 1e-15) << deg;
      if (deg > 25 && !expanding) {
        EXPECT_GT(gg.leaflets.value, last_leaflets) << deg;
        EXPECT_GT(gg.upper_wall.value, last_wall) << deg;
      }
      if (!expanding) last_leaflets = gg.leaflets.value, last_wall = gg.upper_wall.value;
    }
  }
  const BileafletChannelGeometry open = geometry(false, 85, 85);
  const auto go = bileaflet_gaps(open);
  const auto qo = bileaflet_outline(open, BileafletLeaflet::upper);
  std::printf("[ measure  ] open 85 deg: leaflets %.4f mm apart, %.4f mm off the %s\n", 1e3 * go.leaflets.value,
              1e3 * go.upper_wall.value, go.upper_wall.where.c_str());
  EXPECT_NEAR(go.leaflets.value, 2 * qo[1].y(), 1e-15);  // corner to mirrored corner
  EXPECT_NEAR(go.upper_wall.value, 0.0104 - qo[3].y(), 1e-15);
  EXPECT_EQ(go.upper_wall.where, "housing");
  EXPECT_GT(go.leaflets.value, 0.014);
  EXPECT_GT(go.upper_wall.value, 0.0014);
}

TEST(BileafletChannel, OutlineFollowsTheAngleConvention) {
  const BileafletChannelGeometry g = geometry(false, 40, 70);
  const double c = g.leaflet_chord, e = g.pivot_offset, t = g.leaflet_thickness;
  for (auto which : {BileafletLeaflet::upper, BileafletLeaflet::lower}) {
    const bool up = which == BileafletLeaflet::upper;
    const double phi = up ? g.phi_upper : g.phi_lower;
    const Vector2d P(0.05, up ? g.pivot_y : -g.pivot_y);
    const Vector2d d(std::sin(phi), up ? -std::cos(phi) : std::cos(phi));
    const auto q = bileaflet_outline(g, which);
    // Inner edge centre at P + (c - e) d, outer at P - e d; a c x t rectangle, CCW.
    EXPECT_NEAR((0.5 * (q[1] + q[2]) - (P + (c - e) * d)).norm(), 0, 1e-17);
    EXPECT_NEAR((0.5 * (q[0] + q[3]) - (P - e * d)).norm(), 0, 1e-17);
    EXPECT_NEAR((q[1] - q[0]).norm(), c, 1e-15);
    EXPECT_NEAR((q[2] - q[1]).norm(), t, 1e-15);
    EXPECT_NEAR((q[1] - q[0]).dot(q[2] - q[1]), 0, 1e-19);
    EXPECT_GT(cross(q[1] - q[0], q[2] - q[1]), 0);
    // The inner edge is the one near the centre line and downstream of the pivot.
    EXPECT_LT(std::abs(0.5 * (q[1] + q[2]).y()), std::abs(P.y()));
    EXPECT_GT(0.5 * (q[1] + q[2]).x(), P.x());
  }
}

TEST(BileafletChannel, GapsAgreeWithSampledOutlines) {
  // Leaflet to leaflet, against the minimum over dense samples of one outline's distance to
  // the other; leaflet to wall: the housing's flat face y = ±R_o is nearest in these cases.
  for (const auto& [u, l] : {std::pair{40.0, 70.0}, std::pair{30.0, 80.0}, std::pair{60.0, 33.0}}) {
    const BileafletChannelGeometry g = geometry(false, u, l);
    const auto qu = bileaflet_outline(g, BileafletLeaflet::upper);
    const auto ql = bileaflet_outline(g, BileafletLeaflet::lower);
    double sampled = 1e300;
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k <= 4000; ++k) {
        const double s = k / 4000.0;
        sampled = std::min({sampled, polygon_distance(ql, (1 - s) * qu[i] + s * qu[(i + 1) % 4]),
                            polygon_distance(qu, (1 - s) * ql[i] + s * ql[(i + 1) % 4])});
      }
    const auto gaps = bileaflet_gaps(g);
    EXPECT_NEAR(gaps.leaflets.value, sampled, 1e-15) << u << "/" << l;
    EXPECT_NEAR((gaps.leaflets.b - gaps.leaflets.a).norm(), gaps.leaflets.value, 1e-15);
    double top = -1, bottom = 1;
    for (const auto& x : qu) top = std::max(top, x.y());
    for (const auto& x : ql) bottom = std::min(bottom, x.y());
    EXPECT_NEAR(gaps.upper_wall.value, 0.0104 - top, 1e-15) << u;
    EXPECT_NEAR(gaps.lower_wall.value, 0.0104 + bottom, 1e-15) << l;
    EXPECT_NEAR(gaps.upper_wall.b.y(), 0.0104, 1e-15);
  }
  // Overlaps are negative: well past closing, the inner corners cross the centre line and
  // the outer ones rise into the housing.
  const auto over = bileaflet_gaps(geometry(false, 15, 15));
  const double c = 0.011065961, e = 0.002, yp = 0.008389468, t = 7e-4;
  const double dip = yp - (c - e) * std::cos(rad(15)) - t / 2 * std::sin(rad(15));  // < 0
  EXPECT_LT(dip, 0);
  EXPECT_LT(over.leaflets.value, 0);
  EXPECT_LT(over.upper_wall.value, 0);
  EXPECT_EQ(over.upper_wall.where, "housing");
  EXPECT_NEAR(over.upper_wall.value, 0.0104 - (yp + e * std::cos(rad(15)) + t / 2 * std::sin(rad(15))), 1e-15);
  // Swung past the valve plane's normal (120°), the upper leaflet's inner edge pokes through
  // the expansion's first arc: the corner's depth beyond the circle about its centre.
  const BileafletChannelGeometry past = geometry(true, 120, 85);
  const auto gp = bileaflet_gaps(past);
  const Vector2d corner = bileaflet_outline(past, BileafletLeaflet::upper)[2];
  const Ramp r = ramp(past);
  std::printf("[ measure  ] 120 deg: %.4f mm at the %s\n", 1e3 * gp.upper_wall.value, gp.upper_wall.where.c_str());
  EXPECT_EQ(gp.upper_wall.where, "expansion");
  EXPECT_LT(gp.upper_wall.value, 0);
  EXPECT_NEAR(gp.upper_wall.value, (corner - r.c1).norm() - r.rho, 1e-15);
  EXPECT_NEAR((gp.upper_wall.a - corner).norm(), 0, 1e-18);
}

TEST(BileafletChannel, RejectsBadParametersNamingThem) {
  auto msg = [](auto edit) {
    BileafletChannelGeometry g;
    edit(g);
    return message_of([&] { mesh_bileaflet_channel(g); });
  };
  EXPECT_EQ(msg([](auto& g) { g.leaflet_thickness = 0; }), "bileaflet_channel: leaflet_thickness must be positive");
  EXPECT_EQ(msg([](auto& g) { g.inlet_diameter = -0.02; }), "bileaflet_channel: inlet_diameter must be > 0 and finite, got -0.02");
  EXPECT_EQ(msg([](auto& g) { g.h_gap = 0; }), "bileaflet_channel: h_gap must be > 0 and finite, got 0");
  EXPECT_EQ(msg([](auto& g) { g.downstream_length = 0; }), "bileaflet_channel: downstream_length must be > 0 and finite, got 0");
  EXPECT_EQ(msg([](auto& g) { g.outlet_diameter = 0.04, g.expansion_length = 0; }),
            "bileaflet_channel: expansion_length must be > 0 and finite, got 0");
  EXPECT_EQ(msg([](auto& g) { g.outlet_diameter = 0.04, g.expansion_length = 0.009; }).rfind(
                "bileaflet_channel: expansion_length must exceed", 0),
            0u);
  EXPECT_EQ(msg([](auto& g) { g.orifice_diameter = 0.0219; }).rfind("bileaflet_channel: orifice_diameter", 0), 0u);
  EXPECT_EQ(msg([](auto& g) { g.pivot_y = 0.0105; }), "bileaflet_channel: pivot_y must be in (0, orifice_diameter / 2)");
  EXPECT_EQ(msg([](auto& g) { g.pivot_offset = -1e-3; }), "bileaflet_channel: pivot_offset must be in [0, leaflet_chord]");
  EXPECT_EQ(msg([](auto& g) { g.phi_lower = NAN; }), "bileaflet_channel: phi_lower must be finite");
  EXPECT_EQ(msg([](auto& g) { g.housing_chamfer = 0.004; }),
            "bileaflet_channel: housing_chamfer must be below housing_length / 2 (0.003 m), got 0.004");
  EXPECT_EQ(msg([](auto& g) { g.h_far = 0.03; }),
            "bileaflet_channel: h_far must be <= orifice_diameter (0.0208 m: one cell across the channel at least), "
            "got 0.03");
}

TEST(BileafletChannel, RejectsOverlapsAndNarrowGaps) {
  auto msg = [](auto edit) {
    BileafletChannelGeometry g;
    edit(g);
    const std::string m = message_of([&] { mesh_bileaflet_channel(g); });
    std::printf("[ measure  ] %s\n", m.c_str());
    EXPECT_EQ(m.find('\n'), std::string::npos);
    return m;
  };
  // Closed past 25°: the inner edges cross.
  EXPECT_EQ(msg([](auto& g) { g.phi_upper = g.phi_lower = rad(24); }).rfind("bileaflet_channel: the leaflets overlap by ", 0),
            0u);
  // The thesis's tip gap itself is fine; a wider min_gap is not.
  EXPECT_EQ(msg([](auto& g) { g.min_gap = 1e-4; }),
            "bileaflet_channel: leaflet-to-leaflet gap 0.0500 mm is below min_gap 0.1000 mm (phi_upper 25.00 deg, "
            "phi_lower 25.00 deg)");
  // One leaflet a little past closing, the other open: its outer edge nears the housing.
  EXPECT_EQ(msg([](auto& g) { g.phi_upper = rad(24.5), g.phi_lower = rad(85); }),
            "bileaflet_channel: leaflet_upper-to-wall gap 0.0455 mm at the housing is below min_gap 0.0500 mm "
            "(phi_upper 24.50 deg)");
  // A pivot further from the outer edge lifts the outer edge into the housing.
  const std::string into = msg([](auto& g) { g.pivot_offset = 0.003; });
  EXPECT_EQ(into.rfind("bileaflet_channel: leaflet_upper overlaps the housing by ", 0), 0u) << into;
  EXPECT_NE(into.find("pivot_offset"), std::string::npos);
  // The lower leaflet alone, through the wall.
  EXPECT_EQ(msg([](auto& g) { g.phi_upper = rad(60), g.phi_lower = rad(10); })
                .rfind("bileaflet_channel: leaflet_lower overlaps the housing by ", 0),
            0u);
}

// One mesh per case; every check on it in one test, so each mesh is generated once.
struct MeshCase {
  const char* name;
  bool expanding;
  double phi_upper, phi_lower;  // [deg]
};

// gtest prints the parameter into ctest's test names: the case name, not its bytes.
void PrintTo(const MeshCase& c, std::ostream* os) { *os << c.name; }

class BileafletMesh : public testing::TestWithParam<MeshCase> {};

TEST_P(BileafletMesh, MeasuresMatchTheGeometry) {
  const MeshCase mc = GetParam();
  const BileafletChannelGeometry g = geometry(mc.expanding, mc.phi_upper, mc.phi_lower);
  const auto t0 = std::chrono::steady_clock::now();
  const Mesh m = mesh_bileaflet_channel(g);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // What a mesh read from a file must satisfy, a generated one does (mesh/mesh_validation.hpp).
  EXPECT_NO_THROW(check_mesh_topology(m, "bileaflet_channel"));

  // Groups exist, are non-empty and lie where they belong.
  for (const char* name : {"inlet", "outlet", "wall", "leaflet_upper", "leaflet_lower"}) {
    ASSERT_NO_THROW(m.tag(name)) << name;
    EXPECT_GT(std::count(m.facet_group.begin(), m.facet_group.end(), m.tag(name)), 0) << name;
  }
  EXPECT_EQ(m.tag("leaflet_upper"), kBileafletLeafletUpper);
  EXPECT_EQ(m.tag("leaflet_lower"), kBileafletLeafletLower);
  const double L = 0.1;
  for (int n : m.nodes_on(m.tag("inlet"))) EXPECT_NEAR(m.nodes[n].x(), 0, 1e-15);
  for (int n : m.nodes_on(m.tag("outlet"))) EXPECT_NEAR(m.nodes[n].x(), L, 1e-15);
  const auto qu = bileaflet_outline(g, BileafletLeaflet::upper);
  const auto ql = bileaflet_outline(g, BileafletLeaflet::lower);
  double off = 0;
  for (int n : m.nodes_on(m.tag("leaflet_upper"))) off = std::max(off, polygon_distance(qu, m.nodes[n]));
  for (int n : m.nodes_on(m.tag("leaflet_lower"))) off = std::max(off, polygon_distance(ql, m.nodes[n]));
  EXPECT_LT(off, 1e-15);

  // Area: closed form; for the expanding conduit also the P2 domain exactly (the parabolic
  // edges' defect on the four ramp arcs added).
  const double exact = exact_fluid_area(g), a = p2_area(m);
  double defect = 0;
  if (mc.expanding) {
    const Ramp r = ramp(g);
    const auto mirror = [](const Vector2d& x) { return Vector2d(x.x(), -x.y()); };
    // The first arcs' centres lie outside the fluid, the second ones' inside.
    for (const auto& [c, sign] : {std::pair{r.c1, 1.0}, std::pair{mirror(r.c1), 1.0}, std::pair{r.c2, -1.0},
                                  std::pair{mirror(r.c2), -1.0}}) {
      const ArcDefect d = p2_arc_defect(m, c, r.rho, sign);
      EXPECT_GE(d.edges, 10);  // mid nodes on the true arcs: every ramp edge is found
      EXPECT_NE(d.defect, 0);
      defect += d.defect;
    }
  }
  const double rel = (a - exact) / exact, rel_p2 = (a - exact - defect) / exact;

  // Lengths: each leaflet is its rectangle's perimeter; inlet, outlet, walls in closed form.
  const double perim = 2 * (g.leaflet_chord + g.leaflet_thickness);
  const double lu = p2_length(m, m.tag("leaflet_upper")), ll = p2_length(m, m.tag("leaflet_lower"));
  const double lw = p2_length(m, m.tag("wall")), lw_exact = exact_wall_length(g);
  EXPECT_NEAR(lu, perim, 1e-13 * perim);
  EXPECT_NEAR(ll, perim, 1e-13 * perim);
  EXPECT_NEAR(p2_length(m, m.tag("inlet")), g.inlet_diameter, 1e-15);
  EXPECT_NEAR(p2_length(m, m.tag("outlet")), g.outlet_diameter, 1e-15);

  // Cells: valid, well shaped.
  const auto q = cell_quality(m);
  const double qmin = *std::min_element(q.begin(), q.end()), jmin = min_scaled_jacobian(m);

  // Every gap: cells crossed by the segment that realises it, and their largest edge.
  const auto gaps = bileaflet_gaps(g);
  std::printf("[ measure  ] %s: %d nodes, %d cells, %.2f s; area rel. error %.2e (vs P2 domain %.2e); "
              "wall length rel. error %.2e; leaflet lengths - perimeter %.1e, %.1e m; min radius ratio %.3f, "
              "min scaled det J %.4f\n",
              mc.name, m.num_nodes(), m.num_cells(), seconds, rel, rel_p2, (lw - lw_exact) / lw_exact,
              lu - perim, ll - perim, qmin, jmin);
  for (const auto& [gap, name] : {std::pair{gaps.leaflets, "leaflet-leaflet"}, std::pair{gaps.upper_wall, "upper-wall"},
                                  std::pair{gaps.lower_wall, "lower-wall"}}) {
    const Across x = cells_across(m, gap.a, gap.b);
    std::printf("[ measure  ]   %s gap %.4f mm: %d cells crossed, largest edge %.4f mm = gap / %.2f\n", name,
                1e3 * gap.value, x.cells, 1e3 * x.h_max, gap.value / x.h_max);
    EXPECT_GE(x.cells, 2) << name;
    // Required: >= 2 cells across. The (d_A + d_B) / 4 gap fields give 3.1 .. 3.6 (measured,
    // also on a sweep of closing angles); 2.5 leaves Gmsh room without hiding a lost field.
    EXPECT_GE(gap.value / x.h_max, 2.5) << name;
  }
  EXPECT_LT(std::abs(rel_p2), 1e-12);
  // Straight boundaries are exact; the ramp's parabolic edges (h_far on rho = 13.3 mm)
  // approximate the arcs to measured 1.6e-9 .. 2.3e-9 in area, 3.4e-9 .. 4.1e-9 in length.
  EXPECT_LT(std::abs(rel), mc.expanding ? 5e-9 : 1e-13);
  EXPECT_NEAR(lw, lw_exact, (mc.expanding ? 1e-8 : 1e-13) * lw_exact);
  EXPECT_GT(qmin, 0.5);  // measured 0.63 .. 0.68
  EXPECT_GT(jmin, mc.expanding ? 0.9 : 1 - 1e-9);
  EXPECT_LT(seconds, 10.0);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BileafletMesh,
    testing::Values(MeshCase{"straight closed 25/25", false, 25, 25}, MeshCase{"straight open 85/85", false, 85, 85},
                    MeshCase{"straight 40/70", false, 40, 70}, MeshCase{"expanding closed 25/25", true, 25, 25},
                    MeshCase{"expanding open 85/85", true, 85, 85}, MeshCase{"expanding 40/70", true, 40, 70}),
    [](const testing::TestParamInfo<MeshCase>& info) {
      std::string s = info.param.name;
      for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return s;
    });
