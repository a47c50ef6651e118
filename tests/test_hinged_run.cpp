// The hinged-leaflet time loop end to end: a free leaflet in the valve channel, opened by
// a ramped inflow until it rests on its upper stop — monolithic Newton with the stops
// inside it, remeshing on the way, history written as it goes.

#include "apps/hinged_run.hpp"
#include "mesh/valve_channel.hpp"
#include "physics/hinged_discretisation.hpp"
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace valvefsi;

namespace {
// A free leaflet in a coarse valve channel, opened by an inflow ramped to 0.2 m/s over 50 ms.
// A viscous fluid and a light leaflet keep this short; the TU/e parameters are in the
// validation run.
app::HingedRunParameters free_leaflet(double upper, const std::string& scratch) {
  mesh::ValveChannelGeometry g;
  g.leaflet_length = 0.02;
  g.h_far = 0.003, g.h_leaflet = 0.001, g.h_gap = 0.0008, g.h_sinus = 0.002;
  app::HingedRunParameters p;
  p.setup.mesh_at = [g](const Eigen::VectorXd& q) {
    mesh::ValveChannelGeometry gg = g;
    gg.theta = q[0];
    return mesh::mesh_valve_channel(gg);
  };
  p.setup.fluid = {1090.0, 0.02};
  p.setup.motion.model = mesh::MotionModel::kElasticity;
  p.setup.hinge().hinge = mesh::valve_channel_points(g).hinge;
  p.setup.hinge().inertia = 3.9e-6;
  p.setup.hinge().body_group = "leaflet";
  p.setup.no_slip_groups = {"wall"};
  p.inflow = [](double t) { return 0.2 * std::min(1.0, t / 0.05); };
  p.dt = 2.5e-3, p.end = 0.2;
  p.initial_angle = g.theta, p.lower = g.theta, p.upper = upper;
  p.out = std::filesystem::path(VALVEFSI_BINARY_DIR) / "test_scratch" / scratch;
  return p;
}
}  // namespace

TEST(HingedRun, FreeLeafletOpensOntoItsUpperStop) {
  const app::HingedRunParameters p = free_leaflet(1.0, "HingedRun.opens");
  const auto r = app::run_hinged(p);
  std::printf("free leaflet: %d steps, theta max %.6f rad at t = %.4f s (stop %.3f), %d remeshes, %d steps on a stop, "
              "worst %d Newton iterations, %ld factorizations, %.1f s\n",
              r.steps, r.theta_max(), r.t_theta_max(), p.upper, r.remeshes, r.stop_active_steps, r.worst_iterations,
              r.factorizations, r.wall_seconds);
  EXPECT_EQ(r.steps, 80);
  EXPECT_GT(r.remeshes, 0);
  EXPECT_LE(r.worst_iterations, 8);
  EXPECT_GE(r.theta_min(), p.lower - 1e-9);
  EXPECT_LE(r.theta_max(), p.upper + 1e-9);
  EXPECT_NEAR(r.theta.back(), p.upper, 1e-9);  // resting on the stop at the end
  EXPECT_GT(r.stop_active_steps, 0);
  // No chatter: one impact, and from the first arrival on the leaflet stays on the stop
  // (before the inelastic impact rule, BDF2 threw it back off three times).
  EXPECT_EQ(r.impacts, 1);
  std::size_t first = 0;
  while (first < r.theta.size() && std::abs(r.theta[first] - p.upper) > 1e-9) ++first;
  ASSERT_LT(first, r.theta.size());
  for (std::size_t k = first; k < r.theta.size(); ++k) EXPECT_NEAR(r.theta[k], p.upper, 1e-9) << "step " << k + 1;
  // history.csv: a header and one row per step
  std::ifstream h(p.out / "history.csv");
  int lines = 0;
  std::string last;
  for (std::string line; std::getline(h, line);) ++lines, last = line;
  EXPECT_EQ(lines, r.steps + 1);
  // At rest on the upper stop, its moment balances the fluid's: columns fluid_moment (10)
  // and stop_moment (11; lower minus upper reaction).
  std::vector<double> v;
  std::stringstream ss(last);
  for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 14u);
  std::printf("at rest on the stop: fluid moment %.10e, stop moment %.10e N m/m\n", v[10], v[11]);
  EXPECT_GT(v[10], 0.0);
  EXPECT_NEAR(-v[11], v[10], 1e-6 * std::abs(v[10]));
}

// A step that converges but leaves a curved cell folded at a corner or mid-edge node (where
// the quadrature-point checks of the assembly do not look) is cut, never accepted. With
// remeshing switched off, the leaflet opening far beyond what its mesh allows must stop the
// run at the fold: every accepted angle has a valid mesh, and the error says why.
TEST(HingedRun, AStepThatFoldsACellIsCutNotAccepted) {
  app::HingedRunParameters p = free_leaflet(1.5, "HingedRun.folds");
  p.remesh_quality = -1;  // never remesh
  std::string error;
  try {
    app::run_hinged(p);
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  std::printf("without remeshing: %s\n", error.c_str());
  EXPECT_NE(error.find("det J <= 0 at a corner or mid-edge node"), std::string::npos) << error;
  // The angles the history accepted, on the mesh the run kept (it never remeshed).
  const testsupport::History h = testsupport::read_history(p.out);
  std::vector<double> theta;
  for (const auto& row : h.rows) theta.push_back(row[h.column("theta [rad]")]);
  ASSERT_GT(theta.size(), 5u);
  physics::HingedDiscretisation disc(p.setup, p.initial_angle);
  // The fold angle, by bisection between the last accepted angle and the stop.
  const double last = theta.back();
  const double last_quality = disc.quality_at(last);
  double lo = last, hi = p.upper;
  ASSERT_LE(disc.quality_at(hi), 0.0);
  for (int i = 0; i < 40; ++i) (disc.quality_at(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  std::printf("%zu steps accepted, the last at %.6f rad with quality %.3e; the mesh folds at %.6f rad\n", theta.size(),
              last, last_quality, lo);
  for (double q : theta) EXPECT_GT(disc.quality_at(q), 0.0) << q;
  EXPECT_LT(last, lo);
}
