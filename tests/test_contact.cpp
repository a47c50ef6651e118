// Contact as inequality constraints inside the Newton step (physics/contact_set.hpp), in
// vacuum, where the answer is a force balance:
//  - the point–segment gap's derivatives against central differences;
//  - a rigid leaflet driven onto a wall by a force at its tip corner: no penetration, an
//    inelastic stop, λ equal to the applied force at rest, release when the force reverses;
//  - a beam pressed along a wall (N contacts at once): the statically determinate reactions
//    qΔl at the joints and qΔl/2 at the tip; a beam bent onto a lower wall; release;
//  - two leaflets meeting, one of them on its opening stop (a linear row in the same set):
//    the contact moment equals the applied moment, the stop carries the rest, release.
#include "physics/contact_gap.hpp"
#include "physics/contact_set.hpp"
#include "physics/rigid_hinge_body.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace valvefsi;
using physics::ContactSet;
using physics::ContactSettings;

namespace {
constexpr double kT = 6e-4;  // leaflet thickness [m]

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

fem::CscMatrix matrix(int n, const std::vector<const fem::ResidualModel*>& models) {
  std::vector<std::vector<int>> g;
  for (const auto* m : models) m->add_couplings(g);
  return fem::CscMatrix::from_couplings(n, g);
}

fem::AssembleFn assemble(const std::vector<const fem::ResidualModel*>& models) {
  return [models](const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
    F = Eigen::VectorXd::Zero(x.size());
    if (J) J->set_zero();
    for (const auto* m : models) m->add(x, F, J);
  };
}

double min_gap(const std::vector<physics::ContactState>& s) {
  double g = 1e300;
  for (const auto& c : s) g = std::min(g, c.gap);
  return g;
}
double total_force(const std::vector<physics::ContactState>& s) {
  double f = 0;
  for (const auto& c : s) f += c.force;
  return f;
}
}  // namespace

TEST(PointSegmentGap, DerivativesMatchCentralDifferences) {
  const Eigen::Vector2d a(0.1, -0.2), b(1.3, 0.4);
  // Inside the segment's range (both sides) and beyond either end.
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.6, 0.5), Eigen::Vector2d(0.7, -0.3), Eigen::Vector2d(-0.4, -0.1),
                                  Eigen::Vector2d(1.7, 0.9)}) {
    const auto g = physics::point_segment_gap(p, a, b);
    const double h = 1e-6;
    double err = 0;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e[k] = h;
      auto fd = [&](int which) {
        auto at = [&](double sgn) {
          const Eigen::Vector2d pp = which == 0 ? Eigen::Vector2d(p + sgn * e) : p;
          const Eigen::Vector2d aa = which == 1 ? Eigen::Vector2d(a + sgn * e) : a;
          const Eigen::Vector2d bb = which == 2 ? Eigen::Vector2d(b + sgn * e) : b;
          return physics::point_segment_gap(pp, aa, bb).gap;
        };
        return (at(1) - at(-1)) / (2 * h);
      };
      err = std::max({err, std::abs(fd(0) - g.d_point[k]), std::abs(fd(1) - g.d_a[k]), std::abs(fd(2) - g.d_b[k])});
    }
    EXPECT_LT(err, 1e-9) << p.transpose();
  }
  // The sign: the fluid is on the left of a → b.
  EXPECT_GT(physics::point_segment_gap({0.6, 0.5}, a, b).gap, 0);
  EXPECT_LT(physics::point_segment_gap({0.7, -0.3}, a, b).gap, 0);
}

