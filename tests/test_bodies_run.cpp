// The several-body loop (apps/bodies_run.hpp) on the bileaflet valve, on a coarse mesh of a
// short conduit: under a prescribed backflow, and under a back pressure, the two leaflets
// close together, the contact set seats them on the housing with the fluid gap g_min kept
// open, and the run stays without penetration, through remeshes. A velocity inlet that turns
// into a pressure boundary, and a restart from a checkpoint.
#include "apps/bodies_run.hpp"
#include "mesh/bileaflet_channel.hpp"
#include "tests/support/run_valvefsi.hpp"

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
}

namespace {
// The bileaflet valve on a coarse mesh of a short conduit, leaflets at 32° and at rest.
app::BodiesRunParameters coarse_bileaflet() {
  mesh::BileafletChannelGeometry g;
  g.upstream_length = g.downstream_length = 0.015;
  g.h_far = 0.003, g.h_leaflet = 0.0006, g.h_housing = 0.0008;
  const auto pts = mesh::bileaflet_channel_points(g);
  app::BodiesRunParameters p;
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
  for (auto& b : p.setup.bodies) b.inertia = I;
  p.setup.no_slip_groups = {"wall"};
  p.setup.backflow_groups = {{"outlet", 1.0}};
  p.scheme = fem::BdfOrder::One;
  p.dt = 5e-4, p.end = 0.02;
  p.initial = Eigen::Vector2d(32 * kDeg, std::numbers::pi - 32 * kDeg);
  p.lower = Eigen::Vector2d(-INFINITY, std::numbers::pi - 85 * kDeg);
  p.upper = Eigen::Vector2d(85 * kDeg, INFINITY);
  p.shapes.assign(2, physics::RigidLeafletShape{});
  for (auto& s : p.shapes) {
    s.length = g.leaflet_chord, s.thickness = g.leaflet_thickness, s.start = -g.pivot_offset;
    s.root_exclusion = 0, s.face_points = 6;
  }
  p.contact.min_gap = 5.5e-5;
  p.newton = {1e-9, 1e-10, 20};
  return p;
}
}  // namespace

TEST(BodiesRun, BileafletClosesOnContactUnderBackflow) {
  app::BodiesRunParameters p = coarse_bileaflet();
  const double R = 0.5 * 0.0219;
  p.inflow = [R](const Eigen::Vector2d& x, double t) {  // a parabolic backflow ramped over 5 ms
    const double ramp = t < 0.005 ? 0.5 * (1 - std::cos(M_PI * t / 0.005)) : 1.0;
    return Eigen::Vector2d(-0.05 * ramp * (1 - x.y() * x.y() / (R * R)), 0.0);
  };
  const app::BodiesRunResult r = app::run_bodies(p);
  const double phi_u = r.q.back()[0] / kDeg, phi_l = (std::numbers::pi - r.q.back()[1]) / kDeg;
  std::printf("bileaflet backflow: %d steps, %d remeshes, contact from %d steps, final phi %.4f / %.4f deg, min gap "
              "%.2e m, %d Newton iterations (worst %d), %d unknowns, %.1f s\n",
              r.steps, r.remeshes, r.contact_active_steps, phi_u, phi_l, r.min_gap, r.newton_iterations,
              r.worst_iterations, r.dofs, r.wall_seconds);
  EXPECT_GT(r.contact_active_steps, 0);
  EXPECT_GT(r.min_gap, -1e-9);
  // Seated on the housing: the geometric angle of test_bileaflet_contact, 25.533332°.
  EXPECT_NEAR(phi_u, 25.533332, 1e-3);
  EXPECT_NEAR(phi_l, 25.533332, 1e-3);
}

