// The aortic-valve channel mesh, checked by what it measures: the fluid area and leaflet
// length against closed forms for the chosen geometry, mid nodes on the exact arcs, valid
// curved cells over the opening range, and the inconsistency error of the thesis numbers.

#include "mesh/measure.hpp"
#include "mesh/mesh_validation.hpp"
#include "mesh/quality.hpp"
#include "mesh/geometry_error.hpp"
#include "mesh/valve_channel.hpp"

#include "tests/support/message_of.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>

using namespace valvefsi::mesh;
using valvefsi::testsupport::message_of;
using Eigen::Vector2d;

namespace {

constexpr double kPi = std::numbers::pi;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The base case: the thesis channel with a 20 mm leaflet at 22° (the 22 mm one does not
// fit, see InconsistentThesisLeafletThrowsNamingTheGap).
ValveChannelGeometry base_geometry() {
  ValveChannelGeometry g;
  g.leaflet_length = 0.020;
  g.theta = 0.384;
  return g;
}

struct Generated {
  Mesh mesh;
  double seconds;
};
Generated generate(const ValveChannelGeometry& g) {
  const auto t0 = std::chrono::steady_clock::now();
  Mesh m = mesh_valve_channel(g);
  const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
  return {std::move(m), dt.count()};
}
const Generated& base() {
  static const Generated g = generate(base_geometry());
  return g;
}

// Exact area of channel + sinus + rounded corner - leaflet, for a hinge on the wall at the
// cavity edge and 0 <= theta <= phi_s (the root disc crosses the sinus circle at phi_s).
double exact_fluid_area(const ValveChannelGeometry& g) {
  const double h = g.channel_height, r1 = g.sinus_radius, r2 = g.transition_radius;
  const double t = g.leaflet_thickness, L = g.leaflet_length;
  const double length = g.inflow_length + 2 * r1 + g.outflow_length;
  const double dfx = std::sqrt((r1 + r2) * (r1 + r2) - r2 * r2), alpha = std::atan2(r2, dfx);
  // Corner added by the fillet: right triangle C, (px, h), F minus the sinus sector (alpha)
  // and the fillet sector (pi/2 - alpha).
  const double corner = 0.5 * dfx * r2 - 0.5 * r1 * r1 * alpha - 0.5 * r2 * r2 * (kPi / 2 - alpha);
  // Leaflet part in the domain: rectangle L t, plus the root disc's half behind the hinge
  // that lies in the fluid: lower quarter (angles pi..pi+theta... all below y = h) and the
  // part above y = h inside the sinus circle, i.e. sector [0, phi_s] + circular segment of
  // the sinus on the chord H-P_s (length t/2). The half disc in front overlaps the rectangle.
  const double phi_s = std::acos(t / (4 * r1));
  const double beta = 2 * std::asin(t / (4 * r1));
  const double leaflet = L * t + t * t * phi_s / 8 + 0.5 * r1 * r1 * (beta - std::sin(beta));
  return length * h + 0.5 * kPi * r1 * r1 + corner - leaflet;
}

// P2 area minus exact area: each curved boundary edge replaces its circular segment by the
// parabolic one (4/3 of the triangle v0, mid, v1).
double p2_arc_defect(const Mesh& m, int tag, const Vector2d& c, double r, double sign) {
  double defect = 0;
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    if (m.facet_group[f] != tag) continue;
    const Vector2d &v0 = m.nodes[m.facets[f][0]], &v1 = m.nodes[m.facets[f][1]],
                   &mid = m.nodes[m.facets[f][2]];
    if (std::abs((v0 - c).norm() - r) > 1e-12 || std::abs((v1 - c).norm() - r) > 1e-12 ||
        std::abs((mid - c).norm() - r) > 1e-12)
      continue;
    const double th = 2 * std::asin((v1 - v0).norm() / (2 * r));
    const double circular = 0.5 * r * r * (th - std::sin(th));
    const double parabolic = 4.0 / 3 * 0.5 * std::abs(cross(v1 - v0, mid - v0));
    defect += sign * (circular - parabolic);
  }
  return defect;
}

}  // namespace

