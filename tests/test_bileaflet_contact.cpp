// The two leaflets of the bileaflet valve (mesh/bileaflet_channel.hpp) closing in vacuum,
// driven by moments towards each other and the housing (the mesh's "wall" facets). The
// design leaves 5e-5 m between the tips and to the housing at 25°. With g_min = 5.5e-5 m the
// outer edges seat on the housing first: both leaflets stop at the angle where the outer
// corner is g_min from the orifice wall, y_p + e cos φ + (t/2) sin φ = R_o − g_min, without
// penetration, and the housing's contact moments carry the applied ones.
// (With g_min just under 5e-5 m the tips and the housing close together: three contacts on
// two angles, statically indeterminate, and the Newton iteration of the contact problem
// does not settle there yet.)
#include "mesh/bileaflet_channel.hpp"
#include "physics/contact_set.hpp"
#include "physics/contact_walls.hpp"
#include "physics/rigid_hinge_body.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace valvefsi;

namespace {
constexpr double kDeg = std::numbers::pi / 180;
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

TEST(BileafletContact, LeafletsSeatOnTheHousingAtTheGeometricAngle) {
  mesh::BileafletChannelGeometry g;
  g.phi_upper = g.phi_lower = 60 * kDeg;
  g.upstream_length = g.downstream_length = 0.01;
  g.h_far = 0.002;
  const mesh::Mesh m = mesh::mesh_bileaflet_channel(g);
  const auto pts = mesh::bileaflet_channel_points(g);
  // θ of physics/rigid_joint.hpp: upper θ = φ, lower θ = π − φ (its direction is (sin φ, cos φ)).
  const double M = 1.2e-5, I = 1e-7, dt = 5e-4;
  fem::BlockLayout layout;
  physics::RigidHingeBody up({pts.pivot_upper, I, 0, 0}, layout), lo({pts.pivot_lower, I, 0, 0}, layout);
  up.set_load({-M, {0, 0}, {0, 0}, 0});  // closing: φ_upper falls, θ_upper falls
  lo.set_load({+M, {0, 0}, {0, 0}, 0});  // closing: φ_lower falls, θ_lower rises
  up.set_state(g.phi_upper), lo.set_state(std::numbers::pi - g.phi_lower);
  physics::RigidLeafletShape su, sl;
  for (auto* s : {&su, &sl}) {
    s->length = g.leaflet_chord, s->thickness = g.leaflet_thickness, s->start = -g.pivot_offset;
    s->root_exclusion = 0, s->face_points = 6;
  }
  su.hinge = pts.pivot_upper, su.angle_index = up.offset();
  sl.hinge = pts.pivot_lower, sl.angle_index = lo.offset();
  physics::RigidLeafletSurface fu(su), fl(sl);
  physics::ContactSettings cs;
  cs.min_gap = 5.5e-5;
  physics::ContactSet contact(cs);
  for (auto& w : physics::wall_polylines(m, "wall")) contact.add_wall(std::move(w));
  contact.add_surface(&fu), contact.add_surface(&fl);

  std::vector<std::vector<int>> groups;
  up.add_couplings(groups), lo.add_couplings(groups);
  auto J = fem::CscMatrix::from_couplings(layout.total(), groups);
  fem::NewtonSolver newton({1e-11, 1e-16, 30});
  Eigen::VectorXd x(2);
  x << g.phi_upper, std::numbers::pi - g.phi_lower;
  std::vector<physics::ContactState> st;
  fem::InequalityConstraints c;
  double worst = 1e300;
  int first = -1;
  for (int n = 0; n < 500; ++n) {
    up.start_step(physics::BodyTimeIntegrator::bdf(), dt, fem::bdf_coefficients(fem::BdfOrder::One, dt, dt));
    lo.start_step(physics::BodyTimeIntegrator::bdf(), dt, fem::bdf_coefficients(fem::BdfOrder::One, dt, dt));
    contact.select_candidates(x, dt);
    c = fem::InequalityConstraints();
    contact.attach(c);
    const auto rep = newton.solve(x, J, [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
      F = Eigen::VectorXd::Zero(v.size());
      if (Jm) Jm->set_zero();
      up.add(v, F, Jm), lo.add(v, F, Jm);
    }, &c);
    ASSERT_TRUE(rep.converged) << "step " << n << ": " << rep.reason;
    ASSERT_FALSE(contact.moved_beyond_search(x)) << "step " << n;
    st = contact.states(x, c);
    for (const auto& s : st) worst = std::min(worst, s.gap);
    bool any = false;
    for (const auto& s : st) any |= s.force > 0;
    if (any && first < 0) first = n;
    up.accept_step(x), lo.accept_step(x);
  }
  const double phi_u = x[0] / kDeg, phi_l = (std::numbers::pi - x[1]) / kDeg;
  int leaflet = 0, housing = 0;
  double mu = 0, ml = 0;  // contact moments about each pivot
  for (const auto& s : st) {
    if (s.force <= 0) continue;
    (s.body >= 0 ? leaflet : housing)++;
    const Eigen::Vector2d f = s.force * s.normal;  // on the contact point
    const auto& own = s.surface == 0 ? su : sl;
    (s.surface == 0 ? mu : ml) += cross(s.position - own.hinge, f);
    if (s.body >= 0) {  // and −f on the other leaflet, at the same line of action
      const auto& other = s.body == 0 ? su : sl;
      (s.body == 0 ? mu : ml) -= cross(s.position - other.hinge, f);
    }
  }
  std::printf("bileaflet closure in vacuum: contact from step %d, phi %.4f / %.4f deg, %d leaflet and %d housing "
              "contacts, contact moments %.6e / %.6e (applied %.1e), min gap %.2e m\n",
              first, phi_u, phi_l, leaflet, housing, mu, ml, M, worst);
  // The seating angle of the geometry, by bisection.
  auto clearance = [&](double phi) {
    return pts.pivot_upper.y() + g.pivot_offset * std::cos(phi) + 0.5 * g.leaflet_thickness * std::sin(phi) -
           (pts.orifice_radius - cs.min_gap);
  };
  double lo_phi = 20 * kDeg, hi_phi = 40 * kDeg;  // the clearance falls through zero in between
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo_phi + hi_phi);
    (clearance(mid) > 0 ? lo_phi : hi_phi) = mid;
  }
  const double seat = 0.5 * (lo_phi + hi_phi) / kDeg;
  std::printf("seating angle of the geometry: %.6f deg\n", seat);
  EXPECT_GT(first, 0);
  EXPECT_NEAR(phi_u, seat, 1e-6);
  EXPECT_NEAR(phi_l, seat, 1e-6);
  EXPECT_EQ(housing, 2);  // one outer corner each
  EXPECT_EQ(leaflet, 0);  // the tips stay g_min + 5 µm apart
  EXPECT_NEAR(mu, M, 1e-6 * M);  // the contacts carry the closing moments
  EXPECT_NEAR(ml, -M, 1e-6 * M);
  EXPECT_GT(worst, -1e-9);
}
