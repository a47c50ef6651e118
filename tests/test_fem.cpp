// The fem layer on its own: quadrature exactness, shape functions, the sparse matrix and
// UMFPACK (including reuse of the symbolic analysis), BDF formulas, Newton's convergence.

#include "fem/bdf.hpp"
#include "fem/cell_values.hpp"
#include "fem/differenced_columns.hpp"
#include "fem/lagrange_triangle.hpp"
#include "fem/lcp_ipopt.hpp"
#include "fem/newton.hpp"
#include "fem/quadrature.hpp"
#include "fem/slaved_rows.hpp"
#include "fem/solve_failure.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace valvefsi::fem;

namespace {
// ∫ over the reference triangle of ξ^a η^b = a! b! / (a + b + 2)!
double monomial_integral(int a, int b) {
  return std::tgamma(a + 1) * std::tgamma(b + 1) / std::tgamma(a + b + 3);
}
}  // namespace

TEST(Quadrature, TriangleRulesAreExactToTheirDegree) {
  for (int degree = 1; degree <= 6; ++degree) {
    const auto& rule = triangle_rule(degree);
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b) {
        double s = 0;
        for (const auto& q : rule) s += q.weight * std::pow(q.xi[0], a) * std::pow(q.xi[1], b);
        EXPECT_NEAR(s, monomial_integral(a, b), 1e-14) << "degree " << degree << " monomial " << a << "," << b;
      }
    // and not exact one degree higher for every monomial (the table is what it claims)
    double worst = 0;
    for (int a = 0; a <= degree + 1; ++a) {
      const int b = degree + 1 - a;
      double s = 0;
      for (const auto& q : rule) s += q.weight * std::pow(q.xi[0], a) * std::pow(q.xi[1], b);
      worst = std::max(worst, std::abs(s - monomial_integral(a, b)));
    }
    if (degree != 3) {  // rule 3 is the degree-4 rule
      EXPECT_GT(worst, 1e-8) << "degree " << degree;
    }
  }
  EXPECT_THROW(triangle_rule(7), std::invalid_argument);
}

TEST(Quadrature, LineRulesAreExactToDegree2nMinus1) {
  for (int n = 1; n <= 5; ++n)
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double s = 0;
      for (const auto& q : line_rule(n)) s += q.weight * std::pow(q.s, k);
      EXPECT_NEAR(s, 1.0 / (k + 1), 1e-14) << n << " points, degree " << k;
    }
}

TEST(LagrangeTriangle, KroneckerPartitionOfUnityAndGradients) {
  for (int a = 0; a < 6; ++a) {
    const auto n = P2Triangle::values(P2Triangle::node(a));
    for (int b = 0; b < 6; ++b) EXPECT_NEAR(n[b], a == b ? 1.0 : 0.0, 1e-15);
  }
  const Eigen::Vector2d xi(0.21, 0.37);
  EXPECT_NEAR(P2Triangle::values(xi).sum(), 1.0, 1e-15);
  EXPECT_NEAR(P2Triangle::gradients(xi).colwise().sum().norm(), 0.0, 1e-14);
  const double h = 1e-6;
  for (int d = 0; d < 2; ++d) {
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    e[d] = h;
    const Eigen::Matrix<double, 6, 1> fd = (P2Triangle::values(xi + e) - P2Triangle::values(xi - e)) / (2 * h);
    EXPECT_LT((fd - P2Triangle::gradients(xi).col(d)).norm(), 1e-9);
  }
}