// A 10 mm leaflet hanging from (0, 0), pushed downstream by a force at its downstream tip
// corner onto the wall x = 6 mm (the fluid at x < 6 mm).
TEST(Contact, RigidLeafletDrivenOntoAWallStopsAndReleases) {
  const double L = 0.01, F = 0.01, dt = 1e-3;
  fem::BlockLayout layout;
  physics::RigidHingeBody body({{0, 0}, 1e-6, 0, 0}, layout);
  physics::RigidHingeLoad load;
  load.point = {0.5 * kT, -L};  // the downstream tip corner at θ = 0
  load.force = {F, 0};
  body.set_load(load);
  body.set_state(0);
  physics::RigidLeafletShape shape;
  shape.length = L, shape.thickness = kT, shape.angle_index = body.offset();
  physics::RigidLeafletSurface surface(shape);
  ContactSettings cs;
  cs.min_gap = 1e-4, cs.search_distance = 2e-3;
  ContactSet contact(cs);
  contact.add_wall({{0.006, -0.012}, {0.006, 0.002}});
  contact.add_surface(&surface);

  auto J = matrix(layout.total(), {&body});
  fem::NewtonSolver newton({1e-12, 1e-16, 30});
  Eigen::VectorXd x = Eigen::VectorXd::Zero(layout.total());
  double worst = 1e300, theta_hit = 0;
  int hit = -1, steps_after_reversal = 0;
  bool released = false;
  double force_at_rest = 0;
  for (int n = 0; n < 400; ++n) {
    if (n == 250) body.set_load({0, -load.force, load.point, 0});  // reverse the force
    body.start_step(physics::BodyTimeIntegrator::bdf(), dt, fem::bdf_coefficients(fem::BdfOrder::One, dt, dt));
    contact.select_candidates(x);
    fem::InequalityConstraints c;
    contact.attach(c);
    const auto rep = newton.solve(x, J, assemble({&body}), &c);
    ASSERT_TRUE(rep.converged) << "step " << n << ": " << rep.reason;
    ASSERT_FALSE(contact.moved_beyond_search(x)) << "step " << n;
    const auto st = contact.states(x, c);
    worst = std::min(worst, min_gap(st));
    const double lambda = total_force(st);
    if (hit < 0 && lambda > 0) hit = n, theta_hit = x[0];
    if (n == 249) {  // at rest on the wall for ~100 steps
      force_at_rest = lambda;
      EXPECT_NEAR(lambda, F, 1e-6 * F);  // the contact carries the force that pushes
      EXPECT_NEAR(x[0], theta_hit, 1e-12);
      EXPECT_LT(std::abs(body.state().qdot), 1e-9);  // inelastic: no bounce
    }
    if (n > 250) {
      EXPECT_EQ(lambda, 0.0) << "step " << n;
      if (!released && x[0] < theta_hit - 0.05) released = true, steps_after_reversal = n - 250;
    }
    body.accept_step(x);
  }
  ASSERT_GT(hit, 0);
  EXPECT_LT(hit, 200);
  EXPECT_GT(worst, -1e-9);  // no penetration of g_min beyond 1e-9 m, at any step
  EXPECT_TRUE(released) << "still at " << x[0] << " rad";
  std::printf("rigid onto wall: hit at step %d (theta %.6f rad), min gap %.3e m, force at rest %.12e N/m (load "
              "%.3e, relative error %.2e), released after %d steps\n",
              hit, theta_hit, worst, force_at_rest, F, std::abs(force_at_rest - F) / F, steps_after_reversal);
}

