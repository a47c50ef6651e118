// Several rigid bodies through the one time stepper (solver/rigid_bodies_problem.hpp) on the
// bileaflet valve, on a coarse mesh of a short conduit: under a prescribed backflow, and
// under a back pressure, the two leaflets close together, the contact set seats them on the
// housing with the fluid gap g_min kept open, and the run stays without penetration, through
// remeshes. A velocity inlet that turns into a pressure boundary, and a restart from a
// checkpoint.
#include "mesh/bileaflet_channel.hpp"
#include "solver/rigid_bodies_problem.hpp"
#include "tests/support/run_valvefsi.hpp"
#include "tests/support/stepper_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

using namespace valvefsi;
namespace fs = std::filesystem;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

struct Bileaflet {
  solver::RigidBodiesSetup setup;
  solver::StepperSettings stepper;
};

// The bileaflet valve on a coarse mesh of a short conduit, leaflets at 32° and at rest.
Bileaflet coarse_bileaflet() {
  mesh::BileafletChannelGeometry g;
  g.upstream_length = g.downstream_length = 0.015;
  g.h_far = 0.003, g.h_leaflet = 0.0006, g.h_housing = 0.0008;
  const auto pts = mesh::bileaflet_channel_points(g);
  Bileaflet b;
  auto& p = b.setup;
  p.setup.mesh_at = [g](const Eigen::VectorXd& q) {
    mesh::BileafletChannelGeometry at = g;
    at.phi_upper = q[0], at.phi_lower = std::numbers::pi - q[1];  // θ_lower = π − φ_lower
    return mesh::mesh_bileaflet_channel(at);
  };
  p.setup.fluid = {1050.0, 0.004};
  p.setup.motion.model = mesh::MotionModel::kElasticity;
  // Pyrolytic carbon, 2000 kg/m³: m = ρ t c per metre, I about the pivot = m (c²/12 + d²),
  // d = c/2 − e the pivot to the centre.
  const double m = 2000 * g.leaflet_thickness * g.leaflet_chord, d = g.leaflet_chord / 2 - g.pivot_offset;
  const double I = m * (g.leaflet_chord * g.leaflet_chord / 12 + d * d);
  p.setup.bodies.assign(2, physics::HingeParameters{});
  p.setup.bodies[0].hinge = pts.pivot_upper, p.setup.bodies[0].body_group = "leaflet_upper";
  p.setup.bodies[1].hinge = pts.pivot_lower, p.setup.bodies[1].body_group = "leaflet_lower";
  for (auto& body : p.setup.bodies) body.inertia = I;
  p.setup.no_slip_groups = {"wall"};
  p.setup.backflow_groups = {{"outlet", 1.0}};
  p.initial = Eigen::Vector2d(32 * kDeg, std::numbers::pi - 32 * kDeg);
  p.lower = Eigen::Vector2d(-INFINITY, std::numbers::pi - 85 * kDeg);
  p.upper = Eigen::Vector2d(85 * kDeg, INFINITY);
  p.contact.emplace();
  p.contact->shapes.assign(2, physics::RigidLeafletShape{});
  for (auto& s : p.contact->shapes) {
    s.length = g.leaflet_chord, s.thickness = g.leaflet_thickness, s.start = -g.pivot_offset;
    s.root_exclusion = 0, s.face_points = 6;
  }
  p.contact->settings.min_gap = 5.5e-5;
  b.stepper = testsupport::stepper_settings(5e-4, 0.02, {1e-9, 1e-10, 20});
  b.stepper.order = fem::BdfOrder::One;
  p.end_time = b.stepper.end;
  return b;
}

// A parabolic backflow ramped over 5 ms.
Eigen::Vector2d ramped_backflow(const Eigen::Vector2d& x, double t) {
  const double R = 0.5 * 0.0219, ramp = t < 0.005 ? 0.5 * (1 - std::cos(M_PI * t / 0.005)) : 1.0;
  return Eigen::Vector2d(-0.05 * ramp * (1 - x.y() * x.y() / (R * R)), 0.0);
}

// The angles from the valve plane at the end [deg].
std::pair<double, double> final_phi(const testsupport::SteppedRun& r) {
  return {r.column("q0 [rad]").back() / kDeg, (std::numbers::pi - r.column("q1 [rad]").back()) / kDeg};
}
}  // namespace

