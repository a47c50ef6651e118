// Verification of the 3D Taylor–Hood core (issue 22, first step): the tetrahedron's quadrature
// and P2 functions, the structured box of tetrahedra, the Jacobian against central differences,
// spatial orders on a manufactured solution (steady Stokes and Navier–Stokes on four meshes),
// and BDF2's order in time.

#include "fem/dirichlet.hpp"
#include "fem/newton.hpp"
#include "mesh/tet_mesh.hpp"
#include "mesh/tet_mesh_gmsh.hpp"
#include "physics/flow_functionals_3d.hpp"
#include "physics/navier_stokes_3d.hpp"
#include "fem/cell_values.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace valvefsi;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

constexpr double pi = M_PI;

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

TEST(TetrahedronRule, IntegratesEveryMonomialOfItsDegreeExactly) {
  for (int degree = 1; degree <= 8; ++degree)
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b)
        for (int c = 0; a + b + c <= degree; ++c) {
          double sum = 0;
          for (const auto& q : fem::tetrahedron_rule(degree))
            sum += q.weight * std::pow(q.xi[0], a) * std::pow(q.xi[1], b) * std::pow(q.xi[2], c);
          const double exact = factorial(a) * factorial(b) * factorial(c) / factorial(a + b + c + 3);
          EXPECT_NEAR(sum, exact, 1e-15) << "degree " << degree << ", x^" << a << " y^" << b << " z^" << c;
        }
  EXPECT_THROW(fem::tetrahedron_rule(0), std::invalid_argument);
}