// The second derivatives SUPG's strong residual needs. On a curved (isoparametric) cell the
// interpolant of a coordinate is that coordinate exactly, so its Laplacian must vanish: the
// map's curvature term cancels the shape functions' own second derivatives. On a straight
// cell x² + y² is interpolated exactly, with Laplacian 4; a linear pressure's gradient is exact.
TEST(CellValues, LaplaciansAndPressureGradientsOnStraightAndCurvedCells) {
  using T = valvefsi::fem::P2Triangle;
  valvefsi::fem::CellValues<T> cv(5, true);
  Eigen::Matrix<double, 6, 2> X;
  auto curved = [](const Eigen::Vector2d& xi) {
    return Eigen::Vector2d(0.3 + xi[0] + 0.15 * xi[1] * xi[1], 0.1 + 0.8 * xi[1] + 0.1 * xi[0] * xi[1] - 0.2 * xi[0] * xi[0]);
  };
  for (int a = 0; a < 6; ++a) X.row(a) = curved(T::node(a)).transpose();
  ASSERT_TRUE(cv.reinit(X));
  double worst = 0;
  for (int q = 0; q < cv.num_points(); ++q)
    for (int m = 0; m < 2; ++m) worst = std::max(worst, std::abs(cv.laplacian(q).dot(X.col(m))));
  EXPECT_LT(worst, 1e-12) << "the Laplacian of a coordinate on a curved cell";
  double hess_only = 0;  // without the curvature term it would not vanish
  for (int m = 0; m < 2; ++m) {
    Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
    for (int a = 0; a < 6; ++a) H += X(a, m) * T::hessians()[a];
    hess_only = std::max(hess_only, H.norm());
  }
  EXPECT_GT(hess_only, 0.1);

  const Eigen::Matrix2d A{{1.2, 0.3}, {-0.2, 0.9}};
  for (int a = 0; a < 6; ++a) X.row(a) = (A * T::node(a) + Eigen::Vector2d(0.5, -0.4)).transpose();
  ASSERT_TRUE(cv.reinit(X));
  Eigen::Matrix<double, 6, 1> u;
  Eigen::Vector3d p;
  for (int a = 0; a < 6; ++a) u[a] = X.row(a).squaredNorm();
  for (int b = 0; b < 3; ++b) p[b] = 2 * X(b, 0) - 3 * X(b, 1);
  for (int q = 0; q < cv.num_points(); ++q) {
    EXPECT_NEAR(cv.laplacian(q).dot(u), 4.0, 1e-12);
    const Eigen::Vector2d gp = cv.grad_psi(q).transpose() * p;
    EXPECT_NEAR(gp[0], 2.0, 1e-12);
    EXPECT_NEAR(gp[1], -3.0, 1e-12);
  }
}

TEST(UmfpackLu, SolvesAndReusesTheSymbolicAnalysis) {
  // A random unsymmetric sparse system with a strong diagonal, from overlapping groups.
  const int n = 300;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> uni(-1, 1);
  std::vector<std::vector<int>> groups;
  for (int i = 0; i + 4 < n; i += 3) groups.push_back({i, i + 1, i + 2, i + 4});
  CscMatrix A = CscMatrix::from_couplings(n, groups);
  UmfpackLu lu;
  for (int round = 0; round < 3; ++round) {
    A.set_zero();
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
    for (const auto& g : groups)
      for (int r : g)
        for (int c : g) {
          const double v = uni(gen);
          A.add(r, c, v);
          D(r, c) += v;
        }
    for (int i = 0; i < n; ++i) A.add(i, i, 8.0), D(i, i) += 8.0;
    Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    lu.factorize(A);
    const Eigen::VectorXd x = lu.solve(b);
    EXPECT_LT((D * x - b).norm() / b.norm(), 1e-12);
    EXPECT_LT((A.multiply(x) - b).norm() / b.norm(), 1e-12);
  }
  EXPECT_EQ(lu.statistics().factorizations, 3);
  EXPECT_EQ(lu.statistics().symbolic_analyses, 1);  // same pattern: analysed once
  CscMatrix B = CscMatrix::from_couplings(n, groups);  // same structure, new pattern object
  for (int i = 0; i < n; ++i) B.add(i, i, 1.0);
  lu.factorize(B);
  EXPECT_EQ(lu.statistics().symbolic_analyses, 2);
  EXPECT_THROW(A.add(0, n - 1, 1.0), std::logic_error);  // outside the pattern
}

TEST(UmfpackLu, SingularMatrixIsReported) {
  CscMatrix A = CscMatrix::from_couplings(3, {{0, 1}});
  A.add(0, 0, 1), A.add(0, 1, 1), A.add(1, 0, 1), A.add(1, 1, 1), A.add(2, 2, 1);
  UmfpackLu lu;
  EXPECT_THROW(lu.factorize(A), std::runtime_error);
}