TEST(BodiesRun, BileafletClosedByABackPressureLeaksThroughItsGaps) {
  // The inlet a pressure boundary at −150 Pa (ramped over 5 ms) against the outlet's 0: the
  // back pressure closes the valve, and what then flows is the leakage through the gaps,
  // a result of the run rather than a prescribed flow.
  app::BodiesRunParameters p = coarse_bileaflet();
  p.setup.pressure_groups = {{"inlet", [](double t) { return -150.0 * (t < 0.005 ? 0.5 * (1 - std::cos(M_PI * t / 0.005)) : 1.0); }}};
  p.setup.backflow_groups.push_back({"inlet", 1.0});
  const app::BodiesRunResult r = app::run_bodies(p);
  const double phi_u = r.q.back()[0] / kDeg, phi_l = (std::numbers::pi - r.q.back()[1]) / kDeg;
  double peak = 0;
  int closed_at = -1;
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    if (closed_at < 0) peak = std::max(peak, -r.flow_in[k]);
    if (closed_at < 0 && r.contacts[k] >= 2) closed_at = int(k);
  }
  std::printf("back pressure: %d steps, closed (both seated) at step %d, final phi %.4f / %.4f deg, peak backflow "
              "%.3e m2/s before closure, leakage %.3e m2/s at the end, min gap %.2e m, %.1f s\n",
              r.steps, closed_at, phi_u, phi_l, peak, -r.flow_in.back(), r.min_gap, r.wall_seconds);
  ASSERT_GE(closed_at, 0);
  EXPECT_GT(r.min_gap, -1e-9);
  EXPECT_NEAR(phi_u, 25.533332, 1e-3);
  EXPECT_NEAR(phi_l, 25.533332, 1e-3);
  EXPECT_GT(-r.flow_in.back(), 0);            // it leaks backwards through the gaps
  EXPECT_LT(-r.flow_in.back(), 0.5 * peak);   // far less than the flow that closed it
}

TEST(BodiesRun, InletTurnsIntoAPressureBoundaryAndARestartRepeatsTheStraightRun) {
  // A velocity inlet (a backflow ramped over 5 ms) for 6 ms, then the inlet's closed phase: a
  // pressure boundary at −150 Pa ramped over 3 ms. The run is made once straight through, and
  // once stopped after 16 steps and restarted from its checkpoint: both must end alike.
  const fs::path base = fs::temp_directory_path() / "valvefsi_bodies_restart";
  fs::remove_all(base);
  auto params = [&](const std::string& dir, double end) {
    app::BodiesRunParameters p = coarse_bileaflet();
    const double R = 0.5 * 0.0219;
    p.inflow = [R](const Eigen::Vector2d& x, double t) {
      const double ramp = t < 0.005 ? 0.5 * (1 - std::cos(M_PI * t / 0.005)) : 1.0;
      return Eigen::Vector2d(-0.05 * ramp * (1 - x.y() * x.y() / (R * R)), 0.0);
    };
    p.setup.pressure_groups = {{"inlet", [](double t) {
                                  const double s = std::clamp((t - 0.006) / 0.003, 0.0, 1.0);
                                  return -150.0 * 0.5 * (1 - std::cos(M_PI * s));
                                }}};
    p.inlet_pressure_phase = [](double t) { return t >= 0.006 - 1e-12; };
    p.end = end, p.out = base / dir, p.checkpoint_every = 8;
    return p;
  };
  const app::BodiesRunResult straight = app::run_bodies(params("straight", 0.012));
  const app::BodiesRunResult first = app::run_bodies(params("stopped", 0.008));
  auto again = params("stopped", 0.012);
  again.restart = true;
  const app::BodiesRunResult restarted = app::run_bodies(again);
  std::printf("restart: straight %d steps, %d remeshes; stopped at step %d (%d remeshes), restarted to step %d; "
              "final phi %.6f / %.6f deg (straight) and %.6f / %.6f deg (restarted); inflow %.4e / %.4e m2/s\n",
              straight.steps, straight.remeshes, first.steps, first.remeshes, restarted.steps,
              straight.q.back()[0] / kDeg, 180 - straight.q.back()[1] / kDeg, restarted.q.back()[0] / kDeg,
              180 - restarted.q.back()[1] / kDeg, straight.flow_in.back(), restarted.flow_in.back());
  ASSERT_EQ(restarted.steps, straight.steps);
  ASSERT_EQ(restarted.time.size(), straight.time.size());
  EXPECT_GT(first.remeshes, 0);  // the restart starts from a saved remeshed mesh
  EXPECT_EQ(restarted.remeshes, straight.remeshes);
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(restarted.q.back()[k], straight.q.back()[k], 1e-9);
  for (std::size_t n = 0; n < straight.time.size(); ++n)
    ASSERT_NEAR(restarted.flow_in[n], straight.flow_in[n], 1e-9 * std::abs(straight.flow_in[12]) + 1e-14) << "step " << n + 1;
  // The velocity inlet prescribes the backflow until 6 ms; after it, the flow is the pressure's.
  const double prescribed = straight.flow_in[11];  // t = 6 ms
  EXPECT_LT(prescribed, 0);
  EXPECT_GT(std::abs(straight.flow_in.back() - straight.flow_in[11]), 1e-3 * std::abs(prescribed));
  // history.csv has one row per step, also across the restart.
  std::ifstream h(base / "stopped" / "history.csv");
  int rows = 0;
  for (std::string line; std::getline(h, line);) rows += !line.empty() && line[0] != '#' && std::isdigit(line[0]);
  EXPECT_EQ(rows, straight.steps);
  // Its flow and orifice velocity are the run's series (what the indices use), also across the restart.
  const testsupport::History hist = testsupport::read_history(base / "stopped");
  ASSERT_EQ(hist.rows.size(), straight.time.size());
  const int q_col = hist.column("flow_in [m2/s]"), u_col = hist.column("orifice_velocity [m/s]");
  auto scale = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size())).lpNorm<Eigen::Infinity>();
  };
  const double q_scale = scale(straight.flow_in), u_scale = scale(straight.orifice_velocity);
  ASSERT_GT(u_scale, 0);
  for (std::size_t n = 0; n < straight.time.size(); ++n) {
    EXPECT_NEAR(hist.rows[n][q_col], straight.flow_in[n], 1e-9 * q_scale) << "step " << n + 1;
    EXPECT_NEAR(hist.rows[n][u_col], straight.orifice_velocity[n], 1e-9 * u_scale) << "step " << n + 1;
  }
}