TEST(P2Tetrahedron, IsNodalAndItsGradientsAreTheDerivatives) {
  using T = fem::P2Tetrahedron;
  for (int a = 0; a < T::num_nodes; ++a) {
    const auto n = T::values(T::node(a));
    for (int b = 0; b < T::num_nodes; ++b) EXPECT_NEAR(n[b], a == b ? 1.0 : 0.0, 1e-15);
  }
  const T::Point xi(0.21, 0.13, 0.37);
  const double h = 1e-6;
  for (int d = 0; d < 3; ++d) {
    T::Point p = xi, m = xi;
    p[d] += h, m[d] -= h;
    const T::Values fd = (T::values(p) - T::values(m)) / (2 * h);
    EXPECT_LT((fd - T::gradients(xi).col(d)).cwiseAbs().maxCoeff(), 1e-9);
    T::Gradients gp = T::gradients(p), gm = T::gradients(m);
    for (int a = 0; a < T::num_nodes; ++a)
      EXPECT_LT(((gp.row(a) - gm.row(a)) / (2 * h) - T::hessians()[a].row(d)).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(BoxTetMesh, FillsTheBoxWithPositiveCellsAndClosesItsFaces) {
  const auto m = mesh::box_tet_mesh(Vector3d(0, 0, 0), Vector3d(1, 2, 3), {2, 3, 4});
  ASSERT_EQ(m.num_cells(), 6 * 2 * 3 * 4);
  EXPECT_EQ(m.num_nodes(), 5 * 7 * 9);
  fem::CellValues<fem::P2Tetrahedron> cv(2);
  double volume = 0;
  for (const auto& c : m.cells) {
    Eigen::Matrix<double, 10, 3> X;
    for (int a = 0; a < 10; ++a) X.row(a) = m.nodes[c[a]].transpose();
    ASSERT_TRUE(cv.reinit(X));
    for (int q = 0; q < cv.num_points(); ++q) volume += cv.jxw(q);
    for (int e = 0; e < 6; ++e) {  // every mid node in the middle of its edge, in Gmsh's order
      const auto& [i, j] = fem::P2Tetrahedron::kEdges[e];
      EXPECT_LT((m.nodes[c[4 + e]] - 0.5 * (m.nodes[c[i]] + m.nodes[c[j]])).norm(), 1e-14);
    }
  }
  EXPECT_NEAR(volume, 6.0, 1e-12);
  double area = 0;
  for (const auto& f : m.facets) {
    area += 0.5 * (m.nodes[f[1]] - m.nodes[f[0]]).cross(m.nodes[f[2]] - m.nodes[f[0]]).norm();
    EXPECT_LT((m.nodes[f[3]] - 0.5 * (m.nodes[f[0]] + m.nodes[f[1]])).norm(), 1e-14);
  }
  EXPECT_NEAR(area, 2 * (1 * 2 + 2 * 3 + 1 * 3), 1e-12);
  EXPECT_EQ(m.nodes_on(m.tag("z1")).size(), 5u * 7u);
}

// A flow problem on a box with Dirichlet velocity on every face and the pressure pinned at one
// vertex, assembled as the application does (models, then Dirichlet rows).
struct BoxFlow {
  mesh::TetMesh mesh;
  fem::BlockLayout layout;
  physics::TaylorHoodSpace3 space;
  physics::NavierStokes3 ns;
  fem::DirichletConditions bc;
  fem::CscMatrix J;

  BoxFlow(int n, physics::FluidProperties fluid)
      : mesh(mesh::box_tet_mesh(Vector3d(0, 0, 0), Vector3d(1, 1, 1), {n, n, n})), space(mesh, layout),
        ns(space, fluid) {
    std::vector<std::vector<int>> groups;
    ns.add_couplings(groups);
    J = fem::CscMatrix::from_couplings(layout.total(), groups);
  }
  void set_dirichlet(const std::function<Vector3d(const Vector3d&)>& g, const std::function<double(const Vector3d&)>& p) {
    bc.clear();
    for (const auto& [name, tag] : mesh.group_tags)
      for (int node : mesh.nodes_on(tag)) {
        const Vector3d v = g(mesh.nodes[node]);
        for (int i = 0; i < 3; ++i) bc.add(space.velocity(node, i), v[i]);
      }
    bc.add(space.pressure(mesh.cells[0][0]), p(mesh.nodes[mesh.cells[0][0]]));
  }
  fem::AssembleFn assembler() {
    return [this](const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
      F.setZero(x.size());
      if (Jm) Jm->set_zero();
      ns.add(x, F, Jm);
      bc.apply(x, F, Jm);
    };
  }
};

TEST(NavierStokes3, JacobianMatchesCentralDifferences) {
  const physics::FluidProperties fluid{1.3, 0.07};
  BoxFlow bf(1, fluid);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> uni(-1, 1);
  const int n = bf.layout.total();
  Eigen::VectorXd x(n), xn(n), xnn(n);
  for (int i = 0; i < n; ++i) x[i] = uni(gen), xn[i] = uni(gen), xnn[i] = uni(gen);
  physics::TimeLevels tl;
  tl.steady = false;
  tl.dt = 0.1;
  tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, 0.1, 0.07);
  tl.previous = &xn, tl.before_previous = &xnn;
  bf.ns.set_time_levels(tl);
  bf.ns.set_body_force([](const Vector3d& p, double) { return Vector3d(p[1], -p[0], p[2] * p[0]); });
  Eigen::VectorXd mesh_w(3 * bf.mesh.num_nodes());  // the ALE terms: a mesh velocity
  for (int i = 0; i < mesh_w.size(); ++i) mesh_w[i] = uni(gen);
  bf.ns.set_mesh_velocity(&mesh_w);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(n), Fp(n), Fm(n);
  bf.J.set_zero();
  bf.ns.add(x, F, &bf.J);
  double max_err = 0, max_entry = 0;
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h, xm[j] -= h;
    Fp.setZero(), Fm.setZero();
    bf.ns.add(xp, Fp, nullptr);
    bf.ns.add(xm, Fm, nullptr);
    const Eigen::VectorXd col = (Fp - Fm) / (2 * h);
    for (int i = 0; i < n; ++i) {
      double Jij = 0;
      try {
        Jij = bf.J.values()[bf.J.position(i, j)];
      } catch (const std::logic_error&) {
        EXPECT_EQ(col[i], 0.0) << "a derivative outside the sparsity pattern at " << i << "," << j;
      }
      max_err = std::max(max_err, std::abs(Jij - col[i]));
      max_entry = std::max(max_entry, std::abs(col[i]));
    }
  }
  std::printf("3D Jacobian vs central differences: max |J - J_fd| / max |J| = %.2e (%d unknowns)\n",
              max_err / max_entry, n);
  EXPECT_LT(max_err / max_entry, 1e-6);
}

// The ALE terms: a mesh moving with the fluid's own nodal velocity (w = u) leaves no convection,
// exactly (u and w are the same interpolant at every quadrature point).
TEST(NavierStokes3, AMeshMovingWithTheFluidCancelsTheConvection) {
  const physics::FluidProperties fluid{1.3, 0.07};
  BoxFlow bf(2, fluid);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> uni(-1, 1);
  const int n = bf.layout.total();
  Eigen::VectorXd x(n), w(3 * bf.mesh.num_nodes());
  for (int i = 0; i < n; ++i) x[i] = uni(gen);
  for (int node = 0; node < bf.mesh.num_nodes(); ++node)
    for (int k = 0; k < 3; ++k) w[3 * node + k] = x[bf.space.velocity(node, k)];
  Eigen::VectorXd moving = Eigen::VectorXd::Zero(n), still = Eigen::VectorXd::Zero(n);
  bf.ns.set_mesh_velocity(&w);
  bf.ns.add(x, moving, nullptr);
  bf.ns.set_mesh_velocity(nullptr);
  bf.ns.set_convection(false);
  bf.ns.add(x, still, nullptr);
  std::printf("[ measured ] w = u: |F_ALE - F_without convection| = %.2e (|F| %.2e)\n", (moving - still).norm(), still.norm());
  EXPECT_LT((moving - still).norm(), 1e-13 * still.norm());
}

// u = (sin πx cos πy cos πz, cos πx sin πy cos πz, −2 cos πx cos πy sin πz): divergence free,
// Δu = −3π² u; p = sin πx sin πy sin πz.
Vector3d u_exact(const Vector3d& x) {
  const double sx = std::sin(pi * x[0]), cx = std::cos(pi * x[0]), sy = std::sin(pi * x[1]),
               cy = std::cos(pi * x[1]), sz = std::sin(pi * x[2]), cz = std::cos(pi * x[2]);
  return {sx * cy * cz, cx * sy * cz, -2 * cx * cy * sz};
}
Matrix3d grad_u_exact(const Vector3d& x) {
  const double sx = std::sin(pi * x[0]), cx = std::cos(pi * x[0]), sy = std::sin(pi * x[1]),
               cy = std::cos(pi * x[1]), sz = std::sin(pi * x[2]), cz = std::cos(pi * x[2]);
  Matrix3d g;
  g << cx * cy * cz, -sx * sy * cz, -sx * cy * sz,  //
      -sx * sy * cz, cx * cy * cz, -cx * sy * sz,   //
      2 * sx * cy * sz, 2 * cx * sy * sz, -2 * cx * cy * cz;
  return pi * g;
}
double p_exact(const Vector3d& x) { return std::sin(pi * x[0]) * std::sin(pi * x[1]) * std::sin(pi * x[2]); }
Vector3d grad_p_exact(const Vector3d& x) {
  const double sx = std::sin(pi * x[0]), cx = std::cos(pi * x[0]), sy = std::sin(pi * x[1]),
               cy = std::cos(pi * x[1]), sz = std::sin(pi * x[2]), cz = std::cos(pi * x[2]);
  return pi * Vector3d(cx * sy * sz, sx * cy * sz, sx * sy * cz);
}

struct Errors {
  double u_l2 = 0, u_h1 = 0, p_l2 = 0;
};

// ||u − u_h||_L2, |u − u_h|_H1, ||p − p_h − c||_L2 with a degree-8 rule, c the mean of p − p_h
// (the pressure is fixed only up to a constant: pinned at one vertex, its error there would
// shift the whole field).
Errors errors(const BoxFlow& bf, const Eigen::VectorXd& x) {
  fem::CellValues<fem::P2Tetrahedron> cv(8);
  Errors e;
  double mean = 0, volume = 0;
  for (int pass = 0; pass < 2; ++pass)
  for (int c = 0; c < bf.mesh.num_cells(); ++c) {
    const auto d = bf.space.cell(c);
    Eigen::Matrix<double, 10, 3> X, U;
    Eigen::Vector4d P;
    for (int a = 0; a < 10; ++a) {
      X.row(a) = bf.mesh.nodes[bf.mesh.cells[c][a]].transpose();
      for (int i = 0; i < 3; ++i) U(a, i) = x[d[3 * a + i]];
    }
    for (int b = 0; b < 4; ++b) P[b] = x[d[30 + b]];
    cv.reinit(X);
    for (int q = 0; q < cv.num_points(); ++q) {
      const Vector3d& p = cv.x(q);
      const double dp = cv.psi(q).dot(P) - p_exact(p);
      if (pass == 0) {
        mean += cv.jxw(q) * dp, volume += cv.jxw(q);
        continue;
      }
      e.u_l2 += cv.jxw(q) * (U.transpose() * cv.n(q) - u_exact(p)).squaredNorm();
      e.u_h1 += cv.jxw(q) * (U.transpose() * cv.grad(q) - grad_u_exact(p)).squaredNorm();
      e.p_l2 += cv.jxw(q) * std::pow(dp - mean / volume, 2);
    }
  }
  return {std::sqrt(e.u_l2), std::sqrt(e.u_h1), std::sqrt(e.p_l2)};
}

void expect_spatial_orders(bool convection, const char* what) {
  const physics::FluidProperties fluid{1.0, 0.05};
  const std::vector<int> levels = {3, 4, 6, 8};
  std::vector<Errors> e;
  for (int n : levels) {
    BoxFlow bf(n, fluid);
    bf.ns.set_convection(convection);
    bf.ns.set_body_force([&](const Vector3d& x, double) -> Vector3d {
      Vector3d f = 3 * pi * pi * fluid.viscosity * u_exact(x) + grad_p_exact(x);
      if (convection) f += fluid.density * grad_u_exact(x) * u_exact(x);
      return f;
    });
    bf.set_dirichlet(u_exact, p_exact);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(bf.layout.total());
    fem::NewtonSolver newton({1e-12, 1e-12, 20});
    const auto rep = newton.solve(x, bf.J, bf.assembler());
    EXPECT_TRUE(rep.converged) << rep.reason;
    e.push_back(errors(bf, x));
    std::printf("%s n = %d (%d unknowns): |u|L2 %.3e  |u|H1 %.3e  |p|L2 %.3e\n", what, n, bf.layout.total(),
                e.back().u_l2, e.back().u_h1, e.back().p_l2);
  }
  for (std::size_t k = 1; k < levels.size(); ++k) {
    const double r = std::log(double(levels[k]) / levels[k - 1]);
    const double ou = std::log(e[k - 1].u_l2 / e[k].u_l2) / r, oh = std::log(e[k - 1].u_h1 / e[k].u_h1) / r,
                 op = std::log(e[k - 1].p_l2 / e[k].p_l2) / r;
    std::printf("%s orders n = %d -> %d: velocity L2 %.2f, H1 %.2f, pressure L2 %.2f\n", what, levels[k - 1],
                levels[k], ou, oh, op);
    EXPECT_GE(ou, 2.85) << what;
    EXPECT_GE(oh, 1.85) << what;
    EXPECT_GE(op, 1.85) << what;
  }
}

TEST(NavierStokes3, SteadyStokesConvergenceOrdersOnTetrahedra) { expect_spatial_orders(false, "3D Stokes"); }
TEST(NavierStokes3, SteadyNavierStokesConvergenceOrdersOnTetrahedra) { expect_spatial_orders(true, "3D Navier-Stokes"); }

// u = g(t) (y², z², x²), p = g(t) (x + y + z), g = 1 + sin 2t: divergence free and in the P2/P1
// space at every instant, so only the time discretisation's error is left. f = ρ g' U +
// ρ g² (∇U) U − μ g ΔU + g ∇P with ΔU = (2, 2, 2), ∇P = (1, 1, 1), (∇U) U = (2y z², 2z x², 2x y²).
double polynomial_flow_error(int steps) {
  const physics::FluidProperties fluid{1.0, 0.1};
  const auto g = [](double t) { return 1 + std::sin(2 * t); };
  const auto U = [](const Vector3d& x) { return Vector3d(x[1] * x[1], x[2] * x[2], x[0] * x[0]); };
  const auto P = [](const Vector3d& x) { return x[0] + x[1] + x[2]; };
  BoxFlow bf(2, fluid);
  bf.ns.set_body_force([&](const Vector3d& x, double t) -> Vector3d {
    const Vector3d conv(2 * x[1] * x[2] * x[2], 2 * x[2] * x[0] * x[0], 2 * x[0] * x[1] * x[1]);
    return fluid.density * 2 * std::cos(2 * t) * U(x) + fluid.density * g(t) * g(t) * conv -
           fluid.viscosity * g(t) * Vector3d(2, 2, 2) + g(t) * Vector3d(1, 1, 1);
  });
  const int n = bf.layout.total();
  const auto exact = [&](double t) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    for (int node = 0; node < bf.mesh.num_nodes(); ++node) {
      const Vector3d u = g(t) * U(bf.mesh.nodes[node]);
      for (int i = 0; i < 3; ++i) x[bf.space.velocity(node, i)] = u[i];
      if (bf.space.is_vertex(node)) x[bf.space.pressure(node)] = g(t) * P(bf.mesh.nodes[node]);
    }
    return x;
  };
  const double T = 1.0, dt = T / steps;
  // Both starting levels exact (t = 0 and −Δt): the order is BDF2's alone, without a first
  // step of another scheme. (From 40 steps the order is 1.61, 1.84, 1.93, 1.97, 1.98 up to 640:
  // BDF2's own approach to its asymptotic range here, the same with a backward Euler start.)
  Eigen::VectorXd xn = exact(0), xnn = exact(-dt), x;
  fem::NewtonSolver newton({1e-13, 1e-13, 20});
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    physics::TimeLevels tl;
    tl.steady = false, tl.dt = dt, tl.time = t;
    tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, dt, dt);
    tl.previous = &xn, tl.before_previous = &xnn;
    bf.ns.set_time_levels(tl);
    bf.set_dirichlet([&](const Vector3d& p) { return Vector3d(g(t) * U(p)); }, [&](const Vector3d& p) { return g(t) * P(p); });
    x = xn;
    const auto rep = newton.solve(x, bf.J, bf.assembler());
    EXPECT_TRUE(rep.converged) << rep.reason;
    xnn = xn, xn = x;
  }
  return (x - exact(T)).head(3 * bf.mesh.num_nodes()).cwiseAbs().maxCoeff();
}

