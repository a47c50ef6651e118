// A rigid body on a revolute hinge coupled monolithically to ALE Navier–Stokes: the whole
// Jacobian (fluid, slaved body velocity, body equation, mesh motion through the angle)
// against central differences, and Newton's convergence on released-body time steps.

#include "mesh/channel_cylinder.hpp"
#include "mesh/valve_channel.hpp"
#include "fem/newton.hpp"
#include "physics/hinged_discretisation.hpp"
#include "physics/hinged_flow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace valvefsi;
using Eigen::Vector2d;

namespace {

// The Schäfer–Turek disc hung on a hinge 0.06 m above its centre, like a pendulum, in a
// coarse channel: a body whose rotation moves the whole mesh.
struct Pendulum {
  mesh::Mesh mesh;
  fem::BlockLayout layout;
  std::unique_ptr<physics::TaylorHoodSpace> space;
  std::unique_ptr<physics::NavierStokes> ns;
  std::unique_ptr<mesh::MeshMotion> motion;
  std::unique_ptr<physics::HingedFlow> hinged;
  fem::DirichletConditions bc;
  Vector2d hinge{0.2, 0.26};

  Pendulum() {
    mesh::ChannelCylinderGeometry g;
    g.h_far = 0.06, g.h_cylinder = 0.012, g.h_wake = 0.05;
    mesh = mesh::mesh_channel_cylinder(g);
    space = std::make_unique<physics::TaylorHoodSpace>(mesh, layout);
    ns = std::make_unique<physics::NavierStokes>(*space, physics::FluidProperties{1.0, 0.01});
    motion = std::make_unique<mesh::MeshMotion>(mesh, std::vector<std::string>{"cylinder"});
    physics::HingeParameters p;
    p.hinge = hinge;
    p.inertia = 2e-3;
    p.body_group = "cylinder";
    hinged = std::make_unique<physics::HingedFlow>(mesh, *space, *ns, *motion, layout, p);
    std::set<int> body(hinged->body_nodes().begin(), hinged->body_nodes().end());
    for (const char* name : {"inlet", "walls"})
      for (int node : mesh.nodes_on(mesh.tag(name))) {
        const double y = mesh.nodes[node][1];
        const double u = std::string(name) == "inlet" ? 4 * 0.3 * y * (0.41 - y) / (0.41 * 0.41) : 0.0;
        bc.add(space->velocity(node, 0), u);
        bc.add(space->velocity(node, 1), 0.0);
      }
    hinged->set_dirichlet(&bc);
  }
  std::vector<Vector2d> positions_at(double theta) {
    hinged->move_mesh(theta);
    return mesh.nodes;
  }
};

}  // namespace

