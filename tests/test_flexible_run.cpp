// The flexible leaflet through the one time stepper (solver/flexible_leaflet_problem.hpp): a
// 5-segment leaflet in the coarse valve channel pushed by a ramped inflow, with and without a
// remesh at every step (the leaflet meshed in its deformed shape each time): the tip's path
// must not depend on the remeshing beyond the solution transfer's error, and Newton must
// converge throughout.
#include "mesh/valve_channel.hpp"
#include "solver/flexible_leaflet_problem.hpp"
#include "tests/support/stepper_run.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace valvefsi;

namespace {
solver::FlexibleLeafletSetup parameters(double remesh_quality) {
  solver::FlexibleLeafletSetup p;
  mesh::ValveChannelGeometry g;
  g.leaflet_length = 0.015, g.leaflet_thickness = 6e-4, g.theta = 0.384;
  g.h_far = 0.003, g.h_leaflet = 0.001, g.h_gap = 0.0008, g.h_sinus = 0.002;
  p.setup.mesh_at = [g](const Eigen::VectorXd& th) {
    mesh::ValveChannelGeometry at = g;
    at.leaflet_angles.assign(th.data(), th.data() + th.size());
    return mesh::mesh_valve_channel(at);
  };
  p.setup.fluid = {1000.0, 0.004};
  p.setup.motion.model = mesh::MotionModel::kElasticity;
  auto& b = p.setup.beam;
  b.hinge = mesh::valve_channel_points(g).hinge;
  b.length = g.leaflet_length, b.segments = 5, b.bending_stiffness = 2.7e-5, b.hinge_stiffness = 0.0075;
  b.mass_per_length = 1100 * 6e-4, b.thickness = 6e-4, b.hinge_angle = 0;
  b.rest_angles.assign(5, g.theta);
  p.setup.no_slip_groups = {"wall"};
  p.inflow = [](double t) { return 0.1 * std::min(1.0, t / 0.02); };
  p.initial_angles = Eigen::VectorXd::Constant(5, g.theta);
  p.remesh_quality = remesh_quality;
  return p;
}

testsupport::SteppedRun run(double remesh_quality) {
  solver::FlexibleLeafletProblem problem(parameters(remesh_quality));
  return testsupport::run_steps(problem, testsupport::stepper_settings(1e-3, 0.012));
}
}  // namespace

TEST(FlexibleRun, TipPathDoesNotDependOnRemeshing) {
  const auto plain = run(0.0);
  const auto remeshed = run(0.999);  // a new mesh before every step
  ASSERT_EQ(plain.stats.steps, 12);
  ASSERT_EQ(remeshed.stats.steps, 12);
  EXPECT_EQ(plain.stats.remeshes, 0);
  EXPECT_EQ(remeshed.stats.remeshes, 12);
  const auto px = plain.column("tip_x [m]"), py = plain.column("tip_y [m]");
  const auto rx = remeshed.column("tip_x [m]"), ry = remeshed.column("tip_y [m]");
  double moved = 0, diff = 0;
  for (int k = 0; k < 12; ++k) {
    moved = std::max(moved, std::hypot(px[k] - px[0], py[k] - py[0]));
    diff = std::max(diff, std::hypot(px[k] - rx[k], py[k] - ry[k]));
  }
  std::printf("[ measured ] tip moved %.3e m in 12 ms; remeshing every step changes its path by %.3e m (%.2f %%); "
              "Newton %d / %d iterations (worst %d / %d)\n",
              moved, diff, 100 * diff / moved, int(plain.stats.newton_iterations), int(remeshed.stats.newton_iterations),
              plain.stats.worst_newton_iterations, remeshed.stats.worst_newton_iterations);
  EXPECT_GT(moved, 1e-5);
  EXPECT_LT(diff, 0.05 * moved);
  EXPECT_LE(plain.stats.worst_newton_iterations, 6);
}