// The same leaflet with a coefficient of restitution e = 0.5: the step after the impact leaves
// the wall at e times the approach speed, and the bounces die out onto the wall.
TEST(Contact, RestitutionReversesHalfTheApproachSpeed) {
  const double L = 0.01, F = 0.01, dt = 1e-3, e = 0.5;
  fem::BlockLayout layout;
  physics::RigidHingeBody body({{0, 0}, 1e-6, 0, 0}, layout);
  body.set_load({0, {F, 0}, {0.5 * kT, -L}, 0});
  body.set_state(0);
  physics::RigidLeafletShape shape;
  shape.length = L, shape.thickness = kT, shape.angle_index = body.offset();
  physics::RigidLeafletSurface surface(shape);
  ContactSettings cs;
  cs.min_gap = 1e-4, cs.restitution = e;
  ContactSet contact(cs);
  contact.add_wall({{0.006, -0.012}, {0.006, 0.002}});
  contact.add_surface(&surface);
  auto J = matrix(layout.total(), {&body});
  fem::NewtonSolver newton({1e-12, 1e-16, 30});
  Eigen::VectorXd x = Eigen::VectorXd::Zero(layout.total());
  // The tip corner's gap to the wall per step (the contact point facing it).
  std::vector<double> gap;
  int impacts = 0;
  double last_force = 0;
  for (int n = 0; n < 700; ++n) {
    body.start_step(physics::BodyTimeIntegrator::bdf(), dt, fem::bdf_coefficients(fem::BdfOrder::One, dt, dt));
    contact.select_candidates(x, dt);
    fem::InequalityConstraints c;
    contact.attach(c);
    const auto rep = newton.solve(x, J, assemble({&body}), &c);
    ASSERT_TRUE(rep.converged) << "step " << n << ": " << rep.reason;
    const auto st = contact.states(x, c);
    ASSERT_GT(min_gap(st), -1e-9) << "step " << n;
    gap.push_back(min_gap(st));
    last_force = total_force(st);
    contact.accept_step(x, c, dt);
    body.accept_step(x);
    const int k = int(gap.size()) - 1;
    if (k >= 3 && gap[k - 1] < 1e-12 && gap[k - 2] > 1e-12) {  // step k leaves the wall after an impact at k−1
      const double approach = (gap[k - 2] - gap[k - 3]) / dt, departure = (gap[k] - gap[k - 1]) / dt;
      if (impacts == 0)
        std::printf("restitution: approach %.6f m/s, departure %.6f m/s (ratio %.9f)\n", approach, departure,
                    -departure / approach);
      if (-approach * dt > 1e-9) {
        EXPECT_NEAR(-departure / approach, e, 1e-9) << "impact " << impacts;
      }
      ++impacts;
    }
  }
  EXPECT_GE(impacts, 3);
  EXPECT_LT(gap.back(), 1e-12);  // at rest on the wall in the end
  EXPECT_NEAR(last_force, F, 1e-6 * F);
}

namespace {
// A 15 mm chain of 10 segments from the hinge (0, 0) along +x, stress-free straight, with a
// wall below it at y_wall (the fluid above). The load q [N/m²] acts downwards on every
// segment (at its centre: the resultant on a rigid segment).
struct PressedBeam {
  fem::BlockLayout layout;
  physics::BeamSegmentLeaflet beam;
  physics::BeamLeafletSurface surface;
  ContactSet contact;
  explicit PressedBeam(double y_wall)
      : beam(params(), layout), surface(beam), contact(settings()) {
    contact.add_wall({{-0.001, y_wall}, {0.02, y_wall}});
    contact.add_surface(&surface);
  }
  static physics::BeamSegmentParameters params() {
    physics::BeamSegmentParameters p;
    p.length = 0.015, p.segments = 10, p.thickness = kT, p.hinge_angle = std::numbers::pi / 2;
    return p;
  }
  static ContactSettings settings() {
    ContactSettings s;
    s.min_gap = 1e-4, s.search_distance = 2e-3;
    return s;
  }
  void load(double q) {
    std::vector<physics::BeamPointLoad> L;
    const double dl = beam.segment_length();
    for (int i = 0; i < beam.segments(); ++i) L.push_back({i, 0.5 * dl, 0, {0, -q * dl}});
    beam.set_loads(L);
  }
  // Static solve from x; returns the contact states.
  std::vector<physics::ContactState> solve(Eigen::VectorXd& x, double q) {
    load(q);
    auto J = matrix(layout.total(), {&beam});
    fem::NewtonSolver newton({1e-12, 1e-16, 40});
    contact.select_candidates(x);
    fem::InequalityConstraints c;
    contact.attach(c);
    const auto rep = newton.solve(x, J, assemble({&beam}), &c);
    EXPECT_TRUE(rep.converged) << rep.reason;
    // The balance F(x) = Gᵀλ, evaluated apart from the solver.
    Eigen::VectorXd F = Eigen::VectorXd::Zero(x.size());
    beam.add(x, F, nullptr);
    c.relinearise(x, c);
    for (int i = 0; i < c.size(); ++i)
      for (const auto& [k, v] : c.rows[i]) F[k] -= v * c.lambda[i];
    EXPECT_LT(F.norm(), 1e-10 * std::abs(q) * 0.015 * 0.015) << "force balance";
    return contact.states(x, c);
  }
};
}  // namespace