TEST(ValveChannel, DefaultsAreTheThesisGeometry) {
  const ValveChannelGeometry g;
  const auto p = valve_channel_points(g);
  EXPECT_DOUBLE_EQ(p.total_length, 0.12);  // "length of 120 mm"
  EXPECT_DOUBLE_EQ(p.sinus_center.x(), 0.06);
  EXPECT_DOUBLE_EQ(p.sinus_center.y(), 0.02);
  EXPECT_DOUBLE_EQ(p.hinge.x(), 0.04);
  EXPECT_NEAR(p.fillet_center.x(), 0.06 + std::sqrt(0.0275 * 0.0275 - 0.0075 * 0.0075), 1e-15);
  const Vector2d tip = leaflet_tip(g);
  EXPECT_NEAR(tip.x(), 0.04 + 0.022 * std::sin(0.384), 1e-15);
  EXPECT_NEAR(0.02 - tip.y(), 0.022 * std::cos(0.384), 1e-15);  // 20.4 mm: deeper than h
  // Lowest tip corner: 20.37 + 0.5 sin(22°) mm below the hinge, 0.56 mm through the floor.
  EXPECT_NEAR(leaflet_wall_gap(g), 0.02 - 0.022 * std::cos(0.384) - 0.0005 * std::sin(0.384),
              1e-12);
}