TEST(Bdf, VariableStepBdf2IsExactOnQuadratics) {
  // u(t) = 3 t² − t + 2 at t_{n-1} = 0.3, t_n = 0.5, t_{n+1} = 0.8.
  auto u = [](double t) { return 3 * t * t - t + 2; };
  const double dt = 0.3, dtp = 0.2, t1 = 0.8;
  const auto c = bdf_coefficients(BdfOrder::Two, dt, dtp);
  const double du = (c.a[0] * u(t1) + c.a[1] * u(t1 - dt) + c.a[2] * u(t1 - dt - dtp)) / dt;
  EXPECT_NEAR(du, 6 * t1 - 1, 1e-12);
  EXPECT_EQ(c.order, 2);
  EXPECT_EQ(bdf_coefficients(BdfOrder::Two, dt, 0.0).order, 1);  // first step: backward Euler
  const auto be = bdf_coefficients(BdfOrder::One, dt, dtp);
  EXPECT_NEAR(be.a[0] + be.a[1] + be.a[2], 0.0, 1e-15);  // consistency: constants have zero derivative
  EXPECT_NEAR(c.a[0] + c.a[1] + c.a[2], 0.0, 1e-14);
}

namespace {
// F(x) = (x0² + x1 − 3, x0 + x1³ − 5 + 0.1 x2, x2 − x0 x1): root near (1.5, 0.75, ...).
void nonlinear(const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J) {
  F.resize(3);
  F << x[0] * x[0] + x[1] - 3, x[0] + std::pow(x[1], 3) - 5 + 0.1 * x[2], x[2] - x[0] * x[1];
  if (!J) return;
  J->set_zero();
  J->add(0, 0, 2 * x[0]), J->add(0, 1, 1);
  J->add(1, 0, 1), J->add(1, 1, 3 * x[1] * x[1]), J->add(1, 2, 0.1);
  J->add(2, 0, -x[1]), J->add(2, 1, -x[0]), J->add(2, 2, 1);
}
}  // namespace

TEST(Newton, ConvergesQuadraticallyWithTheExactJacobian) {
  CscMatrix J = CscMatrix::from_couplings(3, {{0, 1, 2}});
  NewtonSolver newton({1e-14, 1e-14, 20});
  Eigen::VectorXd x(3);
  x << 1, 1, 1;
  const auto rep = newton.solve(x, J, nonlinear);
  ASSERT_TRUE(rep.converged) << rep.reason;
  const auto& r = rep.residual_norms;
  // quadratic: once in the basin, each residual is at most C times the square of the last
  bool quadratic = false;
  for (std::size_t k = 2; k < r.size(); ++k)
    if (r[k - 1] < 1e-2 && r[k] > 0) quadratic |= r[k] < 10 * r[k - 1] * r[k - 1];
  EXPECT_TRUE(quadratic);
  EXPECT_LE(rep.iterations, 8);
  Eigen::VectorXd F;
  nonlinear(x, F, nullptr);
  EXPECT_LT(F.norm(), 1e-14);
}

TEST(Newton, ReusedFactorizationReachesTheSameRootWithFewerFactorizations) {
  CscMatrix J = CscMatrix::from_couplings(3, {{0, 1, 2}});
  NewtonSolver full({1e-13, 1e-13, 40}), reuse({1e-13, 1e-13, 40, 1e8, true, 0.5});
  Eigen::VectorXd x1(3), x2(3);
  x1 << 1.4, 0.8, 1;
  x2 = x1;
  ASSERT_TRUE(full.solve(x1, J, nonlinear).converged);
  const auto rep = reuse.solve(x2, J, nonlinear);
  ASSERT_TRUE(rep.converged) << rep.reason;
  EXPECT_LT((x1 - x2).norm(), 1e-12);
  EXPECT_LT(reuse.lu_statistics().factorizations, full.lu_statistics().factorizations);
}

// Central-difference columns of the nonlinear residual above against its exact Jacobian; the
// other columns are left as assembled.
TEST(DifferencedColumns, MatchTheExactJacobianToTheDifferenceError) {
  CscMatrix exact = CscMatrix::from_couplings(3, {{0, 1, 2}}), J = exact;
  Eigen::VectorXd x(3), F, Fe;
  x << 1.3, 0.7, 0.9;
  nonlinear(x, Fe, &exact);
  int calls = 0;
  assemble_with_differenced_columns(x, F, J, {1, 2}, {1e-6, 1e-6},
                                    [&](const Eigen::VectorXd& v, Eigen::VectorXd& R, CscMatrix* Jv) {
                                      ++calls;
                                      nonlinear(v, R, Jv);
                                    });
  EXPECT_EQ(calls, 5);  // two per column, then x's
  EXPECT_EQ(F, Fe);
  double worst = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      const double d = std::abs(J.values()[J.position(r, c)] - exact.values()[exact.position(r, c)]);
      if (c == 0) {
        EXPECT_EQ(d, 0.0);
      }
      worst = std::max(worst, d);
    }
  std::printf("[ measured ] differenced columns: largest difference from the exact Jacobian %.2e\n", worst);
  EXPECT_LT(worst, 1e-8);  // O(h²) of the cubic term: 3 x1 h² ~ 2e-12, plus round-off ~1e-10
  EXPECT_GT(worst, 0.0);   // the columns were replaced
}