// The constraints' curvature Σ λ_i ∇²g_i that Newton subtracts from its matrix (an SQP step):
// the derivative of the reactions G(x)ᵀλ at fixed λ, against central differences, for a bent
// beam over two walls, with pairs inside a segment and beyond a segment's end.
TEST(Contact, CurvatureIsTheDerivativeOfTheReactionsAtFixedForces) {
  const double h = 0.5 * kT;
  PressedBeam b(-h - 3e-4);
  b.contact.add_wall({{-0.001, -h - 1.5e-4}, {0.0045, -h - 1.5e-4}});  // a step: the points beyond x = 4.5 mm pair with its end
  const int n = b.layout.total();
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = std::numbers::pi / 2 + 0.02 * std::sin(1.3 * i);  // bent
  b.contact.select_candidates(x);
  fem::InequalityConstraints c;
  b.contact.attach(c);
  ASSERT_GT(c.size(), 10);
  const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(c.size(), 1.0, 3.0);
  auto reactions = [&](const Eigen::VectorXd& y) {
    c.relinearise(y, c);
    Eigen::VectorXd R = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < c.size(); ++i)
      for (const auto& [k, v] : c.rows[i]) R[k] += v * lambda[i];
    return R;
  };
  c.relinearise(x, c);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  c.curvature(x, c, lambda, [&H](int r, int col, double v) { H(r, col) += v; });
  Eigen::MatrixXd D(n, n);
  const double eps = 1e-7;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += eps, xm[k] -= eps;
    D.col(k) = (reactions(xp) - reactions(xm)) / (2 * eps);
  }
  int ends = 0;
  for (const auto& st : b.contact.states(x, c)) ends += st.position.x() > 0.0045 && st.wall == 1;
  const double err = (H - D).cwiseAbs().maxCoeff() / D.cwiseAbs().maxCoeff();
  std::printf("curvature: %d pairs (%d beyond a wall's end), |H - FD| / |FD| = %.2e, |FD| = %.3e\n", c.size(), ends,
              err, D.cwiseAbs().maxCoeff());
  EXPECT_GT(ends, 0);
  EXPECT_GT(D.cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT(err, 1e-6);
}

TEST(Contact, BeamPressedOntoAWallCarriesTheDeterminateJointReactions) {
  const double h = 0.5 * kT, g_min = 1e-4, q = 50.0;
  PressedBeam b(-h - g_min);  // the lower face at exactly g_min from the wall
  Eigen::VectorXd x = Eigen::VectorXd::Constant(b.layout.total(), std::numbers::pi / 2);
  const auto st = b.solve(x, q);
  const double dl = b.beam.segment_length();
  int active = 0;
  double sum = 0, worst = 0;
  for (const auto& c : st) {
    if (c.force <= 0) continue;
    ++active;
    sum += c.force;
    // Contact point k is the lower face at the end of segment k: joint k + 1.
    const double expected = c.point / 2 == b.beam.segments() - 1 ? 0.5 * q * dl : q * dl;
    worst = std::max(worst, std::abs(c.force - expected) / expected);
    EXPECT_EQ(c.point % 2, 1) << "only the lower face touches";
  }
  EXPECT_EQ(active, b.beam.segments());  // every joint at once
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(sum + 0.5 * q * dl, q * 0.015, 1e-6 * q * 0.015);  // the hinge takes q Δl / 2
  EXPECT_GT(min_gap(st), -1e-9);
  std::printf("beam on wall: %d contacts, worst reaction error %.2e, sum %.6e N/m (load %.6e), min gap %.3e m\n",
              active, worst, sum, q * 0.015, min_gap(st));
}

