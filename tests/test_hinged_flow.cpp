// A rigid body on a revolute hinge coupled monolithically to ALE Navier–Stokes: the whole
// Jacobian (fluid, slaved body velocity, body equation, mesh motion through the angle)
// against central differences, and Newton's convergence on released-body time steps.

#include "mesh/channel_cylinder.hpp"
#include "fem/newton.hpp"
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
  auto body = physics::BodyTimeIntegrator::bdf(fem::BdfOrder::Two);
  body.start_step(0.01, 0.01, {xn[th], 2.0, 10.0}, {xnn[th], 1.5, 8.0});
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
  auto body = physics::BodyTimeIntegrator::bdf(fem::BdfOrder::Two);
  fem::CscMatrix J = P.hinged->make_matrix();
  fem::NewtonSolver newton({1e-10, 1e-14, 12});
  int worst = 0;
  for (int k = 1; k <= 6; ++k) {
    const double dtp = k == 1 ? 0.0 : dt;
    body.start_step(dt, dtp, now, before);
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
    // Quadratic: the last reduction is far beyond linear (ratio of successive relative
    // residuals squared).
    const auto& r = rep.residual_norms;
    if (r.size() >= 3) EXPECT_LT(r[r.size() - 1] / r[0], 10 * std::pow(r[r.size() - 2] / r[0], 1.5));
    before = now;
    now = body.state(x[th]);
    xnn = xn, xn = x;
    Xnn = Xn;
    Xn = P.positions_at(x[th]);
  }
  EXPECT_LE(worst, 5);
  EXPECT_GT(std::abs(now.q), 1e-6);  // the flow really turns the body
}