TEST(BodiesRun, BileafletClosesOnContactUnderBackflow) {
  Bileaflet b = coarse_bileaflet();
  b.setup.inflow = ramped_backflow;
  solver::RigidBodiesProblem problem(b.setup);
  const auto r = testsupport::run_steps(problem, b.stepper);
  const auto [phi_u, phi_l] = final_phi(r);
  const double min_gap = testsupport::counter(problem, "min_contact_gap_m");
  std::printf("bileaflet backflow: %d steps, %d remeshes, contact from %d steps, final phi %.4f / %.4f deg, min gap "
              "%.2e m, %ld Newton iterations (worst %d), %d unknowns, %.1f s\n",
              r.stats.steps, r.stats.remeshes, int(testsupport::counter(problem, "contact_active_steps")), phi_u, phi_l,
              min_gap, r.stats.newton_iterations, r.stats.worst_newton_iterations, problem.matrix().size(),
              r.stats.wall_seconds);
  EXPECT_GT(testsupport::counter(problem, "contact_active_steps"), 0);
  EXPECT_GT(min_gap, -1e-9);
  // Seated on the housing: the geometric angle of test_bileaflet_contact, 25.533332°.
  EXPECT_NEAR(phi_u, 25.533332, 1e-3);
  EXPECT_NEAR(phi_l, 25.533332, 1e-3);
}

TEST(BodiesRun, BileafletClosedByABackPressureLeaksThroughItsGaps) {
  // The inlet a pressure boundary at −150 Pa (ramped over 5 ms) against the outlet's 0: the
  // back pressure closes the valve, and what then flows is the leakage through the gaps,
  // a result of the run rather than a prescribed flow.
  Bileaflet b = coarse_bileaflet();
  b.setup.setup.pressure_groups = {
      {"inlet", [](double t) { return -150.0 * (t < 0.005 ? 0.5 * (1 - std::cos(M_PI * t / 0.005)) : 1.0); }}};
  b.setup.setup.backflow_groups.push_back({"inlet", 1.0});
  solver::RigidBodiesProblem problem(b.setup);
  const auto r = testsupport::run_steps(problem, b.stepper);
  const auto [phi_u, phi_l] = final_phi(r);
  const auto flow_in = r.column("flow_in [m2/s]"), contacts = r.column("contacts");
  double peak = 0;
  int closed_at = -1;
  for (std::size_t k = 0; k < flow_in.size(); ++k) {
    if (closed_at < 0) peak = std::max(peak, -flow_in[k]);
    if (closed_at < 0 && contacts[k] >= 2) closed_at = int(k);
  }
  const double min_gap = testsupport::counter(problem, "min_contact_gap_m");
  std::printf("back pressure: %d steps, closed (both seated) at step %d, final phi %.4f / %.4f deg, peak backflow "
              "%.3e m2/s before closure, leakage %.3e m2/s at the end, min gap %.2e m, %.1f s\n",
              r.stats.steps, closed_at, phi_u, phi_l, peak, -flow_in.back(), min_gap, r.stats.wall_seconds);
  ASSERT_GE(closed_at, 0);
  EXPECT_GT(min_gap, -1e-9);
  EXPECT_NEAR(phi_u, 25.533332, 1e-3);
  EXPECT_NEAR(phi_l, 25.533332, 1e-3);
  EXPECT_GT(-flow_in.back(), 0);           // it leaks backwards through the gaps
  EXPECT_LT(-flow_in.back(), 0.5 * peak);  // far less than the flow that closed it
}