// Slaved rows: unknowns 0 and 1 take given values and their residual goes to unknown 2 with
// weights (0.5, −2); on F = A x − b that is F_2 + 0.5 F_0 − 2 F_1, J's row 2 likewise, and the
// slaved rows become x_r − g_r with identity Jacobian rows.
TEST(SlavedRows, CondenseIntoTheMasterThenReplaceTheSlavedRows) {
  Eigen::Matrix3d A;
  A << 4, 1, 2, 1, 3, -1, 2, -1, 5;
  const Eigen::Vector3d b(1, 2, 3), x(0.3, -0.2, 0.7);
  CscMatrix J = CscMatrix::from_couplings(3, {{0, 1, 2}});
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) J.add(r, c, A(r, c));
  Eigen::VectorXd F = A * x - b;
  const Eigen::Vector3d R = F;
  SlavedRows slaved;
  slaved.add({0, 1}, Eigen::Vector2d(0.25, -0.5), {{2, Eigen::Vector2d(0.5, -2.0)}});
  slaved.apply(x, F, &J);
  EXPECT_DOUBLE_EQ(F[2], R[2] + 0.5 * R[0] - 2.0 * R[1]);
  EXPECT_DOUBLE_EQ(F[0], x[0] - 0.25);
  EXPECT_DOUBLE_EQ(F[1], x[1] + 0.5);
  for (int c = 0; c < 3; ++c) {
    EXPECT_DOUBLE_EQ(J.values()[J.position(2, c)], A(2, c) + 0.5 * A(0, c) - 2.0 * A(1, c)) << c;
    EXPECT_EQ(J.values()[J.position(0, c)], c == 0 ? 1.0 : 0.0);
    EXPECT_EQ(J.values()[J.position(1, c)], c == 1 ? 1.0 : 0.0);
  }
}

// An assembly that fails at an iterate (an element inverted, fem::SolveFailure) ends the solve
// as a report, not an exception, so the time stepper can cut the step.
TEST(Newton, AFailedAssemblyIsReportedNotThrown) {
  CscMatrix J = CscMatrix::from_couplings(3, {{0, 1, 2}});
  NewtonSolver newton({1e-14, 1e-14, 20});
  Eigen::VectorXd x(3);
  x << 1, 1, 1;
  int calls = 0;
  const auto rep = newton.solve(x, J, [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, CscMatrix* Jv) {
    if (++calls == 3) throw SolveFailure("cell 7 is inverted");
    nonlinear(v, F, Jv);
  });
  EXPECT_FALSE(rep.converged);
  EXPECT_EQ(rep.reason, "cell 7 is inverted");
  EXPECT_EQ(rep.iterations, 2);  // the third assembly is the residual after the second step
}

namespace {
// F(x) = atan(x): Newton's full steps diverge from |x0| > 1.39.
void atan_residual(const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J) {
  F.resize(1);
  F[0] = std::atan(x[0]);
  if (J) {
    J->set_zero();
    J->add(0, 0, 1 / (1 + x[0] * x[0]));
  }
}
}  // namespace

TEST(Newton, ReportsDivergenceInsteadOfThrowing) {
  // F(x) = atan(x) from x0 = 3: the Newton iteration diverges.
  CscMatrix J = CscMatrix::from_couplings(1, {});
  NewtonSolver newton({1e-12, 1e-12, 10});
  Eigen::VectorXd x(1);
  x[0] = 3;
  const auto rep = newton.solve(x, J, atan_residual);
  EXPECT_FALSE(rep.converged);
  EXPECT_FALSE(rep.reason.empty());
}