TEST(HingedFlow, CoupledJacobianMatchesCentralDifferences) {
  Pendulum P;
  const int n = P.layout.total(), th = P.hinged->angle_dof();
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> uni(-1, 1);
  Eigen::VectorXd x(n), xn(n), xnn(n);
  for (int i = 0; i < n; ++i) x[i] = 0.3 * uni(gen), xn[i] = 0.3 * uni(gen), xnn[i] = 0.3 * uni(gen);
  x[th] = 0.08, xn[th] = 0.05, xnn[th] = 0.03;
  const auto Xn = P.positions_at(xn[th]), Xnn = P.positions_at(xnn[th]);
  physics::TimeLevels tl;
  tl.steady = false;
  tl.dt = 0.01;
  tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, 0.01, 0.01);
  tl.previous = &xn;
  tl.before_previous = &xnn;
  auto body = physics::BodyTimeIntegrator::bdf();
  body.start_step(0.01, fem::bdf_coefficients(fem::BdfOrder::Two, 0.01, 0.01), {xn[th], 2.0, 10.0}, {xnn[th], 1.5, 8.0});
  P.hinged->start_step(tl, &body, &Xn, &Xnn);

  fem::CscMatrix J = P.hinged->make_matrix();
  Eigen::VectorXd F;
  P.hinged->assemble(x, F, &J);
  // Columns to check: θ, and velocities/pressures near the body (where the coupling lives)
  // plus random ones.
  std::vector<int> cols = {th};
  for (int k = 0; k < 6; ++k) {
    const int node = P.hinged->body_nodes()[k * 7 % P.hinged->body_nodes().size()];
    cols.push_back(P.space->velocity(node, 0));
  }
  for (int k = 0; k < 30; ++k) cols.push_back(std::uniform_int_distribution<int>(0, n - 2)(gen));
  double max_err = 0, max_entry = 0, theta_err = 0, theta_max = 0;
  const double h = 1e-6;
  for (int c : cols) {
    Eigen::VectorXd xp = x, xm = x, Fp, Fm;
    const double hc = c == th ? 1e-5 : h;  // a different step from the solver's own θ column
    xp[c] += hc, xm[c] -= hc;
    P.hinged->assemble(xp, Fp, nullptr);
    P.hinged->assemble(xm, Fm, nullptr);
    const Eigen::VectorXd fd = (Fp - Fm) / (2 * hc);
    for (int r = 0; r < n; ++r) {
      double Jrc = 0;
      try {
        Jrc = J.values()[J.position(r, c)];
      } catch (const std::logic_error&) {
        EXPECT_LT(std::abs(fd[r]), 1e-8) << "derivative outside the pattern at (" << r << ", " << c << ")";
        continue;
      }
      const double e = std::abs(Jrc - fd[r]);
      (c == th ? theta_err : max_err) = std::max(c == th ? theta_err : max_err, e);
      (c == th ? theta_max : max_entry) = std::max(c == th ? theta_max : max_entry, std::abs(fd[r]));
    }
  }
  std::printf("coupled Jacobian: (u, p) columns max |J - J_fd| / max |J| = %.2e; theta column %.2e\n",
              max_err / max_entry, theta_err / theta_max);
  EXPECT_LT(max_err / max_entry, 1e-6);
  EXPECT_LT(theta_err / theta_max, 1e-6);
}

TEST(HingedFlow, NewtonConvergesQuadraticallyOnReleasedBodySteps) {
  Pendulum P;
  const int n = P.layout.total(), th = P.hinged->angle_dof();
  const double dt = 0.01;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), xn = x, xnn = x;
  P.bc.set_values(xn);  // the inflow starts at once: a hard first step
  xnn = xn;
  std::vector<Vector2d> Xn = P.positions_at(0.0), Xnn = Xn;
  physics::BodyState now, before;
  auto body = physics::BodyTimeIntegrator::bdf();
  fem::CscMatrix J = P.hinged->make_matrix();
  fem::NewtonSolver newton({1e-10, 1e-14, 12});
  int worst = 0;
  for (int k = 1; k <= 6; ++k) {
    const double dtp = k == 1 ? 0.0 : dt;
    body.start_step(dt, fem::bdf_coefficients(fem::BdfOrder::Two, dt, dtp), now, before);
    physics::TimeLevels tl;
    tl.steady = false;
    tl.dt = dt;
    tl.time = k * dt;
    tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, dt, dtp);
    tl.previous = &xn;
    tl.before_previous = &xnn;
    P.hinged->start_step(tl, &body, &Xn, &Xnn);
    x = xn;
    const auto rep = newton.solve(x, J, [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
      P.hinged->assemble(v, F, Jm);
    });
    ASSERT_TRUE(rep.converged) << "step " << k << ": " << rep.reason;
    std::printf("step %d: theta = %+.6e rad, %d Newton iterations:", k, x[th], rep.iterations);
    for (double r : rep.residual_norms) std::printf(" %.2e", r / rep.residual_norms.front());
    std::printf("\n");
    worst = std::max(worst, rep.iterations);
    // Superlinear: the last relative residual is below 10 × (the one before)^1.5.
    const auto& r = rep.residual_norms;
    if (r.size() >= 3) {
      EXPECT_LT(r[r.size() - 1] / r[0], 10 * std::pow(r[r.size() - 2] / r[0], 1.5));
    }
    before = now;
    now = body.state(x[th]);
    xnn = xn, xn = x;
    Xnn = Xn;
    Xn = P.positions_at(x[th]);
  }
  EXPECT_LE(worst, 5);
  EXPECT_GT(std::abs(now.q), 1e-6);  // the flow really turns the body
}