TEST(BodiesRun, InletTurnsIntoAPressureBoundaryAndARestartRepeatsTheStraightRun) {
  // A velocity inlet (a backflow ramped over 5 ms) for 6 ms, then the inlet's closed phase: a
  // pressure boundary at −150 Pa ramped over 3 ms. The run is made once straight through, and
  // once stopped after 16 steps and restarted from its checkpoint: both must end alike.
  const fs::path base = testsupport::scratch();
  auto params = [&](const std::string& dir, double end) {
    Bileaflet b = coarse_bileaflet();
    b.setup.inflow = ramped_backflow;
    b.setup.setup.pressure_groups = {{"inlet", [](double t) {
                                        const double s = std::clamp((t - 0.006) / 0.003, 0.0, 1.0);
                                        return -150.0 * 0.5 * (1 - std::cos(M_PI * s));
                                      }}};
    b.setup.inlet_pressure_phase = [](double t) { return t >= 0.006 - 1e-12; };
    b.stepper.end = end, b.stepper.checkpoint_every = 8, b.stepper.checkpoint = base / dir / "checkpoint.bin";
    fs::create_directories(base / dir);
    return b;
  };
  auto run = [&](const std::string& dir, double end, bool restart) {
    const Bileaflet b = params(dir, end);
    solver::RigidBodiesProblem problem(b.setup);
    return testsupport::run_steps(problem, b.stepper, base / dir, restart);
  };
  const auto straight = run("straight", 0.012, false);
  const auto first = run("stopped", 0.008, false);
  const auto restarted = run("stopped", 0.012, true);
  const auto qs = straight.column("q0 [rad]"), qr = restarted.column("q0 [rad]");
  const auto ls = straight.column("q1 [rad]"), lr = restarted.column("q1 [rad]");
  const auto fs_ = straight.column("flow_in [m2/s]"), fr = restarted.column("flow_in [m2/s]");
  std::printf("restart: straight %d steps, %d remeshes; stopped at step %d (%d remeshes), restarted to step %d; "
              "final phi %.6f / %.6f deg (straight) and %.6f / %.6f deg (restarted); inflow %.4e / %.4e m2/s\n",
              straight.stats.steps, straight.stats.remeshes, first.stats.steps, first.stats.remeshes,
              restarted.stats.steps, qs.back() / kDeg, 180 - ls.back() / kDeg, qr.back() / kDeg, 180 - lr.back() / kDeg,
              fs_.back(), fr.back());
  ASSERT_EQ(restarted.stats.steps, straight.stats.steps);
  ASSERT_EQ(qr.size(), qs.size());
  EXPECT_GT(first.stats.remeshes, 0);  // the restart starts from a saved remeshed mesh
  EXPECT_EQ(restarted.stats.remeshes, straight.stats.remeshes);
  double worst = 0;  // relative, over both angles and the inlet flow
  for (std::size_t n = 0; n < qs.size(); ++n) {
    ASSERT_NEAR(qr[n], qs[n], 1e-10 * std::abs(qs[n])) << "step " << n + 1;
    ASSERT_NEAR(lr[n], ls[n], 1e-10 * std::abs(ls[n])) << "step " << n + 1;
    ASSERT_NEAR(fr[n], fs_[n], 1e-10 * std::abs(fs_[12]) + 1e-14) << "step " << n + 1;
    worst = std::max({worst, std::abs(qr[n] - qs[n]) / std::abs(qs[n]), std::abs(lr[n] - ls[n]) / std::abs(ls[n]),
                      std::abs(fr[n] - fs_[n]) / std::abs(fs_[12])});
  }
  std::printf("[ measured ] bileaflet restart: largest relative difference from the straight run %.2e\n", worst);
  // The velocity inlet prescribes the backflow until 6 ms; after it, the flow is the pressure's.
  const double prescribed = fs_[11];  // t = 6 ms
  EXPECT_LT(prescribed, 0);
  EXPECT_GT(std::abs(fs_.back() - fs_[11]), 1e-3 * std::abs(prescribed));
  // history.csv has one row per step, also across the restart, and its flow and orifice
  // velocity are the run's series (what the indices use).
  const testsupport::History hist = testsupport::read_history(base / "stopped");
  ASSERT_EQ(hist.rows.size(), qs.size());
  const int q_col = hist.column("flow_in [m2/s]"), u_col = hist.column("orifice_velocity [m/s]");
  const auto us = straight.column("orifice_velocity [m/s]");
  auto scale = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size())).lpNorm<Eigen::Infinity>();
  };
  ASSERT_GT(scale(us), 0);
  for (std::size_t n = 0; n < qs.size(); ++n) {
    EXPECT_EQ(hist.rows[n][0], double(n + 1));
    EXPECT_NEAR(hist.rows[n][q_col], fs_[n], 1e-9 * scale(fs_)) << "step " << n + 1;
    EXPECT_NEAR(hist.rows[n][u_col], us[n], 1e-9 * scale(us)) << "step " << n + 1;
  }
}

TEST(BodiesRun, SeatedLeafletsAreLetGoWhenThePressureReverses) {
  // Closed by a back pressure of 150 Pa, held on the housing, and then the pressure turns
  // round to push the valve open: both leaflets must leave their seats (the wall cannot
  // pull) and open.
  Bileaflet b = coarse_bileaflet();
  b.setup.setup.pressure_groups = {{"inlet", [](double t) {
                                      const double close = t < 0.005 ? 0.5 * (1 - std::cos(M_PI * t / 0.005)) : 1.0;
                                      const double s = std::clamp((t - 0.018) / 0.004, 0.0, 1.0);
                                      return -150.0 * close * std::cos(M_PI * s);  // −150 Pa, then +150 Pa
                                    }}};
  b.setup.setup.backflow_groups.push_back({"inlet", 1.0});
  b.stepper.end = b.setup.end_time = 0.03;
  solver::RigidBodiesProblem problem(b.setup);
  const auto r = testsupport::run_steps(problem, b.stepper);
  const auto contacts = r.column("contacts");
  int seated_at = -1;
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (seated_at < 0 && contacts[k] >= 2) seated_at = int(k);
  const auto [phi_u, phi_l] = final_phi(r);
  const double seats = testsupport::counter(problem, "seats"), releases = testsupport::counter(problem, "seat_releases");
  const double min_gap = testsupport::counter(problem, "min_contact_gap_m");
  std::printf("reversal: seated at step %d, %.0f seats, %.0f releases, final phi %.3f / %.3f deg, contacts at the end "
              "%.0f, min gap %.2e m\n",
              seated_at, seats, releases, phi_u, phi_l, contacts.back(), min_gap);
  ASSERT_GE(seated_at, 0);
  EXPECT_GE(seats, 2);
  EXPECT_GE(releases, 2);
  EXPECT_EQ(contacts.back(), 0);
  EXPECT_GT(phi_u, 26.0);  // opening again
  EXPECT_GT(phi_l, 26.0);
  EXPECT_GT(min_gap, -1e-9);
}