// A mass-dominated step, F = (x − x_n)/Δt − b with Δt = 1e-9: rounding x to doubles leaves
// |F| ~ ulp(x)/Δt ~ 1e-7, which no iteration can lower below a tolerance of 1e-14. Newton
// stops there at its iteration limit with the solution as exact as doubles hold it, and says
// so (round_off), where before it failed and the stepper cut the step (making it worse).
// A step that meets its tolerance, and one that is still converging, are as before.
TEST(Newton, StopsAtTheResidualsRoundOffAndSaysSo) {
  const Eigen::Vector4d xn(1.0, -2.5, 3.75, 0.4), b(1e-3, 2e-3, -3e-3, 5e-4);
  auto mass_step = [&](double dt) {
    return [&, dt](const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J) {
      F = (x - xn) * (1 / dt) - b;
      if (J) {
        J->set_zero();
        for (int i = 0; i < 4; ++i) J->add(i, i, 1 / dt);
      }
    };
  };
  CscMatrix J = CscMatrix::from_couplings(4, {});
  NewtonSolver newton({1e-14, 1e-14, 6});
  Eigen::VectorXd x = xn;
  const auto tiny = newton.solve(x, J, mass_step(1e-9));
  ASSERT_TRUE(tiny.converged) << tiny.reason;
  std::printf("[ measured ] dt 1e-9: |F| %.3e after %d iterations, round-off %.3e\n", tiny.residual_norms.back(),
              tiny.iterations, tiny.round_off);
  EXPECT_EQ(tiny.iterations, 6);
  EXPECT_GT(tiny.round_off, 1e-7);
  EXPECT_LE(tiny.residual_norms.back(), tiny.round_off);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(x[i], xn[i] + 1e-9 * b[i], 4e-16 * std::abs(xn[i]));

  x = xn;
  const auto plain = newton.solve(x, J, mass_step(1.0));
  ASSERT_TRUE(plain.converged) << plain.reason;
  EXPECT_EQ(plain.round_off, 0.0);
  EXPECT_LE(plain.iterations, 2);

  // Still converging at the limit (a Jacobian 10 times too large: |F| falls by 0.9 a step).
  CscMatrix J1 = CscMatrix::from_couplings(1, {});
  Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
  const auto slow = newton.solve(y, J1, [](const Eigen::VectorXd& v, Eigen::VectorXd& F, CscMatrix* Jv) {
    F = v.array() - 2.0;
    if (Jv) Jv->set_zero(), Jv->add(0, 0, 10.0);
  });
  EXPECT_FALSE(slow.converged);
  EXPECT_EQ(slow.round_off, 0.0);
}

TEST(Newton, BacktrackingConvergesWhereFullStepsDiverge) {
  // The same atan(x) from x0 = 3: halving the steps that do not reduce |F| brings the
  // iterate into the basin, after which full steps converge quadratically to 0.
  CscMatrix J = CscMatrix::from_couplings(1, {});
  NewtonSettings s{1e-12, 1e-12, 20};
  s.max_backtracks = 4;
  NewtonSolver newton(s);
  Eigen::VectorXd x(1);
  x[0] = 3;
  const auto rep = newton.solve(x, J, atan_residual);
  ASSERT_TRUE(rep.converged) << rep.reason;
  EXPECT_LT(std::abs(x[0]), 1e-12);
  EXPECT_GE(rep.backtracks, 2);  // 3 → −9.49 and 3 → −3.25 do not reduce |atan|; 3 → −0.12 does
  EXPECT_LE(rep.iterations, 8);
  for (std::size_t k = 1; k < rep.residual_norms.size(); ++k)
    EXPECT_LT(rep.residual_norms[k], rep.residual_norms[k - 1]);  // monotone, unlike full steps
}

namespace {
// F(x) = A x + 0.05 x³ − b on a 1D Laplacian-like chain of n unknowns, and the number of
// iterations Newton takes on a held factorization of a stale matrix (the operator of another
// time step: A with 1.25 times its diagonal), with and without Anderson acceleration.
struct HeldSolve {
  int iterations = 0, factorizations = 0;
  Eigen::VectorXd x;
};
HeldSolve solve_on_held(int depth, double contraction = 0.9, double refactorization_cost = 0) {
  constexpr int n = 40;
  std::vector<std::vector<int>> groups;
  for (int i = 0; i + 1 < n; ++i) groups.push_back({i, i + 1});
  CscMatrix J = CscMatrix::from_couplings(n, groups);
  const auto fill = [&](CscMatrix& M, double diagonal_scale, const Eigen::VectorXd& x) {
    M.set_zero();
    for (int i = 0; i < n; ++i) {
      M.add(i, i, diagonal_scale * 2.0 + 0.15 * x[i] * x[i]);
      if (i > 0) M.add(i, i - 1, -0.9);
      if (i + 1 < n) M.add(i, i + 1, -0.9);
    }
  };
  const AssembleFn assemble = [&](const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* Jx) {
    F.resize(n);
    for (int i = 0; i < n; ++i)
      F[i] = 2.0 * x[i] - 0.9 * ((i > 0 ? x[i - 1] : 0.0) + (i + 1 < n ? x[i + 1] : 0.0)) + 0.05 * std::pow(x[i], 3) -
             std::sin(0.3 * i);
    if (Jx) fill(*Jx, 1.0, x);
  };
  NewtonSettings s{1e-12, 1e-14, 60, 1e8, /*reuse_factorization=*/true, contraction};
  s.acceleration_depth = depth;
  s.refactorization_cost = refactorization_cost;
  NewtonSolver newton(s);
  fill(J, 1.25, Eigen::VectorXd::Zero(n));
  newton.hold_factorization(J);
  HeldSolve r;
  r.x = Eigen::VectorXd::Zero(n);
  const auto rep = newton.solve(r.x, J, assemble);
  EXPECT_TRUE(rep.converged) << rep.reason;
  r.iterations = rep.iterations;
  r.factorizations = newton.lu_statistics().factorizations;
  return r;
}
}  // namespace