// The TU/e leaflet geometry (20 mm leaflet, see mesh/valve_channel.hpp) driven through a
// small
// prescribed swing θ(t) = θ0 + A (1 − cos ωt) in fluid at rest: the leaflet's nodes follow the
// exact rotation, the fluid on the leaflet moves with it (slaving), and the discrete
// angular velocity converges to the analytic one at BDF2's order.
namespace {
struct SwingResult {
  double position_error = 0, slaving_error = 0, velocity_error = 0, min_quality = 1;
};

SwingResult prescribed_swing(int steps) {
  mesh::ValveChannelGeometry g;
  g.leaflet_length = 0.02;
  g.h_far = 0.003, g.h_leaflet = 0.001, g.h_gap = 0.0008, g.h_sinus = 0.002;
  mesh::Mesh mesh = mesh::mesh_valve_channel(g);
  const Vector2d hinge = mesh::valve_channel_points(g).hinge;
  fem::BlockLayout layout;
  physics::TaylorHoodSpace space(mesh, layout);
  // A viscous fluid (Re ~ 30): the leaflet pumps fluid in and out of both open ends, and
  // a do-nothing boundary with strong backflow is unstable at the TU/e viscosity; this
  // test is about kinematics.
  physics::NavierStokes ns(space, {1090.0, 0.1});
  mesh::MeshMotionOptions mo;
  mo.model = mesh::MotionModel::kElasticity;
  mesh::MeshMotion motion(mesh, {"leaflet"}, mo);
  physics::HingeParameters p;
  p.hinge = hinge, p.inertia = 3.9e-6, p.reference_angle = g.theta, p.body_group = "leaflet";
  physics::HingedFlow hinged(mesh, space, ns, motion, layout, p);
  const int th = hinged.angle_dof(), n = layout.total();
  std::set<int> on_body(hinged.body_nodes().begin(), hinged.body_nodes().end());
  const double A = 0.05, omega = 2 * M_PI / 0.5, T = 0.125, dt = T / steps;
  // Opens from the closed position and back: θ0 ≤ θ ≤ θ0 + 2A (the tip must not reach the
  // bottom wall, so the swing stays on the opening side).
  auto theta = [&](double t) { return g.theta + A * (1 - std::cos(omega * t)); };
  auto theta_dot = [&](double t) { return A * omega * std::sin(omega * t); };

  const std::vector<Vector2d> reference = mesh.nodes;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), xn = x, xnn = x;
  xn[th] = xnn[th] = g.theta;
  std::vector<Vector2d> Xn = mesh.nodes, Xnn = Xn;
  physics::BodyState now{g.theta, theta_dot(0), 0}, before = now;
  // θ at t = −Δt for the first BDF2 step: start exact, as the fluid does from rest.
  auto body = physics::BodyTimeIntegrator::bdf();
  fem::CscMatrix J = hinged.make_matrix();
  fem::NewtonSolver newton({1e-10, 1e-14, 12});
  SwingResult r;
  before = {theta(-dt), theta_dot(-dt), 0};
  hinged.move_mesh(theta(-dt));
  Xnn = mesh.nodes;
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    body.start_step(dt, fem::bdf_coefficients(fem::BdfOrder::Two, dt, dt), now, before);
    physics::TimeLevels tl;
    tl.steady = false, tl.dt = dt, tl.time = t;
    tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, dt, dt);
    tl.previous = &xn, tl.before_previous = &xnn;
    fem::DirichletConditions bc;  // no slip on the walls; the angle prescribed
    for (int node : mesh.nodes_on(mesh.tag("wall")))
      if (!on_body.count(node)) bc.add(space.velocity(node, 0), 0.0), bc.add(space.velocity(node, 1), 0.0);
    bc.add(th, theta(t));
    hinged.set_dirichlet(&bc);
    hinged.start_step(tl, &body, &Xn, &Xnn);
    x = xn;
    const auto rep = newton.solve(x, J, [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
      hinged.assemble(v, F, Jm);
    });
    EXPECT_TRUE(rep.converged) << "step " << k << ": " << rep.reason;
    hinged.move_mesh(x[th]);
    const double c = std::cos(x[th] - g.theta), s = std::sin(x[th] - g.theta);
    const double qdot = body.velocity(x[th]);
    for (int node : hinged.body_nodes()) {
      const Vector2d Xr = reference[node] - hinge;
      const Vector2d exact = hinge + Vector2d(c * Xr[0] - s * Xr[1], s * Xr[0] + c * Xr[1]);
      r.position_error = std::max(r.position_error, (mesh.nodes[node] - exact).norm());
      const Vector2d lever = mesh.nodes[node] - hinge;
      const Vector2d u(x[space.velocity(node, 0)], x[space.velocity(node, 1)]);
      r.slaving_error = std::max(r.slaving_error, (u - qdot * Vector2d(-lever[1], lever[0])).norm());
    }
    r.velocity_error = std::max(r.velocity_error, std::abs(qdot - theta_dot(t)));
    r.min_quality = std::min(r.min_quality, motion.min_quality_after([&] {
      Eigen::VectorXd d(2 * mesh.num_nodes());
      for (int i = 0; i < mesh.num_nodes(); ++i) d.segment<2>(2 * i) = mesh.nodes[i] - reference[i];
      return d;
    }()));
    before = now, now = body.state(x[th]);
    xnn = xn, xn = x;
    Xnn = Xn, Xn = mesh.nodes;
  }
  return r;
}
}  // namespace

