// Two rigid leaflets in one monolithic system (physics/hinged_flow.hpp with two bodies) on
// the bileaflet valve mesh (mesh/bileaflet_channel.hpp): the coupled Jacobian — fluid, both
// slaved surfaces, both body rows, and the mesh motion through both angles, including the
// cross terms by which one leaflet's rotation moves the mesh round the other — against
// central differences of the whole residual.
#include "mesh/bileaflet_channel.hpp"
#include "physics/hinged_flow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

using namespace valvefsi;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

struct TwoLeaflets {
  mesh::BileafletChannelGeometry g;
  mesh::Mesh mesh;
  fem::BlockLayout layout;
  std::unique_ptr<physics::TaylorHoodSpace> space;
  std::unique_ptr<physics::NavierStokes> ns;
  std::unique_ptr<mesh::MeshMotion> motion;
  std::unique_ptr<physics::HingedFlow> flow;
  fem::DirichletConditions bc;

  TwoLeaflets() {
    g.phi_upper = 50 * kDeg, g.phi_lower = 60 * kDeg;
    g.upstream_length = g.downstream_length = 0.02;  // a short conduit: a small test
    g.h_far = 0.0025, g.h_leaflet = 0.0008, g.h_gap = 0.0004, g.h_housing = 0.0008;
    mesh = mesh::mesh_bileaflet_channel(g);
    space = std::make_unique<physics::TaylorHoodSpace>(mesh, layout);
    ns = std::make_unique<physics::NavierStokes>(*space, physics::FluidProperties{1050.0, 0.004});
    motion = std::make_unique<mesh::MeshMotion>(mesh, std::vector<std::string>{"leaflet_upper", "leaflet_lower"},
                                                mesh::MeshMotionOptions{mesh::MotionModel::kElasticity, 1.0});
    const auto pts = mesh::bileaflet_channel_points(g);
    // θ of physics/rigid_joint.hpp: the leaflet's direction (sin θ, −cos θ). Upper: θ = φ;
    // lower, whose direction is (sin φ, cos φ): θ = π − φ.
    physics::HingeParameters up, lo;
    up.hinge = pts.pivot_upper, up.body_group = "leaflet_upper", up.reference_angle = g.phi_upper;
    lo.hinge = pts.pivot_lower, lo.body_group = "leaflet_lower", lo.reference_angle = std::numbers::pi - g.phi_lower;
    up.inertia = lo.inertia = 4e-6;
    flow = std::make_unique<physics::HingedFlow>(mesh, *space, *ns, *motion, layout, std::vector{up, lo});
    for (const char* name : {"inlet", "wall"})
      for (int node : mesh.nodes_on(mesh.tag(name))) {
        const double y = mesh.nodes[node][1], R = 0.5 * g.inlet_diameter;
        const double u = std::string(name) == "inlet" ? 0.5 * (1 - y * y / (R * R)) : 0.0;
        bc.add(space->velocity(node, 0), u), bc.add(space->velocity(node, 1), 0.0);
      }
    flow->set_dirichlet(&bc);
  }
  std::vector<Eigen::Vector2d> positions_at(const Eigen::VectorXd& q) {
    flow->move_mesh(q);
    return mesh.nodes;
  }
};
}  // namespace

TEST(BileafletFlow, TwoBodyJacobianMatchesCentralDifferences) {
  TwoLeaflets T;
  ASSERT_EQ(T.flow->bodies(), 2);
  const int n = T.layout.total(), a = T.flow->angle_dof(0), b = T.flow->angle_dof(1);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> uni(-1, 1);
  Eigen::VectorXd x(n), xn(n), xnn(n);
  for (int i = 0; i < n; ++i) x[i] = 0.2 * uni(gen), xn[i] = 0.2 * uni(gen), xnn[i] = 0.2 * uni(gen);
  const double qa = 50 * kDeg, qb = std::numbers::pi - 60 * kDeg;
  x[a] = qa + 0.004, xn[a] = qa + 0.002, xnn[a] = qa;
  x[b] = qb - 0.003, xn[b] = qb - 0.001, xnn[b] = qb;
  const auto Xn = T.positions_at(xn.segment(a, 2)), Xnn = T.positions_at(xnn.segment(a, 2));
  physics::TimeLevels tl;
  tl.steady = false, tl.dt = 1e-3;
  tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, 1e-3, 1e-3);
  tl.previous = &xn, tl.before_previous = &xnn;
  auto ia = physics::BodyTimeIntegrator::bdf(), ib = ia;
  const auto bdf2 = fem::bdf_coefficients(fem::BdfOrder::Two, 1e-3, 1e-3);
  ia.start_step(1e-3, bdf2, {xn[a], 2.0, 10.0}, {xnn[a], 1.5, 8.0});
  ib.start_step(1e-3, bdf2, {xn[b], -1.0, -4.0}, {xnn[b], -0.5, -3.0});
  T.flow->start_step(tl, {&ia, &ib}, &Xn, &Xnn);

  fem::CscMatrix J = T.flow->make_matrix();
  Eigen::VectorXd F;
  T.flow->assemble(x, F, &J);
  std::vector<int> cols = {a, b};
  for (int k = 0; k < 8; ++k) {
    const auto& nodes = T.flow->body_nodes(k % 2);
    cols.push_back(T.space->velocity(nodes[(k * 11) % nodes.size()], k % 2));
  }
  for (int k = 0; k < 30; ++k) cols.push_back(std::uniform_int_distribution<int>(0, n - 3)(gen));
  double err = 0, entry = 0, qerr = 0, qmax = 0, cross = 0;
  for (int c : cols) {
    Eigen::VectorXd xp = x, xm = x, Fp, Fm;
    const double h = (c == a || c == b) ? 1e-5 : 1e-6;  // not the solver's own step in q
    xp[c] += h, xm[c] -= h;
    T.flow->assemble(xp, Fp, nullptr);
    T.flow->assemble(xm, Fm, nullptr);
    const Eigen::VectorXd fd = (Fp - Fm) / (2 * h);
    const bool q = c == a || c == b;
    for (int r = 0; r < n; ++r) {
      double Jrc = 0;
      try {
        Jrc = J.values()[J.position(r, c)];
      } catch (const std::logic_error&) {
        EXPECT_LT(std::abs(fd[r]), 1e-8) << "derivative outside the pattern at (" << r << ", " << c << ")";
        continue;
      }
      (q ? qerr : err) = std::max(q ? qerr : err, std::abs(Jrc - fd[r]));
      (q ? qmax : entry) = std::max(q ? qmax : entry, std::abs(fd[r]));
    }
    if (c == b) cross = std::abs(fd[a]);  // the upper body's row against the lower angle
  }
  std::printf("two-body Jacobian: (u, p) columns %.2e, q columns %.2e (relative); |dR_upper/dq_lower| = %.3e\n",
              err / entry, qerr / qmax, cross);
  EXPECT_LT(err / entry, 1e-6);
  EXPECT_LT(qerr / qmax, 1e-6);
  EXPECT_GT(cross, 0.0);  // the leaflets are coupled through the fluid and the mesh
}