TEST(Newton, AndersonAccelerationOnAHeldFactorizationNeedsFewerIterations) {
  const HeldSolve plain = solve_on_held(0), mixed = solve_on_held(5);
  std::printf("[ measured ] on a stale factorization: %d iterations plain, %d with Anderson(5)\n", plain.iterations,
              mixed.iterations);
  EXPECT_GE(plain.iterations, 20);  // contraction about 0.3 an iteration (28 measured)
  EXPECT_LE(mixed.iterations, 0.65 * plain.iterations);  // 16 measured
  EXPECT_EQ(mixed.factorizations, plain.factorizations);  // the held one throughout: contraction < 0.9
  EXPECT_LT((mixed.x - plain.x).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Newton, AReusePolicyOnMeasuredContractionKeepsAFactorizationThatStillPays) {
  // The held factorization contracts by 0.56 at the first iteration and about 0.3 after, above
  // reuse_contraction 0.2: a fresh Jacobian at once (quadratic from there), or, priced at 50
  // iterations, the held one to the end (the first ratio asks for 46 more to 1e-12).
  const HeldSolve at_once = solve_on_held(0, 0.2, 0), priced = solve_on_held(0, 0.2, 50);
  std::printf("[ measured ] contraction 0.3 on a held factorization: %d iterations, %d factorizations at once; %d, %d "
              "priced at 50\n", at_once.iterations, at_once.factorizations, priced.iterations, priced.factorizations);
  EXPECT_EQ(priced.factorizations, 1);  // the held one only
  EXPECT_GE(at_once.factorizations, 2);
  EXPECT_LT(at_once.iterations, priced.iterations);
  EXPECT_LT((at_once.x - priced.x).cwiseAbs().maxCoeff(), 1e-10);
  // Priced below what the contraction still needs, it refreshes as before.
  EXPECT_EQ(solve_on_held(0, 0.2, 2).factorizations, at_once.factorizations);
}

TEST(Lcp, SingleContactClosesExactly) {
  const auto r = solve_lcp(Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::VectorXd::Constant(1, -1.0));
  ASSERT_TRUE(r.solved) << r.message;
  EXPECT_NEAR(r.lambda[0], 0.5, 1e-14);
  EXPECT_LT(std::abs(r.gap[0]), 1e-15);
}

TEST(Lcp, UnsymmetricPairWithOneContactActive) {
  // Both active would need λ2 = −0.2 < 0, so only the first closes: λ = (0.5, 0), gap (0, 0.25).
  Eigen::MatrixXd W(2, 2);
  W << 2, 1, -0.5, 1;
  const auto r = solve_lcp(W, Eigen::Vector2d(-1, 0.5));
  ASSERT_TRUE(r.solved) << r.message;
  EXPECT_NEAR(r.lambda[0], 0.5, 1e-12);
  EXPECT_EQ(r.lambda[1], 0.0);
  EXPECT_LT(std::abs(r.gap[0]), 1e-14);
  EXPECT_NEAR(r.gap[1], 0.25, 1e-12);
  EXPECT_GT(r.ipopt_iterations, 0);  // Ipopt did the work
  const auto open = solve_lcp(W, Eigen::Vector2d(0.1, 0.2));  // nothing in contact
  EXPECT_EQ(open.lambda.norm(), 0.0);
}

TEST(Lcp, ANonPositiveComplianceIsNamedAndDoesNotOverflowIpopt) {
  // Contact 2 has W_22 < 0, but contact 1's force opens it through W_21: λ = (1, 0), gaps
  // (0, 1.5). Ipopt used to start λ_2 at −ĝ_2 / 1e-300, overflow, and leave the problem to
  // the enumeration of basic sets; now it solves it itself.
  Eigen::MatrixXd W(2, 2);
  W << 1, 0, 2, -1;
  const auto r = solve_lcp(W, Eigen::Vector2d(-1, -0.5));
  ASSERT_TRUE(r.solved) << r.message;
  EXPECT_FALSE(r.basic_set);
  EXPECT_NEAR(r.lambda[0], 1.0, 1e-12);
  EXPECT_EQ(r.lambda[1], 0.0);
  EXPECT_NEAR(r.gap[1], 1.5, 1e-12);
  // The bileaflet run's case (t = 2.8857 s): two points of one leaflet through one freedom
  // whose coupled compliance is negative. No force opens them; the message says so.
  Eigen::MatrixXd N(2, 2);
  N << -2.776e-15, -4.791e-15, -4.791e-15, -8.267e-15;
  const auto bad = solve_lcp(N, Eigen::Vector2d(-2.67e-7, -1.79e-8));
  EXPECT_FALSE(bad.solved);
  EXPECT_NE(bad.message.find("not opened by its own force"), std::string::npos) << bad.message;
}

TEST(Lcp, TwoContactsOnOneFreedomCloseTheMoreViolatedOnly) {
  // Two points of a rigid body's edge on one wall, through one freedom: W = a aᵀ is singular
  // and the two gaps differ, so both cannot close. Only the more violated one carries a
  // force: λ = (1/2, 0) and the other gap stays open by the difference, 1e-6.
  const Eigen::MatrixXd W = Eigen::MatrixXd::Constant(2, 2, 2.0);
  const auto r = solve_lcp(W, Eigen::Vector2d(-1.0, -1.0 + 1e-6));
  ASSERT_TRUE(r.solved) << r.message;
  EXPECT_NEAR(r.lambda[0], 0.5, 1e-12);
  EXPECT_EQ(r.lambda[1], 0.0);
  EXPECT_LT(std::abs(r.gap[0]), 1e-14);
  EXPECT_NEAR(r.gap[1], 1e-6, 1e-14);
}

TEST(Lcp, ManyContactsThroughTwoFreedoms) {
  // The points of two rigid leaflets' faces (9 contacts) moved by two angles: W = G Z Gᵀ of
  // rank 2, Z unsymmetric as the fluid makes it (numbers from a bileaflet closure step).
  // Whatever the path, the answer must be an exact complementarity solution.
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(9, 2);
  G.col(0).head(5) << 1.25938e-3, 9.35131e-4, 6.03076e-4, 5.46257e-4, 2.48478e-4;
  G.col(1).tail(4) << -5.46257e-4, -8.37576e-4, -1.06008e-3, -1.25331e-3;
  Eigen::Matrix2d Z;
  Z << 3.98e-3, -1.2e-3, 2.76e-3, 1.45e-3;
  const Eigen::MatrixXd W = G * Z * G.transpose();
  Eigen::VectorXd g(9);
  g << -1.28403e-06, -3.20091e-06, -2.80882e-06, -2.5654e-06, -5.44772e-07, -3.02654e-06, -3.99203e-06,
      -3.69498e-06, -2.40801e-06;
  const auto r = solve_lcp(W, g);
  ASSERT_TRUE(r.solved) << r.message;
  std::printf("9 contacts, rank 2: %d with a force, %s\n", int((r.lambda.array() > 0).count()),
              r.basic_set ? "by the basic sets" : "by Ipopt and the polish");
  EXPECT_GE(r.lambda.minCoeff(), 0.0);
  const Eigen::VectorXd gap = g + W * r.lambda;
  EXPECT_GT(gap.minCoeff(), -1e-17);  // m: round-off of micrometre gaps
  for (int i = 0; i < 9; ++i) EXPECT_LT(std::abs(r.lambda[i] * gap[i]), 1e-15 * r.lambda.maxCoeff()) << i;
  EXPECT_LE((r.lambda.array() > 0).count(), 2);  // a basic solution: one contact per angle
  // The fallback for when Ipopt fails on such a degenerate W finds the same step.
  const auto b = solve_lcp_by_basic_sets(W, g);
  ASSERT_TRUE(b.solved) << b.message;
  EXPECT_GE(b.lambda.minCoeff(), 0.0);
  EXPECT_GT(b.gap.minCoeff(), -1e-17);
  const Eigen::Vector2d step = Z * G.transpose() * r.lambda, step_b = Z * G.transpose() * b.lambda;
  EXPECT_LT((step - step_b).norm(), 1e-9 * step.norm());
}

namespace {
// F(x) = x³ + x − c with the stop x ≤ 1: g = 1 − x ≥ 0, G = −1, b = −1.
InequalityConstraints upper_stop() {
  InequalityConstraints s;
  s.rows = {{{0, -1.0}}};
  s.b = Eigen::VectorXd::Constant(1, -1.0);
  return s;
}
AssembleFn cubic(double c) {
  return [c](const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J) {
    F.resize(1);
    F[0] = x[0] * x[0] * x[0] + x[0] - c;
    if (J) {
      J->set_zero();
      J->add(0, 0, 3 * x[0] * x[0] + 1);
    }
  };
}
}  // namespace

TEST(ConstrainedNewton, RestsOnTheStopWithTheBalancingReaction) {
  CscMatrix J = CscMatrix::from_couplings(1, {});
  NewtonSolver newton({1e-14, 1e-14, 20});
  auto stop = upper_stop();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
  const auto rep = newton.solve(x, J, cubic(5.0), &stop);  // free root 1.516 is beyond the stop
  ASSERT_TRUE(rep.converged) << rep.reason;
  EXPECT_LT(std::abs(x[0] - 1.0), 1e-15);
  EXPECT_NEAR(stop.lambda[0], 3.0, 1e-12);  // F(1) + λ = 0 → λ = −(1 + 1 − 5)
}

TEST(ConstrainedNewton, CurvatureThatMakesTheContactUnsolvableIsLeftOut) {
  // F = x − 10 pushes x onto the curved gap g = 1 − x + 0.2 x² ≥ 0 (root 1.3820, λ = 19.28).
  // Once the active set has settled, Newton would subtract λ g'' = 7.7 from J = 1: the matrix
  // turns negative, so does the contact's compliance W = g'² / J, and the complementarity
  // problem then takes λ = 0 and a step away from the wall (with the curvature always on,
  // the residual cycles 10 → 3.6 → 1.9 → 10.5 … and never converges). The plain Jacobian is
  // kept instead, and Newton on the active gap converges to the same point.
  const double c = 0.2;
  auto gap = [c](double x) { return 1 - x + c * x * x; };
  InequalityConstraints g;
  g.rows = {{{0, 0.0}}};
  g.b = Eigen::VectorXd::Zero(1);
  g.relinearise = [&](const Eigen::VectorXd& x, InequalityConstraints& cc) {
    const double slope = -1 + 2 * c * x[0];
    cc.rows[0][0].second = slope, cc.b[0] = slope * x[0] - gap(x[0]);
  };
  g.curvature = [c](const Eigen::VectorXd&, const InequalityConstraints&, const Eigen::VectorXd& lambda,
                    const std::function<void(int, int, double)>& add) { add(0, 0, lambda[0] * 2 * c); };
  g.gap_tolerance = 1e-12;
  auto push = [](const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J) {
    F.resize(1);
    F[0] = x[0] - 10;
    if (J) J->set_zero(), J->add(0, 0, 1.0);
  };
  CscMatrix J = CscMatrix::from_couplings(1, {});
  NewtonSolver newton({1e-13, 1e-13, 30});
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
  const auto rep = newton.solve(x, J, push, &g);
  ASSERT_TRUE(rep.converged) << rep.reason;
  const double root = (1 - std::sqrt(1 - 4 * c)) / (2 * c);
  EXPECT_NEAR(x[0], root, 1e-12);
  EXPECT_NEAR(g.lambda[0], (root - 10) / (-1 + 2 * c * root), 1e-9);
  EXPECT_GE(rep.fresh_retries, 1);
}

TEST(ConstrainedNewton, LeavesTheStopWhenTheLoadReverses) {
  CscMatrix J = CscMatrix::from_couplings(1, {});
  NewtonSolver newton({1e-14, 1e-14, 20});
  auto stop = upper_stop();
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);  // starting on the stop
  const auto rep = newton.solve(x, J, cubic(1.0), &stop);  // free root 0.682 < 1
  ASSERT_TRUE(rep.converged) << rep.reason;
  EXPECT_EQ(stop.lambda[0], 0.0);
  EXPECT_NEAR(x[0] * x[0] * x[0] + x[0], 1.0, 1e-14);
}