TEST(HingedFlow, PrescribedSwingFollowsTheAnalyticKinematics) {
  const SwingResult a = prescribed_swing(12), b = prescribed_swing(24);
  const double order = std::log2(a.velocity_error / b.velocity_error);
  std::printf("prescribed swing (0.05 rad): node position error %.1e m, slaving error %.1e m/s, "
              "angular velocity error %.3e -> %.3e rad/s (order %.2f), min quality %.3f\n",
              b.position_error, b.slaving_error, a.velocity_error, b.velocity_error, order, b.min_quality);
  EXPECT_LT(b.position_error, 1e-13);
  EXPECT_LT(b.slaving_error, 1e-12);
  EXPECT_GE(order, 1.7);
  // No inverted cell through the swing. Measured with this mesh and pseudo-elastic motion:
  // 0.49 over 0 .. +0.05 rad, 0.16 over −0.05 .. +0.05 rad, an inverted cell at the hinge
  // corner at about +0.17 rad: the ~70° swing of the valve needs remeshing.
  EXPECT_GT(b.min_quality, 0.3);
}

// Opening stops as inequality constraints solved inside the Newton step: steady channel
// flow pushes the hinged disc downstream, against its upper stop (stops at ±0.02 rad, as a
// valve's URDF limits), where it must rest exactly, with a contact moment equal to the
// fluid's moment about the hinge. The flow is first solved with the disc held at θ = 0.
TEST(HingedFlow, SteadyFlowHoldsTheBodyOnItsUpperStop) {
  Pendulum P;
  const int n = P.layout.total(), th = P.hinged->angle_dof();
  const double lower = -0.02, upper = 0.02;
  P.hinged->start_step(physics::TimeLevels{}, nullptr, nullptr, nullptr);  // steady: I θ̈ absent
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  P.bc.set_values(x);
  fem::CscMatrix J = P.hinged->make_matrix();
  fem::NewtonSolver newton({1e-12, 1e-14, 20});
  auto assemble = [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* Jm) { P.hinged->assemble(v, F, Jm); };
  fem::DirichletConditions held = P.bc;
  held.add(th, 0.0);
  P.hinged->set_dirichlet(&held);
  ASSERT_TRUE(newton.solve(x, J, assemble).converged);
  const double moment_held = P.hinged->fluid_moment(x);
  P.hinged->set_dirichlet(&P.bc);

  fem::InequalityConstraints stops;  // g = θ − lower ≥ 0, g = upper − θ ≥ 0
  stops.rows = {{{th, 1.0}}, {{th, -1.0}}};
  stops.b = Eigen::Vector2d(lower, -upper);
  const auto rep = newton.solve(x, J, assemble, &stops);
  ASSERT_TRUE(rep.converged) << rep.reason;
  const double moment = P.hinged->fluid_moment(x);
  std::printf("held at 0: fluid moment %.6e; on the stop: theta - upper = %.2e rad, contact moment %.10e, "
              "fluid moment %.10e N m/m, %d Newton iterations\n",
              moment_held, x[th] - upper, stops.lambda[1], moment, rep.iterations);
  EXPECT_GT(moment_held, 0.0);  // the flow turns the disc towards +θ
  EXPECT_LT(std::abs(x[th] - upper), 1e-9);
  EXPECT_EQ(stops.lambda[0], 0.0);  // the lower stop carries nothing
  EXPECT_GT(stops.lambda[1], 0.0);
  EXPECT_NEAR(stops.lambda[1], moment, 1e-6 * std::abs(moment));
  EXPECT_LE(rep.iterations, 8);
}