TEST(Contact, BeamBentOntoALowerWallLiesAlongItAndLiftsOffWhenTheLoadReverses) {
  const double h = 0.5 * kT, g_min = 1e-4;
  PressedBeam b(-h - g_min - 5e-4);  // 0.5 mm below the straight beam's contact position
  Eigen::VectorXd x = Eigen::VectorXd::Constant(b.layout.total(), std::numbers::pi / 2);
  // Loaded in 10 increments: the hinge spring alone would let the full load turn the chain
  // by 0.75 rad, and a static Newton step that large leaves the linearised gaps meaningless.
  std::vector<physics::ContactState> st;
  for (int k = 1; k <= 10; ++k) st = b.solve(x, 5.0 * k);
  int active = 0;
  for (const auto& c : st) active += c.force > 0;
  EXPECT_GE(active, 3) << "a bent beam lying along the wall";
  EXPECT_GT(min_gap(st), -1e-9);
  for (const auto& c : st) {
    if (c.force > 0) {
      EXPECT_LT(std::abs(c.gap), 1e-9);  // complementarity
    }
  }
  std::vector<physics::ContactState> up;
  for (int k = 1; k <= 10; ++k) up = b.solve(x, -5.0 * k);
  EXPECT_EQ(total_force(up), 0.0);
  EXPECT_GT(min_gap(up), 1e-4);
  std::printf("bent beam: %d contacts at once; reversed: min gap %.3e m\n", active, min_gap(up));
}

// Leaflet B hinged at (0, −10 mm) rests on its stop θ_B ≤ π − 0.5 (pointing up-right);
// leaflet A, hinged at (0, 10 mm), is driven down onto B by a moment.
TEST(Contact, TwoLeafletsMeetAndTheContactCarriesTheAppliedMoment) {
  const double dt = 1e-3, MA = -1e-4, MB = 5e-5, stopB = std::numbers::pi - 0.5;
  fem::BlockLayout layout;
  physics::RigidHingeBody A({{0, 0.01}, 1e-6, 0, 0}, layout), B({{0, -0.01}, 1e-6, 0, 0}, layout);
  A.set_load({MA, {0, 0}, {0, 0}, 0});
  B.set_load({MB, {0, 0}, {0, 0}, 0});
  A.set_state(1.2), B.set_state(stopB);
  physics::RigidLeafletShape sa, sb;
  sa.hinge = {0, 0.01}, sa.length = 0.012, sa.thickness = kT, sa.angle_index = A.offset();
  sb.hinge = {0, -0.01}, sb.length = 0.011, sb.thickness = kT, sb.angle_index = B.offset();
  physics::RigidLeafletSurface fa(sa), fb(sb);
  ContactSettings cs;
  cs.min_gap = 1e-4, cs.search_distance = 2e-3;
  ContactSet contact(cs);
  contact.add_surface(&fa), contact.add_surface(&fb);

  auto J = matrix(layout.total(), {&A, &B});
  fem::NewtonSolver newton({1e-11, 1e-15, 30});
  Eigen::VectorXd x(2);
  x << 1.2, stopB;
  int hit = -1;
  double worst = INFINITY;  // the smallest gap of any step
  for (int n = 0; n < 400; ++n) {
    if (n == 300) A.set_load({-MA, {0, 0}, {0, 0}, 0});
    A.start_step(physics::BodyTimeIntegrator::bdf(), dt, fem::bdf_coefficients(fem::BdfOrder::One, dt, dt));
    B.start_step(physics::BodyTimeIntegrator::bdf(), dt, fem::bdf_coefficients(fem::BdfOrder::One, dt, dt));
    contact.select_candidates(x);
    fem::InequalityConstraints c;
    c.rows = {{{B.offset(), -1.0}}};  // the stop: stopB − θ_B ≥ 0
    c.b = Eigen::VectorXd::Constant(1, -stopB);
    contact.attach(c);
    const auto rep = newton.solve(x, J, assemble({&A, &B}), &c);
    ASSERT_TRUE(rep.converged) << "step " << n << ": " << rep.reason;
    const auto st = contact.states(x, c);
    ASSERT_GT(min_gap(st), -1e-9) << "step " << n;
    worst = std::min(worst, min_gap(st));
    const double lambda = total_force(st);
    if (hit < 0 && lambda > 0) hit = n;
    if (n == 299) {
      ASSERT_GT(hit, 0);
      // Moment of the contact forces about each hinge: on A it balances M_A; on B it adds to
      // M_B, and the stop's reaction carries the sum.
      double mA = 0, mB = 0;
      for (const auto& s : st) {
        if (s.force <= 0) continue;
        // λ pushes the contact point away from the other body's segment; the segment gets −f
        // (its moment is the same taken at the point: the arm differs along f).
        const Eigen::Vector2d f = s.force * s.normal;
        const double on_a = s.surface == 0 ? 1.0 : -1.0;
        mA += on_a * cross(s.position - sa.hinge, f);
        mB -= on_a * cross(s.position - sb.hinge, f);
      }
      EXPECT_NEAR(mA, -MA, 1e-6 * std::abs(MA));
      EXPECT_NEAR(c.lambda[0], MB + mB, 1e-6 * std::abs(MB + mB));
      EXPECT_NEAR(x[1], stopB, 1e-14);
      std::printf("two leaflets: contact from step %d, moment on A %.9e (applied %.3e), stop reaction %.6e\n", hit,
                  mA, -MA, c.lambda[0]);
    }
    if (n > 300) {
      EXPECT_EQ(lambda, 0.0) << "step " << n;
    }
    A.accept_step(x), B.accept_step(x);
  }
  EXPECT_GT(x[0], 1.0);  // A swung back up
  std::printf("two leaflets: smallest gap - g_min over the run %.3e m\n", worst);
}

