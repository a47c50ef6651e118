// BeamSegmentLeaflet in vacuum against Euler–Bernoulli (../shared/data/benchmarks.md): a
// cantilever (clamped: the wall pivot's spring 2EI/Δl lumps the half segment next to the
// wall) under a uniform load and under a tip load, its first two natural frequencies, a
// BDF2 free vibration, and the exact Jacobian against central differences.
#include "physics/beam_segment_leaflet.hpp"

#include "fem/newton.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace valvefsi;
using physics::BeamPointLoad;
using physics::BeamSegmentLeaflet;
using physics::BeamSegmentParameters;

namespace {
constexpr double kL = 0.015, kEI = 2.7e-5, kMu = 0.66;  // ch. XI stiffness, ρ t = 1100 × 0.6 mm

BeamSegmentParameters cantilever(int N) {
  BeamSegmentParameters p;
  p.length = kL, p.segments = N, p.bending_stiffness = kEI, p.mass_per_length = kMu, p.thickness = 6e-4;
  p.hinge_stiffness = 2 * kEI / (kL / N);  // clamped
  return p;
}

struct Solved {
  Eigen::VectorXd x;
  fem::NewtonReport report;
};

Solved solve(BeamSegmentLeaflet& beam, const fem::BlockLayout& layout, Eigen::VectorXd x) {
  std::vector<std::vector<int>> g;
  beam.add_couplings(g);
  auto J = fem::CscMatrix::from_couplings(layout.total(), g);
  fem::NewtonSolver newton({1e-12, 1e-18, 30});
  auto rep = newton.solve(x, J, [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* Jp) {
    F.setZero(v.size());
    if (Jp) Jp->set_zero();
    beam.add(v, F, Jp);
  });
  return {x, rep};
}

// Static tip deflection (along +x, the beam hanging along −y) under a load of total size P.
double tip_deflection(int N, bool uniform, double P) {
  fem::BlockLayout layout;
  BeamSegmentLeaflet beam(cantilever(N), layout);
  std::vector<BeamPointLoad> loads;
  const double dl = kL / N;
  if (uniform)
    for (int i = 0; i < N; ++i) loads.push_back({i, dl / 2, 0, {P / N, 0}});  // resultants at the centres
  else
    loads.push_back({N - 1, dl, 0, {P, 0}});
  beam.set_loads(loads);
  const auto s = solve(beam, layout, beam.rest_angles());
  EXPECT_TRUE(s.report.converged);
  return beam.joints(s.x).back()[0];
}

double order(double e1, double e2) { return std::log(e1 / e2) / std::log(2.0); }
}  // namespace

TEST(BeamSegmentLeaflet, CantileverTipDeflectionConvergesToEulerBernoulli) {
  const double q = 0.01, P = 1e-3;  // small: deflection ~1e-4 L, the linear regime
  const double uniform_exact = q * std::pow(kL, 4) / (8 * kEI), tip_exact = P * std::pow(kL, 3) / (3 * kEI);
  double eu_prev = 0, et_prev = 0;
  for (int N : {5, 10, 20, 40}) {
    const double eu = std::abs(tip_deflection(N, true, q * kL) / uniform_exact - 1);
    const double et = std::abs(tip_deflection(N, false, P) / tip_exact - 1);
    std::printf("[ measured ] N = %2d: uniform load error %.3e%s, tip load error %.3e%s\n", N, eu,
                eu_prev ? (" (order " + std::to_string(order(eu_prev, eu)).substr(0, 4) + ")").c_str() : "", et,
                et_prev ? (" (order " + std::to_string(order(et_prev, et)).substr(0, 4) + ")").c_str() : "");
    if (eu_prev) {
      EXPECT_GT(order(eu_prev, eu), 1.8);
    }
    if (et_prev) {
      EXPECT_GT(order(et_prev, et), 1.8);
    }
    if (N >= 20) {
      EXPECT_LT(std::max(eu, et), 0.01);  // 1 % at N = 10 exactly: N = 20 recommended
    }
    eu_prev = eu, et_prev = et;
  }
}

TEST(BeamSegmentLeaflet, NaturalFrequenciesConvergeToTheCantilevers) {
  const double base = std::sqrt(kEI / (kMu * std::pow(kL, 4)));
  const double w1 = 1.8751 * 1.8751 * base, w2 = 4.6941 * 4.6941 * base;
  for (int N : {5, 10, 20, 40}) {
    fem::BlockLayout layout;
    BeamSegmentLeaflet beam(cantilever(N), layout);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(beam.stiffness_matrix(),
                                                                 beam.mass_matrix(beam.rest_angles()));
    const double m1 = std::sqrt(es.eigenvalues()[0]), m2 = std::sqrt(es.eigenvalues()[1]);
    std::printf("[ measured ] N = %2d: omega1 %.2f rad/s (error %+.3f %%), omega2 %.2f (error %+.3f %%)\n", N, m1,
                100 * (m1 / w1 - 1), m2, 100 * (m2 / w2 - 1));
    if (N >= 10) {
      EXPECT_NEAR(m1, w1, 0.02 * w1);
      EXPECT_NEAR(m2, w2, 0.02 * w2);
    }
  }
}