TEST(ValveChannel, InconsistentThesisLeafletThrowsNamingTheGap) {
  const ValveChannelGeometry g;  // 22 mm at 22°, hinge on the wall
  const std::string msg = message_of([&] { mesh_valve_channel(g); });
  std::printf("[ measure  ] %s\n", msg.c_str());
  EXPECT_EQ(msg.rfind("valve_channel: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("gap"), std::string::npos) << msg;
  EXPECT_NE(msg.find("bottom wall"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  // Also when it fits but leaves less than min_gap.
  ValveChannelGeometry tight = base_geometry();
  tight.leaflet_length = 0.0212;  // gap 0.159 mm
  EXPECT_NEAR(leaflet_wall_gap(tight), 0.02 - 0.0212 * std::cos(0.384) - 0.0005 * std::sin(0.384),
              1e-12);
  EXPECT_NE(message_of([&] { mesh_valve_channel(tight); }).find("below min_gap 0.200 mm"),
            std::string::npos);
  // Into the sinus: a long leaflet opened far hits the sinus wall.
  ValveChannelGeometry into_sinus = base_geometry();
  into_sinus.leaflet_length = 0.039;
  into_sinus.theta = 2.0;
  EXPECT_NE(message_of([&] { mesh_valve_channel(into_sinus); }).find("at the sinus"),
            std::string::npos);
}

TEST(ValveChannel, RejectsBadParameters) {
  auto msg = [](auto edit) {
    ValveChannelGeometry g = base_geometry();
    edit(g);
    return message_of([&] { mesh_valve_channel(g); });
  };
  EXPECT_EQ(msg([](auto& g) { g.h_far = 0; }), "valve_channel: h_far must be > 0 and finite, got 0");
  EXPECT_EQ(msg([](auto& g) { g.sinus_radius = -1; }), "valve_channel: sinus_radius must be > 0 and finite, got -1");
  EXPECT_EQ(msg([](auto& g) { g.h_sinus = 0.03; }),
            "valve_channel: h_sinus must be <= channel_height (0.02 m: one cell across the channel at least), got 0.03");
  EXPECT_EQ(msg([](auto& g) { g.hinge_x = 0.05; }).rfind("valve_channel: hinge_x", 0), 0u);
  EXPECT_EQ(msg([](auto& g) { g.hinge_offset = -1e-3; }).rfind("valve_channel: hinge_offset", 0),
            0u);
}

// These aborted the process inside Gmsh (SIGABRT, an rtree assertion): the channel is checked
// before Gmsh sees it, and the error names the parameter.
TEST(ValveChannel, HugeRadiiAreRefusedBeforeGmsh) {
  for (const char* which : {"sinus_radius", "transition_radius"}) {
    SCOPED_TRACE(which);
    ValveChannelGeometry g = base_geometry();
    (std::string(which) == "sinus_radius" ? g.sinus_radius : g.transition_radius) = 1e300;
    std::string parameter;
    try {
      mesh_valve_channel(g);
    } catch (const GeometryError& e) {
      parameter = e.parameter();
    }
    // Either way the fillet cannot end before the outlet: sqrt(r1² + 2 r1 r2) − r1 is huge.
    EXPECT_EQ(parameter, "transition_radius");
  }
  ValveChannelGeometry g = base_geometry();
  g.transition_radius = 0.2;  // the fillet meets the wall 0.0718 m past the sinus, the outlet 0.04 m
  std::string m;
  try {
    check_valve_channel(g);
  } catch (const GeometryError& e) {
    m = e.what();
  }
  EXPECT_EQ(m.rfind("valve_channel: transition_radius must let the rounded transition end before the outlet: it "
                    "meets the top wall sqrt(r1^2 + 2 r1 r2) - r1 = 0.0716515 m past the sinus",
                    0),
            0u)
      << m;
}

TEST(ValveChannel, FluidAreaMatchesTheClosedForm) {
  const ValveChannelGeometry g = base_geometry();
  const Mesh& m = base().mesh;
  const auto p = valve_channel_points(g);
  const int wall = m.tag("wall"), leaf = m.tag("leaflet");
  const double defect = p2_arc_defect(m, wall, p.sinus_center, g.sinus_radius, -1) +
                        p2_arc_defect(m, wall, p.fillet_center, g.transition_radius, +1) +
                        p2_arc_defect(m, leaf, p.hinge, g.leaflet_thickness / 2, +1);
  const double exact = exact_fluid_area(g), a = p2_area(m);
  std::printf("[ measure  ] cells %d nodes %d; area exact %.12e m^2, P2 %.12e, rel. error "
              "%.3e (vs P2 geometry %.3e); meshed in %.3f s\n",
              m.num_cells(), m.num_nodes(), exact, a, (a - exact) / exact,
              (a - exact - defect) / exact, base().seconds);
  EXPECT_NEAR(a, exact + defect, 1e-12 * exact);  // the P2 domain, exactly
  EXPECT_NEAR(a, exact, 1e-8 * exact);            // the true domain, to the P2 error
}

TEST(ValveChannel, LeafletLengthIsFacesTipAndExposedRoot) {
  const ValveChannelGeometry g = base_geometry();
  const Mesh& m = base().mesh;
  const double t = g.leaflet_thickness;
  // Both faces L, the tip t, and the root disc's arcs in the fluid: pi..pi+theta below the
  // upstream wall, theta..phi_s in the sinus, together (t/2) phi_s for theta <= phi_s.
  const double exact = 2 * g.leaflet_length + t + 0.5 * t * std::acos(t / (4 * g.sinus_radius));
  const double len = p2_length(m, m.tag("leaflet"));
  std::printf("[ measure  ] leaflet length %.12e m, exact %.12e, error %.3e m\n", len, exact,
              len - exact);
  // The quadratic edges approximate the 0.5 mm root arcs to O(h^4): measured 1.2e-9 m
  // (2.8e-8 relative); a missing term (the tip, the root) would be 1e-4 or more.
  EXPECT_NEAR(len, exact, 1e-7 * exact);
  EXPECT_NEAR(p2_length(m, m.tag("inlet")), g.channel_height, 1e-14);
  EXPECT_NEAR(p2_length(m, m.tag("outlet")), g.channel_height, 1e-14);
}

TEST(ValveChannel, MidNodesLieOnTheArcs) {
  const ValveChannelGeometry g = base_geometry();
  const Mesh& m = base().mesh;
  const auto p = valve_channel_points(g);
  const int wall = m.tag("wall");
  int sinus = 0, fillet = 0;
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    if (m.facet_group[f] != wall) continue;
    const Vector2d &v0 = m.nodes[m.facets[f][0]], &v1 = m.nodes[m.facets[f][1]],
                   &mid = m.nodes[m.facets[f][2]];
    // Sinus edges: above the top wall, left of the fillet's tangent point.
    const bool above = v0.y() > g.channel_height + 1e-12 || v1.y() > g.channel_height + 1e-12;
    if (!above) continue;
    const double rc = (v0 - p.sinus_center).norm(), rf = (v0 - p.fillet_center).norm();
    const Vector2d chord_mid = 0.5 * (v0 + v1);
    if (std::abs(rc - g.sinus_radius) < 1e-10 &&
        std::abs((v1 - p.sinus_center).norm() - g.sinus_radius) < 1e-10) {
      EXPECT_NEAR((mid - p.sinus_center).norm(), g.sinus_radius, 1e-12);
      // ... and off the chord by the arc's sagitta: curved, not straight.
      const double half = 0.5 * (v1 - v0).norm(), r = g.sinus_radius;
      EXPECT_NEAR((mid - chord_mid).norm(), r - std::sqrt(r * r - half * half), 1e-12);
      EXPECT_GT((mid - chord_mid).norm(), 0);
      ++sinus;
    } else if (std::abs(rf - g.transition_radius) < 1e-10) {
      EXPECT_NEAR((mid - p.fillet_center).norm(), g.transition_radius, 1e-12);
      ++fillet;
    } else {
      ADD_FAILURE() << "wall edge above y = h on no arc at " << v0.transpose();
    }
  }
  std::printf("[ measure  ] sinus edges %d, fillet edges %d\n", sinus, fillet);
  EXPECT_GT(sinus, 40);
  EXPECT_GT(fillet, 5);
}

TEST(ValveChannel, GroupsArePlaced) {
  const ValveChannelGeometry g = base_geometry();
  const Mesh& m = base().mesh;
  for (const char* name : {"inlet", "outlet", "wall", "leaflet"}) EXPECT_NO_THROW(m.tag(name));
  for (int n : m.nodes_on(m.tag("inlet"))) EXPECT_NEAR(m.nodes[n].x(), 0, 1e-15);
  for (int n : m.nodes_on(m.tag("outlet"))) EXPECT_NEAR(m.nodes[n].x(), 0.12, 1e-15);
  // Leaflet nodes: on a face (|u| = t/2, 0 <= s <= L), the tip edge (s = L) or the root
  // disc (|x - H| = t/2), in leaflet coordinates s along, u across.
  const Vector2d H = valve_channel_points(g).hinge;
  const Vector2d d(std::sin(g.theta), -std::cos(g.theta)), nn(std::cos(g.theta), std::sin(g.theta));
  const double t = g.leaflet_thickness, L = g.leaflet_length;
  for (int n : m.nodes_on(m.tag("leaflet"))) {
    const Vector2d x = m.nodes[n] - H;
    const double s = x.dot(d), u = x.dot(nn);
    const bool face = std::abs(std::abs(u) - t / 2) < 1e-12 && s > -1e-12 && s < L + 1e-12;
    const bool tip = std::abs(s - L) < 1e-12 && std::abs(u) < t / 2 + 1e-12;
    const bool disc = std::abs(x.norm() - t / 2) < 1e-12;
    EXPECT_TRUE(face || tip || disc) << "s " << s << " u " << u;
  }
}

TEST(ValveChannel, OpeningRangeMeshesValidly) {
  ValveChannelGeometry g = base_geometry();
  for (int k = 1; k <= 8; ++k) {
    g.theta = 0.2 * k;
    const Generated r = generate(g);
    const auto q = cell_quality(r.mesh);
    const double qmin = *std::min_element(q.begin(), q.end());
    const double jmin = min_scaled_jacobian(r.mesh);
    std::printf("[ measure  ] theta %.1f rad: gap %.3f mm, cells %d, min radius ratio %.3f, "
                "min scaled det J %.3f, %.3f s\n",
                g.theta, 1e3 * leaflet_wall_gap(g), r.mesh.num_cells(), qmin, jmin, r.seconds);
    EXPECT_GT(qmin, 0.2) << g.theta;
    EXPECT_GT(jmin, 0) << g.theta;
    EXPECT_LT(r.seconds, 2.0) << g.theta;
    // What a mesh read from a file must satisfy, a generated one does (mesh/mesh_validation.hpp).
    EXPECT_NO_THROW(check_mesh_topology(r.mesh, "valve_channel")) << g.theta;
  }
}

TEST(ValveChannel, HingeOffsetWithShorterLeafletMeshes) {
  ValveChannelGeometry g = base_geometry();
  g.leaflet_length = 0.018;
  g.hinge_offset = 0.001;
  const Generated r = generate(g);
  const auto q = cell_quality(r.mesh);
  std::printf("[ measure  ] offset 1 mm, 18 mm leaflet: gap %.3f mm, cells %d, min radius "
              "ratio %.3f, %.3f s\n",
              1e3 * leaflet_wall_gap(g), r.mesh.num_cells(), *std::min_element(q.begin(), q.end()),
              r.seconds);
  EXPECT_GT(*std::min_element(q.begin(), q.end()), 0.2);
  EXPECT_GT(min_scaled_jacobian(r.mesh), 0);
  // The rigid post (width t) belongs to the wall; the leaflet nodes stay off the post.
  const double h = g.channel_height, xh = g.inflow_length, t = g.leaflet_thickness;
  int post = 0;
  for (int n : r.mesh.nodes_on(r.mesh.tag("wall"))) {
    const Vector2d x = r.mesh.nodes[n];
    if (x.y() < h - 1e-12 && x.y() > 1e-12 && std::abs(std::abs(x.x() - xh) - t / 2) < 1e-12) ++post;
  }
  EXPECT_GT(post, 2);
  // The offset lowers the tip by the offset: 22 mm no longer fits at all.
  g.leaflet_length = 0.022;
  EXPECT_NE(message_of([&] { mesh_valve_channel(g); }).find("bottom wall"), std::string::npos);
}

// A flexible leaflet (the ch. XI segment chain: N = 10 segments, 15 mm, 0.6 mm thick, each
// turned 0.08 rad further than the last): the mitred outline keeps both faces' total length at
// 2 L (the inner face loses what the outer gains at each joint), so the leaflet boundary is
// 2 L + t + the exposed root arc, as for the rigid leaflet; every face node lies on the chain's
// centre line offset by t/2.
TEST(ValveChannel, CurvedSegmentChainLeafletMeshesOnItsOutline) {
  ValveChannelGeometry g = base_geometry();
  g.leaflet_length = 0.015, g.leaflet_thickness = 6e-4;
  for (int i = 0; i < 10; ++i) g.leaflet_angles.push_back(0.384 + 0.08 * i);
  const Mesh m = mesh_valve_channel(g);
  const double t = g.leaflet_thickness;
  const double exact = 2 * g.leaflet_length + t + 0.5 * t * std::acos(t / (4 * g.sinus_radius));
  const double len = p2_length(m, m.tag("leaflet"));
  const auto J = leaflet_joints(g);
  ASSERT_EQ(J.size(), 11u);
  double worst = 0;
  int faces = 0;
  for (int node : m.nodes_on(m.tag("leaflet"))) {
    const Vector2d x = m.nodes[node];
    if ((x - J[0]).norm() < t) continue;  // the root disc
    if ((x - J[10]).norm() < 0.6 * t) continue;  // the tip edge (nearer the centre line)
    // On the face of some segment: offset t/2 from its line, within its extent (the mitre
    // points end each face edge).
    double off = 1e300;
    for (int i = 0; i < 10; ++i) {
      const Vector2d ab = J[i + 1] - J[i];
      const double s = (x - J[i]).dot(ab) / ab.squaredNorm();
      if (s < -0.05 || s > 1.05) continue;
      off = std::min(off, std::abs(std::abs(cross(ab.normalized(), x - J[i])) - t / 2));
    }
    worst = std::max(worst, off);
    ++faces;
  }
  std::printf("[ measure  ] curved leaflet: %d cells; boundary length %.9e m (exact %.9e); %d face nodes off the "
              "offset centre line by at most %.2e m\n",
              m.num_cells(), len, exact, faces, worst);
  EXPECT_NEAR(len, exact, 1e-7 * exact);
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(faces, 40);
  const auto q = cell_quality(m);
  EXPECT_GT(*std::min_element(q.begin(), q.end()), 0.2);
}