// A point beside a thin leaflet's tip, on the side of its near face, is also within reach of
// the far face's end. Paired with the far face, its gap is the distance to that end while it
// projects past it, and the signed distance to the far face's line, −(distance + thickness),
// once the point moves over the leaflet: a phantom penetration that no step can close (the
// bileaflet valve's first closure in the expanding conduit stopped on it). Only the faces a
// point is in front of are paired with it, so the gaps stay the true clearances.
TEST(Contact, APointBesideALeafletsTipIsNotPairedWithItsFarFace) {
  const double L = 0.01, clearance = 2e-4;
  physics::RigidLeafletShape sa, sb;
  // B lies along +x from the origin (θ = π/2), its faces at y = ±t/2; A hangs down from above
  // its tip, with A's tip corner a clearance above B's upper face and 0.3 mm beyond its end.
  sb.hinge = {0, 0}, sb.length = L, sb.thickness = kT, sb.angle_index = 1;
  sa.hinge = {L + 0.3e-3 + 0.5 * kT, 0.5 * kT + clearance + L}, sa.length = L, sa.thickness = kT, sa.angle_index = 0;
  physics::RigidLeafletSurface fa(sa), fb(sb);
  ContactSettings cs;
  cs.min_gap = 5e-5, cs.search_distance = 2e-3;
  ContactSet contact(cs);
  contact.add_surface(&fa), contact.add_surface(&fb);
  Eigen::VectorXd x(2);
  x << 0.0, std::numbers::pi / 2;
  contact.select_candidates(x);
  ASSERT_GT(contact.candidates(), 0);
  // Swing A's tip back over B (1.5 mm at the tip): its corner now projects inside both faces.
  x[0] = -0.15;
  const auto st = contact.states(x, fem::InequalityConstraints());
  Eigen::Vector2d corner(0, 1e300);  // A's lowest point, over B now
  for (const auto& p : fa.contact_points(x))
    if (p.x.y() < corner.y()) corner = p.x;
  ASSERT_LT(corner.x(), L - 1e-4);
  const double lowest_corner = corner.y();
  for (const auto& s : st) EXPECT_GT(s.gap, 0.0) << "point " << s.point << " of body " << s.surface;
  // The smallest gap is the corner's clearance over B's upper face.
  EXPECT_NEAR(min_gap(st), lowest_corner - 0.5 * kT - cs.min_gap, 1e-12);
}