// The full opening swing of the valve, 0.384 → 1.584 rad (69°) and back, prescribed, with
// the mesh regenerated whenever its quality at the next angle would fall below 0.3: no
// inverted cell, the leaflet kinematics exact through every remesh.
TEST(HingedFlow, FullSwingWithRemeshingKeepsTheKinematicsExact) {
  mesh::ValveChannelGeometry g;
  g.leaflet_length = 0.02;
  g.h_far = 0.003, g.h_leaflet = 0.001, g.h_gap = 0.0008, g.h_sinus = 0.002;
  physics::HingedSetup setup;
  setup.mesh_at = [g](const Eigen::VectorXd& q) {
    mesh::ValveChannelGeometry gg = g;
    gg.theta = q[0];
    return mesh::mesh_valve_channel(gg);
  };
  setup.fluid = {1090.0, 0.1};  // viscous, as in the small swing above
  setup.motion.model = mesh::MotionModel::kElasticity;
  setup.hinge().hinge = mesh::valve_channel_points(g).hinge;
  setup.hinge().inertia = 3.9e-6;
  setup.hinge().body_group = "leaflet";
  setup.no_slip_groups = {"wall"};
  const double A = 0.6, omega = 2 * M_PI / 0.5, T = 0.5;
  const int steps = 100;
  const double dt = T / steps;
  auto theta = [&](double t) { return g.theta + A * (1 - std::cos(omega * t)); };
  auto theta_dot = [&](double t) { return A * omega * std::sin(omega * t); };

  auto disc = std::make_unique<physics::HingedDiscretisation>(setup, theta(0));
  Eigen::VectorXd xn = Eigen::VectorXd::Zero(disc->size()), xnn = xn, x;
  xn[disc->hinged().angle_dof()] = theta(0), xnn[disc->hinged().angle_dof()] = theta(-dt);
  physics::BodyState now{theta(0), 0, 0}, before{theta(-dt), theta_dot(-dt), 0};
  auto body = physics::BodyTimeIntegrator::bdf();
  fem::NewtonSolver newton({1e-10, 1e-14, 12});
  int remeshes = 0, worst_its = 0;
  double position_error = 0, slaving_error = 0, velocity_error = 0, min_quality = 1;
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    const double q = disc->quality_at(theta(t));
    if (q < 0.3) {
      auto fresh = std::make_unique<physics::HingedDiscretisation>(setup, now.q);
      physics::TransferReport tr;
      Eigen::VectorXd xn2 = fresh->transfer_from(*disc, xn, now.q, &tr);
      Eigen::VectorXd xnn2 = fresh->transfer_from(*disc, xnn, before.q);
      std::printf("remesh at t = %.3f s, theta = %.3f rad: quality %.3f -> %.3f, %d -> %d nodes, %d nodes outside\n",
                  t - dt, now.q, q, fresh->quality_at(theta(t)), disc->mesh().num_nodes(), fresh->mesh().num_nodes(),
                  tr.outside);
      disc = std::move(fresh), xn = xn2, xnn = xnn2;
      ++remeshes;
    }
    min_quality = std::min(min_quality, disc->quality_at(theta(t)));
    const int th = disc->hinged().angle_dof();
    const auto Xn = disc->positions_at(now.q, now.q), Xnn = disc->positions_at(before.q, now.q);
    body.start_step(dt, fem::bdf_coefficients(fem::BdfOrder::Two, dt, dt), now, before);
    physics::TimeLevels tl;
    tl.steady = false, tl.dt = dt, tl.time = t;
    tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, dt, dt);
    tl.previous = &xn, tl.before_previous = &xnn;
    fem::DirichletConditions bc = disc->walls();
    bc.add(th, theta(t));
    disc->hinged().set_dirichlet(&bc);
    disc->hinged().start_step(tl, &body, &Xn, &Xnn);
    x = xn;
    const auto rep = newton.solve(x, disc->matrix(), [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
      disc->hinged().assemble(v, F, Jm);
    });
    ASSERT_TRUE(rep.converged) << "step " << k << ": " << rep.reason;
    worst_its = std::max(worst_its, rep.iterations);
    disc->hinged().move_mesh(x[th]);
    const double rot = x[th] - disc->reference_angle(), c = std::cos(rot), s = std::sin(rot);
    const double qdot = body.velocity(x[th]);
    const auto& ref = disc->motion().reference().nodes;
    for (int node : disc->hinged().body_nodes()) {
      const Vector2d r0 = ref[node] - setup.hinge().hinge;
      const Vector2d exact = setup.hinge().hinge + Vector2d(c * r0[0] - s * r0[1], s * r0[0] + c * r0[1]);
      position_error = std::max(position_error, (disc->mesh().nodes[node] - exact).norm());
      const Vector2d lever = disc->mesh().nodes[node] - setup.hinge().hinge;
      const Vector2d u(x[disc->space().velocity(node, 0)], x[disc->space().velocity(node, 1)]);
      slaving_error = std::max(slaving_error, (u - qdot * Vector2d(-lever[1], lever[0])).norm());
    }
    if (k > 2) velocity_error = std::max(velocity_error, std::abs(qdot - theta_dot(t)));
    before = now, now = body.state(x[th]);
    xnn = xn, xn = x;
  }
  std::printf("full swing: %d remeshes, min quality %.3f, worst %d Newton iterations, position error %.1e m, "
              "slaving error %.1e m/s, max |theta_dot - exact| %.3e rad/s (peak %.3f)\n",
              remeshes, min_quality, worst_its, position_error, slaving_error, velocity_error, A * omega);
  EXPECT_GE(remeshes, 2);
  EXPECT_GT(min_quality, 0.3);
  EXPECT_LT(position_error, 1e-13);
  EXPECT_LT(slaving_error, 1e-12);
  EXPECT_LT(velocity_error, 0.02 * A * omega);  // BDF2 with 100 steps per period
  EXPECT_LE(worst_its, 8);
}