TEST(NavierStokes3, Bdf2SecondOrderInTime) {
  std::vector<double> err;
  for (int steps : {80, 160, 320}) err.push_back(polynomial_flow_error(steps));
  for (std::size_t k = 1; k < err.size(); ++k) {
    const double o = std::log2(err[k - 1] / err[k]);
    std::printf("3D BDF2: steps %d  max nodal |u - u_h| %.3e  order %.2f\n", 80 << k, err[k], o);
    EXPECT_GE(o, 1.85) << "level " << k;
  }
}

}  // namespace

namespace {

// The Schäfer–Turek 3D channel from Gmsh, coarse: the fluid volume is the box's less the
// cylinder's (the curved P2 cells follow the cylinder), the groups' areas are the faces', every
// cell is positive and every straight edge's mid node in its middle (Gmsh's node order).
TEST(ChannelCylinder3d, FillsTheChannelAroundTheCylinderWithCurvedCells) {
  mesh::ChannelCylinder3dGeometry g;
  g.h_far = 0.15, g.h_cylinder = 0.04, g.refine_distance = 0.1;
  const auto m = mesh::channel_cylinder_3d(g);
  fem::CellValues<fem::P2Tetrahedron> cv(4);
  double volume = 0;
  int straight = 0;
  for (const auto& c : m.cells) {
    Eigen::Matrix<double, 10, 3> X;
    for (int a = 0; a < 10; ++a) X.row(a) = m.nodes[c[a]].transpose();
    ASSERT_TRUE(cv.reinit(X));
    for (int q = 0; q < cv.num_points(); ++q) volume += cv.jxw(q);
    for (int e = 0; e < 6; ++e) {
      const auto& [i, j] = fem::P2Tetrahedron::kEdges[e];
      const Eigen::Vector3d mid = 0.5 * (m.nodes[c[i]] + m.nodes[c[j]]);
      const double r = std::hypot(mid[0] - g.center[0], mid[1] - g.center[1]);
      if (r > g.radius + 0.02) {  // away from the cylinder every edge is straight
        EXPECT_LT((m.nodes[c[4 + e]] - mid).norm(), 1e-12);
        ++straight;
      }
    }
  }
  const double exact = g.length * g.height * g.height - pi * g.radius * g.radius * g.height;
  std::printf("3D channel: %d cells, %d nodes; volume %.9f against %.9f (%.1e)\n", m.num_cells(), m.num_nodes(), volume,
              exact, volume / exact - 1);
  EXPECT_NEAR(volume / exact, 1.0, 1e-5);
  EXPECT_GT(straight, 1000);
  std::map<std::string, double> area;
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    const auto& t = m.facets[f];
    const double a = 0.5 * (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]).norm();
    for (const auto& [name, tag] : m.group_tags)
      if (tag == m.facet_group[f]) area[name] += a;
  }
  EXPECT_NEAR(area["inlet"], g.height * g.height, 1e-12);
  EXPECT_NEAR(area["outlet"], g.height * g.height, 1e-12);
  EXPECT_NEAR(area["walls"], 4 * g.length * g.height - 2 * pi * g.radius * g.radius, 2e-3);
  EXPECT_NEAR(area["cylinder"] / (2 * pi * g.radius * g.height), 1.0, 0.02);  // flat triangles on a curve
}