TEST(BeamSegmentLeaflet, Bdf2FreeVibrationHasTheFirstPeriod) {
  const int N = 10;
  fem::BlockLayout layout;
  BeamSegmentLeaflet beam(cantilever(N), layout);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(beam.stiffness_matrix(),
                                                               beam.mass_matrix(beam.rest_angles()));
  const double w1 = std::sqrt(es.eigenvalues()[0]), period = 2 * M_PI / w1;
  // Start from the first mode shape (small), at rest; BDF2 with 200 steps per period.
  Eigen::VectorXd x = beam.rest_angles() + 1e-4 * es.eigenvectors().col(0) / es.eigenvectors().col(0).cwiseAbs().maxCoeff();
  beam.set_state(x);
  const double dt = period / 200;
  double t = 0, prev = beam.joints(x).back()[0], dt_prev = 0;
  std::vector<double> crossings;
  for (int n = 0; n < 500; ++n) {
    beam.start_step(dt, fem::bdf_coefficients(fem::BdfOrder::Two, dt, dt_prev));
    const auto s = solve(beam, layout, x);
    ASSERT_TRUE(s.report.converged);
    x = s.x;
    beam.accept_step(x);
    t += dt, dt_prev = dt;
    const double tip = beam.joints(x).back()[0];
    if (prev > 0 && tip <= 0) crossings.push_back(t - dt * tip / (tip - prev));
    prev = tip;
  }
  ASSERT_GE(crossings.size(), 2u);
  const double measured = crossings.back() - crossings[crossings.size() - 2];
  std::printf("[ measured ] BDF2, 200 steps per period: period %.6f s against %.6f s (%+.3f %%)\n", measured, period,
              100 * (measured / period - 1));
  EXPECT_NEAR(measured, period, 2e-3 * period);
}

TEST(BeamSegmentLeaflet, JacobianMatchesCentralDifferences) {
  const int N = 6;
  auto p = cantilever(N);
  p.hinge_stiffness = 0.0075, p.hinge_angle = 0.3;
  p.rest_angles = {0.3, 0.35, 0.4, 0.45, 0.5, 0.55};  // curved
  fem::BlockLayout layout;
  BeamSegmentLeaflet beam(p, layout);
  beam.set_loads({{2, 0.001, 3e-4, {0.02, -0.01}}, {5, 0.0025, -3e-4, {-0.01, 0.03}}});
  // A dynamic BDF2 step with a nonzero history.
  Eigen::VectorXd x0(N), x1(N), x(N);
  x0 << 0.31, 0.37, 0.41, 0.44, 0.52, 0.57;
  x1 = x0 + Eigen::VectorXd::LinSpaced(N, 0.01, 0.03);
  x = x1 + Eigen::VectorXd::LinSpaced(N, -0.02, 0.02);
  beam.set_state(x0);
  beam.start_step(1e-3, fem::bdf_coefficients(fem::BdfOrder::One, 1e-3, 0));
  beam.accept_step(x1);
  beam.start_step(1e-3, fem::bdf_coefficients(fem::BdfOrder::Two, 1e-3, 1e-3));
  std::vector<std::vector<int>> g;
  beam.add_couplings(g);
  auto J = fem::CscMatrix::from_couplings(N, g);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(N);
  beam.add(x, F, &J);
  double worst = 0, scale = 0;
  for (int k = 0; k < N; ++k) {
    const double h = 1e-6;
    Eigen::VectorXd xp = x, xm = x, Fp = Eigen::VectorXd::Zero(N), Fm = Eigen::VectorXd::Zero(N);
    xp[k] += h, xm[k] -= h;
    beam.add(xp, Fp, nullptr);
    beam.add(xm, Fm, nullptr);
    const Eigen::VectorXd col = (Fp - Fm) / (2 * h);
    for (int r = 0; r < N; ++r) {
      worst = std::max(worst, std::abs(col[r] - J.values()[J.position(r, k)]));
      scale = std::max(scale, std::abs(col[r]));
    }
  }
  std::printf("[ measured ] max |J - FD| = %.2e (relative %.2e)\n", worst, worst / scale);
  EXPECT_LT(worst, 1e-7 * scale);
}
