// A flexible leaflet (the ch. XI segment chain, N = 4) coupled monolithically to ALE
// Navier–Stokes in the 2D valve channel: the whole Jacobian (fluid, slaved surface velocity,
// beam rows with the fluid's consistent force, mesh motion through the angles) against
// central differences, and Newton's convergence on released time steps.
#include "fem/newton.hpp"
#include "mesh/valve_channel.hpp"
#include "physics/flexible_leaflet_flow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace valvefsi;
using Eigen::Vector2d;

namespace {
constexpr int kN = 4;

struct Channel {
  mesh::ValveChannelGeometry g;
  mesh::Mesh mesh;
  fem::BlockLayout layout;
  std::unique_ptr<physics::TaylorHoodSpace> space;
  std::unique_ptr<physics::NavierStokes> ns;
  std::unique_ptr<mesh::MeshMotion> motion;
  std::unique_ptr<physics::BeamSegmentLeaflet> beam;
  std::unique_ptr<physics::FlexibleLeafletFlow> flow;
  fem::DirichletConditions bc;
  Eigen::VectorXd theta_ref;

  explicit Channel(double inflow) {
    g.leaflet_length = 0.015, g.leaflet_thickness = 6e-4;
    g.h_far = 0.003, g.h_leaflet = 0.001, g.h_gap = 0.0008, g.h_sinus = 0.002;
    mesh = mesh::mesh_valve_channel(g);
    space = std::make_unique<physics::TaylorHoodSpace>(mesh, layout);
    ns = std::make_unique<physics::NavierStokes>(*space, physics::FluidProperties{1000.0, 0.004});
    mesh::MeshMotionOptions mo;
    mo.model = mesh::MotionModel::kElasticity;
    motion = std::make_unique<mesh::MeshMotion>(mesh, std::vector<std::string>{"leaflet"}, mo);
    physics::BeamSegmentParameters bp;
    bp.hinge = mesh::valve_channel_points(g).hinge;
    bp.length = g.leaflet_length, bp.segments = kN, bp.bending_stiffness = 2.7e-5, bp.hinge_stiffness = 0.0075;
    bp.mass_per_length = 1100 * 6e-4, bp.thickness = 6e-4, bp.hinge_angle = 0;
    bp.rest_angles.assign(kN, g.theta);  // stress-free as meshed: straight at 22°
    beam = std::make_unique<physics::BeamSegmentLeaflet>(bp, layout);
    theta_ref = beam->rest_angles();
    flow = std::make_unique<physics::FlexibleLeafletFlow>(mesh, *space, *ns, *motion, *beam, theta_ref,
                                                          physics::FlexibleLeafletParameters{});
    std::set<int> taken(flow->body_nodes().begin(), flow->body_nodes().end());
    for (int node : mesh.nodes_on(mesh.tag("wall")))
      if (taken.insert(node).second) bc.add(space->velocity(node, 0), 0.0), bc.add(space->velocity(node, 1), 0.0);
    for (int node : mesh.nodes_on(mesh.tag("inlet")))
      if (taken.insert(node).second) bc.add(space->velocity(node, 0), inflow), bc.add(space->velocity(node, 1), 0.0);
    flow->set_dirichlet(&bc);
  }
  std::vector<Vector2d> positions_at(const Eigen::VectorXd& theta) {
    flow->move_mesh(theta);
    return mesh.nodes;
  }
};
}  // namespace