TEST(ReadTetMsh, RefusesA2dMeshAndAMissingFileNamingTheFile) {
  const std::string flat = std::string(VALVEFSI_SOURCE_DIR) + "/tests/fuzz/corpus/msh/sq_v41_order2.msh";
  try {
    mesh::read_tet_msh(flat);
    ADD_FAILURE() << "a 2D mesh was read as 3D";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), flat + ": the mesh has no tetrahedra (a 2D mesh?)");
  }
  EXPECT_THROW(mesh::read_tet_msh("/no/such.msh"), std::runtime_error);
}

// Summed over every boundary node, the reactions balance the body force: the residual tested
// with a constant field is ∫ ρ(∇u)u − f (the viscous and pressure terms vanish), and the interior
// rows are zero at the solution. For Stokes flow the reactions −Σ R_u,i are ∫ f (the walls hold
// the fluid against the body force), to the solver's tolerance.
TEST(NavierStokes3, BoundaryReactionsBalanceTheBodyForce) {
  const physics::FluidProperties fluid{1.0, 0.05};
  BoxFlow bf(3, fluid);
  bf.ns.set_convection(false);
  // The manufactured force (its integral over the box vanishes) plus a uniform one, which the
  // walls must then hold.
  const auto force = [&](const Vector3d& x) -> Vector3d {
    return 3 * pi * pi * fluid.viscosity * u_exact(x) + grad_p_exact(x) + Vector3d(1, 2, 3);
  };
  bf.ns.set_body_force([&](const Vector3d& x, double) { return force(x); });
  bf.set_dirichlet(u_exact, p_exact);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(bf.layout.total());
  fem::NewtonSolver newton({1e-13, 1e-13, 5});
  ASSERT_TRUE(newton.solve(x, bf.J, bf.assembler()).converged);
  Eigen::VectorXd R = Eigen::VectorXd::Zero(x.size());
  bf.ns.add(x, R, nullptr);
  // Every boundary node once (the groups share the box's edges).
  std::set<int> boundary;
  for (const auto& [name, tag] : bf.mesh.group_tags)
    for (int n : bf.mesh.nodes_on(tag)) boundary.insert(n);
  Vector3d reaction = Vector3d::Zero();
  for (int n : boundary)
    for (int i = 0; i < 3; ++i) reaction[i] -= R[bf.space.velocity(n, i)];
  fem::CellValues<fem::P2Tetrahedron> cv(4);  // the assembly's own rule
  Vector3d f_total = Vector3d::Zero();
  for (const auto& c : bf.mesh.cells) {
    Eigen::Matrix<double, 10, 3> X;
    for (int a = 0; a < 10; ++a) X.row(a) = bf.mesh.nodes[c[a]].transpose();
    cv.reinit(X);
    for (int q = 0; q < cv.num_points(); ++q) f_total += cv.jxw(q) * force(cv.x(q));
  }
  EXPECT_LT((reaction - f_total).norm(), 1e-10 * f_total.norm()) << reaction.transpose() << " / " << f_total.transpose();
  // One face's reaction, through physics::boundary_reaction, is part of it.
  EXPECT_TRUE(physics::boundary_reaction(bf.space, R, bf.mesh.tag("x0")).allFinite());
}

}  // namespace

