// Rigid-body time integrators on the undamped oscillator I q̈ = −k q (exact solution
// q = cos ωt): observed orders, backward Euler = BDF1 = the family's (1, 1, 0), and the
// Newmark trapezoidal rule's energy conservation.

#include "physics/body_time_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace valvefsi::physics;

namespace {
constexpr double I = 3.9e-6, k = 3.9e-6 * 4.0;  // ω = 2 rad/s
const double omega = std::sqrt(k / I);

using valvefsi::fem::BdfOrder;
using valvefsi::fem::bdf_coefficients;

// An integrator and the BDF order of its steps (the Newmark family ignores it).
struct Scheme {
  BodyTimeIntegrator integrator;
  BdfOrder order = BdfOrder::One;
};
const Scheme kBdf1{BodyTimeIntegrator::bdf(), BdfOrder::One}, kBdf2{BodyTimeIntegrator::bdf(), BdfOrder::Two};
Scheme newmark(NewmarkFamily f) { return {BodyTimeIntegrator::newmark(f)}; }

// Integrates to T = 2 with n steps; each step solves I q̈(q) + k q = 0, which is linear.
BodyState integrate(Scheme scheme, int n, double* energy_drift = nullptr) {
  BodyTimeIntegrator& integ = scheme.integrator;
  const double T = 2.0, dt = T / n;
  BodyState now{1.0, 0.0, -k / I}, before = now;
  const double e0 = 0.5 * I * now.qdot * now.qdot + 0.5 * k * now.q * now.q;
  double drift = 0;
  for (int s = 0; s < n; ++s) {
    integ.start_step(dt, bdf_coefficients(scheme.order, dt, s == 0 ? 0.0 : dt), now, before);
    // R(q) = I (a0 + a1 q) + k q = 0
    const double q = -I * integ.acceleration(0.0) / (I * integ.dacceleration_dq() + k);
    before = now;
    now = integ.state(q);
    const double e = 0.5 * I * now.qdot * now.qdot + 0.5 * k * now.q * now.q;
    drift = std::max(drift, std::abs(e - e0) / e0);
  }
  if (energy_drift) *energy_drift = drift;
  return now;
}

double error(const Scheme& s, int n) { return std::abs(integrate(s, n).q - std::cos(omega * 2.0)); }

void expect_order(const Scheme& s, double min_order, const char* name) {
  double prev = error(s, 100);
  for (int n : {200, 400, 800}) {
    const double e = error(s, n), o = std::log2(prev / e);
    std::printf("%s: %d steps, |q - q_exact| = %.3e, order %.2f\n", name, n, e, o);
    EXPECT_GE(o, min_order) << name << " at " << n << " steps";
    prev = e;
  }
}
}  // namespace

TEST(BodyTimeIntegrator, Orders) {
  expect_order(kBdf1, 0.9, "BDF1");
  expect_order(kBdf2, 1.85, "BDF2");
  expect_order(newmark(NewmarkFamily::trapezoidal()), 1.9, "Newmark 1/4,1/2");
  expect_order(newmark(NewmarkFamily::backward_euler()), 0.9, "family (1,1,0)");
}

TEST(BodyTimeIntegrator, BackwardEulerFamilyEqualsBdf1) {
  const BodyState a = integrate(kBdf1, 37);
  const BodyState b = integrate(newmark(NewmarkFamily::backward_euler()), 37);
  EXPECT_NEAR(a.q, b.q, 1e-13);
  EXPECT_NEAR(a.qdot, b.qdot, 1e-12);
}

TEST(BodyTimeIntegrator, TrapezoidalRuleConservesEnergyAndBackwardEulerDampsIt) {
  double drift_trap = 0, drift_be = 0;
  integrate(newmark(NewmarkFamily::trapezoidal()), 80, &drift_trap);
  integrate(kBdf1, 80, &drift_be);
  std::printf("energy drift over 80 steps: trapezoidal %.2e, backward Euler %.2e\n", drift_trap, drift_be);
  EXPECT_LT(drift_trap, 1e-12);
  EXPECT_GT(drift_be, 0.1);
}

TEST(BodyTimeIntegrator, DerivativesAreThoseOfTheAffineFormulas) {
  auto integ = BodyTimeIntegrator::bdf();
  integ.start_step(0.01, bdf_coefficients(BdfOrder::Two, 0.01, 0.02), {0.5, 1.0, 3.0}, {0.49, 0.8, 2.0});
  EXPECT_NEAR((integ.velocity(0.6) - integ.velocity(0.4)) / 0.2, integ.dvelocity_dq(), 1e-9);
  EXPECT_NEAR((integ.acceleration(0.6) - integ.acceleration(0.4)) / 0.2, integ.dacceleration_dq(), 1e-6);
  EXPECT_THROW(BodyTimeIntegrator::newmark({0, 0, 0}), std::invalid_argument);
}

// The acceleration-driven formulas (a partitioned coupling's) are the inverse of the
// position-driven ones (the monolithic Newton's), for BDF1/2 and the family.
TEST(BodyTimeIntegrator, AccelerationDrivenFormulasInvertThePositionDrivenOnes) {
  const BodyState now{0.5, 1.0, 3.0}, before{0.49, 0.8, 2.0};
  for (auto [integ, order] : {kBdf1, kBdf2, newmark(NewmarkFamily::trapezoidal()), newmark({0.4, 1, 0})}) {
    integ.start_step(0.01, bdf_coefficients(order, 0.01, 0.02), now, before);
    ASSERT_TRUE(integ.implicit());
    const double q = 0.513;
    const BodyState s = integ.state_from_acceleration(integ.acceleration(q));
    EXPECT_NEAR(s.q, q, 1e-13);
    EXPECT_NEAR(s.qdot, integ.velocity(q), 1e-10);
  }
  // The explicit scheme (thesis Table VII.1): q^{n+1} = q^n + Δt q̇^n, q̇^{n+1} = q̇^n + Δt q̈^n.
  auto ex = BodyTimeIntegrator::newmark({0, 0, 0}, true);
  ex.start_step(0.01, bdf_coefficients(BdfOrder::One, 0.01, 0.0), now, before);
  EXPECT_FALSE(ex.implicit());
  EXPECT_DOUBLE_EQ(ex.position_from_acceleration(123.0), 0.5 + 0.01 * 1.0);
  EXPECT_DOUBLE_EQ(ex.velocity_from_acceleration(123.0), 1.0 + 0.01 * 3.0);
}
