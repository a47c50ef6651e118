// One rigid leaflet through the one time stepper (solver/rigid_bodies_problem.hpp) end to
// end: a free leaflet in the valve channel, opened by a ramped inflow until it rests on its
// upper stop — monolithic Newton with the stops inside it, remeshing on the way, history
// written as it goes.

#include "mesh/valve_channel.hpp"
#include "physics/hinged_discretisation.hpp"
#include "solver/failures.hpp"
#include "solver/rigid_bodies_problem.hpp"
#include "tests/support/run_valvefsi.hpp"
#include "tests/support/stepper_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

using namespace valvefsi;

namespace {
struct FreeLeaflet {
  solver::RigidBodiesSetup setup;
  solver::StepperSettings stepper;
  std::filesystem::path out;
};
// A free leaflet in a coarse valve channel, opened by an inflow ramped to 0.2 m/s over 50 ms.
// A viscous fluid and a light leaflet keep this short; the TU/e parameters are in the
// validation run.
FreeLeaflet free_leaflet(double upper, const std::string& scratch) {
  mesh::ValveChannelGeometry g;
  g.leaflet_length = 0.02;
  g.h_far = 0.003, g.h_leaflet = 0.001, g.h_gap = 0.0008, g.h_sinus = 0.002;
  FreeLeaflet f;
  auto& p = f.setup;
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
  p.inflow = [](const Eigen::Vector2d&, double t) { return Eigen::Vector2d(0.2 * std::min(1.0, t / 0.05), 0.0); };
  p.initial = Eigen::VectorXd::Constant(1, g.theta);
  p.lower = Eigen::VectorXd::Constant(1, g.theta), p.upper = Eigen::VectorXd::Constant(1, upper);
  f.stepper = testsupport::stepper_settings(2.5e-3, 0.2);
  f.out = std::filesystem::path(VALVEFSI_BINARY_DIR) / "test_scratch" / scratch;
  std::filesystem::remove_all(f.out);
  return f;
}
}  // namespace

TEST(HingedRun, FreeLeafletOpensOntoItsUpperStop) {
  const FreeLeaflet f = free_leaflet(1.0, "HingedRun.opens");
  const double upper = f.setup.upper[0], lower = f.setup.lower[0];
  solver::RigidBodiesProblem problem(f.setup);
  const auto r = testsupport::run_steps(problem, f.stepper, f.out);
  const std::vector<double> theta = r.column("q"), time = r.column("time");
  const int stop_steps = int(testsupport::counter(problem, "stop_active_steps"));
  const auto it = std::max_element(theta.begin(), theta.end());
  std::printf("free leaflet: %d steps, theta max %.6f rad at t = %.4f s (stop %.3f), %d remeshes, %d steps on a stop, "
              "worst %d Newton iterations, %ld factorizations, %.1f s\n",
              r.stats.steps, *it, time[it - theta.begin()], upper, r.stats.remeshes, stop_steps,
              r.stats.worst_newton_iterations, r.stats.factorizations, r.stats.wall_seconds);
  EXPECT_EQ(r.stats.steps, 80);
  EXPECT_GT(r.stats.remeshes, 0);
  EXPECT_LE(r.stats.worst_newton_iterations, 8);
  EXPECT_GE(*std::min_element(theta.begin(), theta.end()), lower - 1e-9);
  EXPECT_LE(*it, upper + 1e-9);
  EXPECT_NEAR(theta.back(), upper, 1e-9);  // resting on the stop at the end
  EXPECT_GT(stop_steps, 0);
  // No chatter: one impact, and from the first arrival on the leaflet stays on the stop
  // (before the inelastic impact rule, BDF2 threw it back off three times).
  EXPECT_EQ(problem.bodies().impacts(), 1);
  std::size_t first = 0;
  while (first < theta.size() && std::abs(theta[first] - upper) > 1e-9) ++first;
  ASSERT_LT(first, theta.size());
  for (std::size_t k = first; k < theta.size(); ++k) EXPECT_NEAR(theta[k], upper, 1e-9) << "step " << k + 1;
  // history.csv: a header and one row per step
  std::ifstream h(f.out / "history.csv");
  int lines = 0;
  std::string last;
  for (std::string line; std::getline(h, line);) ++lines, last = line;
  EXPECT_EQ(lines, r.stats.steps + 1);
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
  FreeLeaflet f = free_leaflet(1.5, "HingedRun.folds");
  f.setup.remesh_quality = -1;  // never remesh
  std::string error;
  {
    solver::RigidBodiesProblem problem(f.setup);
    try {
      testsupport::run_steps(problem, f.stepper, f.out);
    } catch (const solver::StepFailure& e) {
      error = e.what();
    }
  }
  std::printf("without remeshing: %s\n", error.c_str());
  EXPECT_NE(error.find("det J <= 0 at a corner or mid-edge node"), std::string::npos) << error;
  // The angles the history accepted, on the mesh the run kept (it never remeshed).
  const testsupport::History h = testsupport::read_history(f.out);
  std::vector<double> theta;
  for (const auto& row : h.rows) theta.push_back(row[h.column("theta [rad]")]);
  ASSERT_GT(theta.size(), 5u);
  physics::HingedDiscretisation disc(f.setup.setup, f.setup.initial[0]);
  // The fold angle, by bisection between the last accepted angle and the stop.
  const double last = theta.back();
  const double last_quality = disc.quality_at(last);
  double lo = last, hi = f.setup.upper[0];
  ASSERT_LE(disc.quality_at(hi), 0.0);
  for (int i = 0; i < 40; ++i) (disc.quality_at(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  std::printf("%zu steps accepted, the last at %.6f rad with quality %.3e; the mesh folds at %.6f rad\n", theta.size(),
              last, last_quality, lo);
  for (double q : theta) EXPECT_GT(disc.quality_at(q), 0.0) << q;
  EXPECT_LT(last, lo);
}