#ifdef VALVEFSI_HAVE_PETSC
#include "fem/petsc_solver.hpp"

namespace {

// The same Newton solve with UMFPACK, with PETSc's MUMPS and with PETSc's GMRES on Taylor–Hood's
// blocks (a Schur-complement field split found from the zero pressure diagonal): the same
// solution to the Newton tolerance.
TEST(PetscSolver, MumpsAndFieldsplitGmresGiveUmfpacksSolution) {
  const physics::FluidProperties fluid{1.0, 0.05};
  const auto solve_with = [&](std::unique_ptr<fem::SparseSolver> solver, fem::LuStatistics* stats) {
    BoxFlow bf(3, fluid);
    bf.ns.set_body_force([&](const Vector3d& x, double) -> Vector3d {
      return 3 * pi * pi * fluid.viscosity * u_exact(x) + grad_p_exact(x) + fluid.density * grad_u_exact(x) * u_exact(x);
    });
    bf.set_dirichlet(u_exact, p_exact);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(bf.layout.total());
    fem::NewtonSolver newton({1e-12, 1e-12, 20});
    if (solver) newton.set_linear_solver(std::move(solver));
    const auto rep = newton.solve(x, bf.J, bf.assembler());
    EXPECT_TRUE(rep.converged) << rep.reason;
    if (stats) *stats = newton.lu_statistics();
    return x;
  };
  const Eigen::VectorXd umfpack = solve_with(nullptr, nullptr);
  fem::LuStatistics mumps_stats, gmres_stats;
  const Eigen::VectorXd mumps = solve_with(
      std::make_unique<fem::PetscSolver>("-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"), &mumps_stats);
  const Eigen::VectorXd gmres = solve_with(
      std::make_unique<fem::PetscSolver>(
          "-ksp_type fgmres -ksp_rtol 1e-13 -ksp_atol 1e-15 -ksp_max_it 500 -pc_type fieldsplit "
          "-pc_fieldsplit_detect_saddle_point -pc_fieldsplit_type schur -pc_fieldsplit_schur_fact_type full "
          "-pc_fieldsplit_schur_precondition selfp -fieldsplit_0_ksp_type preonly -fieldsplit_0_pc_type lu "
          "-fieldsplit_1_ksp_type gmres -fieldsplit_1_ksp_rtol 1e-10 -fieldsplit_1_pc_type jacobi"),
      &gmres_stats);
  const double scale = umfpack.cwiseAbs().maxCoeff();
  std::printf("PETSc: MUMPS %.1e, fieldsplit GMRES %.1e from UMFPACK (max abs, relative); GMRES %d iterations in %d solves\n",
              (mumps - umfpack).cwiseAbs().maxCoeff() / scale, (gmres - umfpack).cwiseAbs().maxCoeff() / scale,
              gmres_stats.iterations, gmres_stats.solves);
  EXPECT_LT((mumps - umfpack).cwiseAbs().maxCoeff(), 1e-10 * scale);
  EXPECT_LT((gmres - umfpack).cwiseAbs().maxCoeff(), 1e-8 * scale);
  EXPECT_GT(gmres_stats.iterations, 0);
}

}  // namespace
#endif