TEST(BodiesRun, SeatedLeafletsAreLetGoWhenThePressureReverses) {
  // Closed by a back pressure of 150 Pa, held on the housing, and then the pressure turns
  // round to push the valve open: both leaflets must leave their seats (the wall cannot
  // pull) and open.
  app::BodiesRunParameters p = coarse_bileaflet();
  p.setup.pressure_groups = {{"inlet", [](double t) {
                                const double close = t < 0.005 ? 0.5 * (1 - std::cos(M_PI * t / 0.005)) : 1.0;
                                const double s = std::clamp((t - 0.018) / 0.004, 0.0, 1.0);
                                return -150.0 * close * std::cos(M_PI * s);  // −150 Pa, then +150 Pa
                              }}};
  p.setup.backflow_groups.push_back({"inlet", 1.0});
  p.end = 0.03;
  const app::BodiesRunResult r = app::run_bodies(p);
  int seated_at = -1;
  for (std::size_t k = 0; k < r.time.size(); ++k)
    if (seated_at < 0 && r.contacts[k] >= 2) seated_at = int(k);
  const double phi_u = r.q.back()[0] / kDeg, phi_l = (std::numbers::pi - r.q.back()[1]) / kDeg;
  std::printf("reversal: seated at step %d, %d seats, %d releases, final phi %.3f / %.3f deg, contacts at the end %d, "
              "min gap %.2e m\n",
              seated_at, r.seats, r.seat_releases, phi_u, phi_l, r.contacts.back(), r.min_gap);
  ASSERT_GE(seated_at, 0);
  EXPECT_GE(r.seats, 2);
  EXPECT_GE(r.seat_releases, 2);
  EXPECT_EQ(r.contacts.back(), 0);
  EXPECT_GT(phi_u, 26.0);  // opening again
  EXPECT_GT(phi_l, 26.0);
  EXPECT_GT(r.min_gap, -1e-9);
}
