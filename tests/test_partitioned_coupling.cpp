// The partitioned coupling iteration of ch. VII.2.5 on the generic 1D gap model, where the
// fluid force is affine in the body acceleration: F(ẍ) = m K (c − α ẍ) (eq. VII.27, the
// position entering the gap mass balance through α Δt² ẍ). The thesis's predictions:
// relaxed subiterations converge iff ω < 2/(1 + αK); the implicit (dF/dẍ) update converges
// in one step after the two solves that measure the derivative.

#include "physics/partitioned_coupling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace valvefsi::physics;

namespace {
constexpr double kMass = 2.0, kAlpha = 1.0, kC = 3.0;

std::function<double(double)> gap_force(double K, int* solves = nullptr) {
  return [K, solves](double a) {
    if (solves) ++*solves;
    return kMass * K * (kC - kAlpha * a);
  };
}
double exact(double K) { return K * kC / (1 + kAlpha * K); }

PartitionedCouplingSettings relaxed(double omega) {
  PartitionedCouplingSettings s;
  s.mode = CouplingMode::Relaxed, s.omega = omega, s.relative_drop = 1e-8, s.max_subiterations = 2000;
  return s;
}
}  // namespace

TEST(PartitionedCoupling, RelaxedSubiterationsConvergeExactlyBelowTwoOverOnePlusAlphaK) {
  for (double K : {0.5, 10.0, 1000.0}) {
    const double critical = 2 / (1 + kAlpha * K);
    const auto below = solve_partitioned(relaxed(0.97 * critical), kMass, 0.0, gap_force(K));
    const auto above = solve_partitioned(relaxed(1.03 * critical), kMass, 0.0, gap_force(K));
    std::printf("K = %g: critical omega %.5g; at 0.97x %zu solves, at 1.03x converged %d\n", K, critical,
                below.history.size(), int(above.converged));
    ASSERT_TRUE(below.converged) << below.reason;
    EXPECT_NEAR(below.qddot, exact(K), 1e-6 * std::abs(exact(K)));
    EXPECT_FALSE(above.converged);
    // The residual grows by |1 − ω(1 + αK)| = 1.06 per subiteration above the bound.
    const auto& h = above.history;
    EXPECT_NEAR(h[11].residual / h[10].residual, -1.06, 1e-9);
    // Optimal ω = 1/(1 + αK): one update.
    const auto best = solve_partitioned(relaxed(1 / (1 + kAlpha * K)), kMass, 0.0, gap_force(K));
    EXPECT_EQ(best.history.size(), 2u);
  }
}

TEST(PartitionedCoupling, DerivativeUpdateConvergesInOneStepAfterMeasuringDfDa) {
  for (double K : {0.5, 10.0, 1000.0}) {
    for (double delta : {1e-3, 0.1, 100.0}) {
      PartitionedCouplingSettings s;
      s.mode = CouplingMode::Derivative, s.delta = delta;
      int solves = 0;
      const auto r = solve_partitioned(s, kMass, 0.5, gap_force(K, &solves));
      ASSERT_TRUE(r.converged) << r.reason;
      EXPECT_EQ(solves, 3);  // q̈ⁿ, q̈ⁿ + δ, the update
      EXPECT_NEAR(r.derivative, -kMass * K * kAlpha, 1e-6 * kMass * K);
      EXPECT_NEAR(r.qddot, exact(K), 1e-9 * std::abs(exact(K)));
    }
  }
}

TEST(PartitionedCoupling, ExplicitTakesTheForceOfOneSolve) {
  PartitionedCouplingSettings s;
  s.mode = CouplingMode::Explicit;
  int solves = 0;
  const auto r = solve_partitioned(s, kMass, 0.25, gap_force(4.0, &solves));
  EXPECT_EQ(solves, 1);
  EXPECT_DOUBLE_EQ(r.qddot, 4.0 * (kC - 0.25));
}

TEST(PartitionedCoupling, ABodyPushedOntoItsStopRestsThereWithTheStopForce) {
  // The free solution exact(10) = 2.727 is beyond the stop at 1.5: the body rests on it and
  // the stop carries F(1.5) − m 1.5.
  PartitionedCouplingSettings s;
  s.mode = CouplingMode::Derivative;
  const auto r = solve_partitioned(s, kMass, 0.0, gap_force(10.0), -1.0, 1.5);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_TRUE(r.on_upper);
  EXPECT_DOUBLE_EQ(r.qddot, 1.5);
  EXPECT_NEAR(r.stop_force, -(kMass * 10 * (kC - 1.5) - kMass * 1.5), 1e-12);
  // Released when the load reverses: the same stop, a force pulling away from it.
  const auto away = solve_partitioned(s, kMass, 1.5, [](double a) { return -kMass * 5 * (1 + a); }, -1.0, 1.5);
  ASSERT_TRUE(away.converged);
  EXPECT_FALSE(away.on_upper);
  EXPECT_NEAR(away.qddot, -5.0 / 6.0, 1e-9);
}

TEST(PartitionedCoupling, AFailedFluidSolveIsReportedWithTheHistorySoFar) {
  PartitionedCouplingSettings s;
  s.mode = CouplingMode::Relaxed, s.omega = 1.0;
  int calls = 0;
  const auto r = solve_partitioned(s, kMass, 0.0, [&](double a) {
    if (++calls == 3) throw std::runtime_error("inverted cell");
    return kMass * 1000 * (kC - a);
  });
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.history.size(), 2u);
  EXPECT_NE(r.reason.find("inverted cell"), std::string::npos);
}
