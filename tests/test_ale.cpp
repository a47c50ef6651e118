// ALE Navier–Stokes on a moving mesh: the discrete geometric conservation law (a uniform
// flow stays uniform to round-off under arbitrary mesh motion) and the temporal orders of
// backward Euler and BDF2 when the mesh velocity comes from the same BDF formula as the
// fluid.

#include "support/flow_problem.hpp"
#include "support/polynomial_flow.hpp"
#include "support/square_mesh.hpp"
#include "physics/field_errors.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace valvefsi;
using Eigen::Matrix2d;
using Eigen::Vector2d;

namespace {

// Vertex positions x(X, t) = X + A sin(2πt) b(X) (1, 0.5) with a bump b vanishing on the
// boundary of the unit square: the interior swings back and forth, cells shear strongly.
// Mid nodes stay at edge midpoints, so cells stay straight-sided (affine) and quadratic
// fields stay exactly representable; the mesh velocity is then affine on each cell too.
struct MeshMotion {
  std::vector<Vector2d> reference;
  std::vector<std::array<int, 2>> edge_of;  // mid node -> its edge's vertices; {-1,-1} for a vertex
  double amplitude = 0.08;

  explicit MeshMotion(const mesh::Mesh& m) : reference(m.nodes), edge_of(m.nodes.size(), {-1, -1}) {
    static const int e[3][2] = {{0, 1}, {1, 2}, {2, 0}};
    for (const auto& c : m.cells)
      for (int k = 0; k < 3; ++k) edge_of[c[3 + k]] = {c[e[k][0]], c[e[k][1]]};
  }
  Vector2d vertex_at(int i, double t) const {
    const Vector2d& X = reference[i];
    const double b = std::sin(M_PI * X[0]) * std::sin(M_PI * X[1]);
    return X + amplitude * std::sin(2 * M_PI * t) * b * Vector2d(1.0, 0.5);
  }
  Vector2d at(int i, double t) const {
    if (edge_of[i][0] < 0) return vertex_at(i, t);
    return 0.5 * (vertex_at(edge_of[i][0], t) + vertex_at(edge_of[i][1], t));
  }
};

// Moves the mesh to time t and sets w = (a0 x^{n+1} + a1 x^n + a2 x^{n-1}) / Δt.
void move_mesh(testsupport::FlowProblem& fp, const MeshMotion& m, double t, double dt, const fem::BdfCoefficients& c,
               Eigen::VectorXd& w) {
  w.setZero(2 * fp.mesh.num_nodes());
  for (int i = 0; i < fp.mesh.num_nodes(); ++i) {
    const Vector2d x1 = m.at(i, t), x0 = m.at(i, t - dt), xm = m.at(i, t - 2 * dt);
    fp.mesh.nodes[i] = x1;
    w.segment<2>(2 * i) = (c.a[0] * x1 + c.a[1] * x0 + c.a[2] * xm) / dt;
  }
}

}  // namespace

TEST(Ale, UniformFlowStaysUniformOnAMovingMesh) {
  const physics::FluidProperties fluid{1.2, 0.03};
  testsupport::FlowProblem fp(testsupport::rectangle_mesh(5, 4, 0, 0, 1, 1, 0.1), fluid);
  MeshMotion motion(fp.mesh);
  motion.amplitude = 0.12;
  const Vector2d U(0.7, -0.4);
  const double p0 = 0.3, dt = 0.05;
  const int n = fp.layout.total();
  Eigen::VectorXd x(n), xn(n), xnn(n), w;
  xn.setZero();
  for (int i = 0; i < fp.mesh.num_nodes(); ++i) {
    xn[fp.space.velocity(i, 0)] = U[0], xn[fp.space.velocity(i, 1)] = U[1];
    if (fp.space.is_vertex(i)) xn[fp.space.pressure(i)] = p0;
  }
  xnn = xn;
  fem::NewtonSolver newton({1e-14, 1e-14, 10});
  double worst_u = 0, worst_p = 0, worst_w = 0;
  for (int k = 1; k <= 12; ++k) {
    const double t = 0.13 + k * dt;  // start mid-swing: the mesh velocity is never small
    physics::TimeLevels tl;
    tl.steady = false;
    tl.dt = dt;
    tl.time = t;
    tl.bdf = fem::bdf_coefficients(k == 1 ? fem::BdfOrder::One : fem::BdfOrder::Two, dt, dt);
    tl.previous = &xn;
    tl.before_previous = &xnn;
    move_mesh(fp, motion, t, dt, tl.bdf, w);
    worst_w = std::max(worst_w, w.cwiseAbs().maxCoeff());
    fp.ns.set_time_levels(tl);
    fp.ns.set_mesh_velocity(&w);
    fp.set_dirichlet([&](const Vector2d&) { return U; }, [&](const Vector2d&) { return p0; });
    x = xn;
    const auto rep = newton.solve(x, fp.J, fp.assembler());
    ASSERT_TRUE(rep.converged) << rep.reason;
    for (int i = 0; i < fp.mesh.num_nodes(); ++i) {
      worst_u = std::max(worst_u, (Vector2d(x[fp.space.velocity(i, 0)], x[fp.space.velocity(i, 1)]) - U).norm());
      if (fp.space.is_vertex(i)) worst_p = std::max(worst_p, std::abs(x[fp.space.pressure(i)] - p0));
    }
    xnn = xn, xn = x;
  }
  std::printf("GCL: max mesh speed %.3f m/s, max |u - U| = %.2e, max |p - p0| = %.2e\n", worst_w, worst_u, worst_p);
  EXPECT_GT(worst_w, 0.3);  // the mesh really moves, faster than a third of the flow
  EXPECT_LT(worst_u, 1e-13);
  EXPECT_LT(worst_p, 1e-12);
}

// u = g(t) (y², x²), p = g(t)(x + y) on the moving mesh: the exact solution lies in the
// P2/P1 space at every instant, so only the time discretisation (of the fluid and of the
// mesh velocity, by the same formula) produces error.
namespace {

double moving_mesh_error(fem::BdfOrder scheme, int steps) {
  const MeshMotion motion(testsupport::rectangle_mesh(3, 3));  // the mesh the shared run uses
  return testsupport::polynomial_flow_error(scheme, steps, [&](int i, double t) { return motion.at(i, t); });
}

void expect_order(fem::BdfOrder scheme, double min_order, const char* name) {
  std::vector<double> err;
  for (int steps : {40, 80, 160, 320}) err.push_back(moving_mesh_error(scheme, steps));
  for (std::size_t k = 1; k < err.size(); ++k) {
    const double o = std::log2(err[k - 1] / err[k]);
    std::printf("%s on a moving mesh: steps %d  |u|L2 %.3e  order %.2f\n", name, 40 << k, err[k], o);
    EXPECT_GE(o, min_order) << name << " level " << k;
  }
}
}  // namespace

TEST(Ale, BackwardEulerFirstOrderOnAMovingMesh) { expect_order(fem::BdfOrder::One, 0.9, "backward Euler"); }

TEST(Ale, Bdf2SecondOrderOnAMovingMesh) { expect_order(fem::BdfOrder::Two, 1.85, "BDF2"); }