TEST(FlexibleLeafletFlow, CoupledJacobianMatchesCentralDifferences) {
  Channel C(0.1);
  const int n = C.layout.total(), o = C.beam->offset();
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> uni(-1, 1);
  Eigen::VectorXd x(n), xn(n), xnn(n);
  for (int i = 0; i < n; ++i) x[i] = 0.2 * uni(gen), xn[i] = 0.2 * uni(gen), xnn[i] = 0.2 * uni(gen);
  for (int j = 0; j < kN; ++j) {
    xnn[o + j] = C.theta_ref[j] + 0.002 * j;
    xn[o + j] = C.theta_ref[j] + 0.004 * j + 0.001;
    x[o + j] = C.theta_ref[j] + 0.007 * j + 0.003;
  }
  const double dt = 1e-3;
  C.beam->set_state(C.beam->angles(xnn));
  C.beam->start_step(dt, fem::bdf_coefficients(fem::BdfOrder::One, dt, 0));
  C.beam->accept_step(xn);
  C.beam->start_step(dt, fem::bdf_coefficients(fem::BdfOrder::Two, dt, dt));
  const auto Xn = C.positions_at(C.beam->angles(xn)), Xnn = C.positions_at(C.beam->angles(xnn));
  physics::TimeLevels tl;
  tl.steady = false, tl.dt = dt, tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, dt, dt);
  tl.previous = &xn, tl.before_previous = &xnn;
  C.flow->start_step(tl, &Xn, &Xnn);
  fem::CscMatrix J = C.flow->make_matrix(n);
  Eigen::VectorXd F;
  C.flow->assemble(x, F, &J);
  std::vector<int> cols;
  for (int j = 0; j < kN; ++j) cols.push_back(o + j);
  for (int k = 0; k < 8; ++k) cols.push_back(C.space->velocity(C.flow->body_nodes()[k * 5 % C.flow->body_nodes().size()], k % 2));
  for (int k = 0; k < 20; ++k) cols.push_back(std::uniform_int_distribution<int>(0, o - 1)(gen));
  double err_u = 0, max_u = 0, err_t = 0, max_t = 0;
  for (int c : cols) {
    const bool angle = c >= o;
    const double h = angle ? 3e-6 : 1e-6;  // not the solver's own step for the angle columns
    Eigen::VectorXd xp = x, xm = x, Fp, Fm;
    xp[c] += h, xm[c] -= h;
    C.flow->assemble(xp, Fp, nullptr);
    C.flow->assemble(xm, Fm, nullptr);
    const Eigen::VectorXd fd = (Fp - Fm) / (2 * h);
    for (int r = 0; r < n; ++r) {
      double Jrc = 0;
      try {
        Jrc = J.values()[J.position(r, c)];
      } catch (const std::logic_error&) {
        EXPECT_LT(std::abs(fd[r]), 1e-8) << "derivative outside the pattern at (" << r << ", " << c << ")";
        continue;
      }
      (angle ? err_t : err_u) = std::max(angle ? err_t : err_u, std::abs(Jrc - fd[r]));
      (angle ? max_t : max_u) = std::max(angle ? max_t : max_u, std::abs(fd[r]));
    }
  }
  std::printf("[ measured ] flexible leaflet Jacobian: (u, p) columns %.2e, angle columns %.2e (relative)\n",
              err_u / max_u, err_t / max_t);
  EXPECT_LT(err_u / max_u, 1e-6);
  EXPECT_LT(err_t / max_t, 1e-5);
}

TEST(FlexibleLeafletFlow, NewtonConvergesQuadraticallyAndTheLeafletBendsDownstream) {
  Channel C(0.02);  // a gentle impulsive start: the flow jumps to 2 cm/s
  const int n = C.layout.total(), o = C.beam->offset();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  x.segment(o, kN) = C.theta_ref;
  Eigen::VectorXd xn = x, xnn = x;
  std::vector<Vector2d> Xn = C.positions_at(C.theta_ref), Xnn = Xn;
  fem::CscMatrix J = C.flow->make_matrix(n);
  fem::NewtonSolver newton({1e-10, 1e-14, 12});
  const double dt = 1e-3;
  for (int k = 1; k <= 4; ++k) {
    C.beam->start_step(dt, fem::bdf_coefficients(fem::BdfOrder::One, dt, 0));
    physics::TimeLevels tl;
    tl.steady = false, tl.dt = dt, tl.time = k * dt, tl.bdf = fem::bdf_coefficients(fem::BdfOrder::One, dt, 0);
    tl.previous = &xn, tl.before_previous = &xnn;
    C.flow->start_step(tl, &Xn, &Xnn);
    C.bc.set_values(x);
    const auto rep = newton.solve(x, J, [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
      C.flow->assemble(v, F, Jm);
    });
    ASSERT_TRUE(rep.converged) << "step " << k << ": " << rep.reason;
    std::printf("[ measured ] step %d:", k);
    for (double r : rep.residual_norms) std::printf(" %.2e", r / rep.residual_norms[0]);
    std::printf("\n");
    // Quadratic while the residual is above the angle columns' finite-difference accuracy
    // (relative 1e-6): each reduction at least squares the relative residual (30 × its square).
    const auto& r = rep.residual_norms;
    int checked = 0;
    for (std::size_t i = 1; i + 1 < r.size(); ++i)
      if (r[i] / r[0] > 1e-6 && r[i] / r[0] < 0.1) {
        EXPECT_LT(r[i + 1] / r[0], 30 * std::pow(r[i] / r[0], 2)) << "not quadratic at step " << k << ", iteration " << i;
        ++checked;
      }
    EXPECT_GE(checked, 1);
    C.beam->accept_step(x);
    xnn = xn, xn = x;
    Xnn = Xn, Xn = C.positions_at(C.beam->angles(x));
  }
  // The flow pushes the leaflet downstream: the root turns with the flow (the hinge spring
  // is soft), the outer segments lag behind it (their inertia and added mass), the tip moves
  // downstream.
  const Eigen::VectorXd dth = C.beam->angles(x) - C.theta_ref;
  const Vector2d tip = C.beam->joints(C.beam->angles(x)).back() - C.beam->joints(C.theta_ref).back();
  std::printf("[ measured ] after 4 steps: angle changes %.3e %.3e %.3e %.3e rad, tip moved (%.3e, %.3e) m\n", dth[0],
              dth[1], dth[2], dth[3], tip[0], tip[1]);
  EXPECT_GT(dth[0], 0);
  EXPECT_GT(tip[0], 0);
}
