// The generic 1D coupling test of the thesis (ch. VII.2): the step matrices A, B of
// eq. VII.13 must have A⁻¹B's eigenvalues of eq. VII.17, and the stability boundary of
// eq. VII.22 must be where the spurious modes leave the unit circle.
#include "physics/gap_coupling_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>

using namespace valvefsi::physics;

namespace {
const BodyIntegratorFamily kPresets[] = {
    {1, 1, 0},        // backward Euler
    {0, 0, 0},        // explicit
    {0.25, 0.5, 0.25},  // Newmark, second order
    {0.5, 1, 0},      // fully implicit Newmark
    {0.4, 0.6, 0.1},  // damped Newmark (γ = 1/2 − α)
    {0.4, 1, 0}, {0.6, 1, 0}, {0.8, 1, 0}, {1.5, 1, 0},  // β = 1, γ = 0
};
const double kK[] = {0.1, 0.5, 1, 2.9, 3.1, 10, 100, 1000};
}  // namespace

TEST(GapCouplingModel, CharacteristicPolynomialIsEqVII16) {
  double worst = 0;
  for (const auto& s : kPresets)
    for (double K : kK) {
      const Eigen::Matrix3d C = gap_step_matrix_a(s, K).inverse() * gap_step_matrix_b(s, K);
      // det(λI − C) = λ³ + c2 λ² + c1 λ + c0
      const double c2 = -C.trace();
      const double c1 = C(0, 0) * C(1, 1) - C(0, 1) * C(1, 0) + C(0, 0) * C(2, 2) - C(0, 2) * C(2, 0) +
                        C(1, 1) * C(2, 2) - C(1, 2) * C(2, 1);
      const double c0 = -C.determinant();
      // (λ − 1)(λ² − p λ + q)
      const double p = (s.alpha - s.beta - s.gamma) * K / (1 + s.alpha * K), q = (1 - s.beta - s.gamma) * K / (1 + s.alpha * K);
      const double e = std::max({std::abs(c2 - (-p - 1)), std::abs(c1 - (q + p)), std::abs(c0 - (-q))});
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-12) << "alpha " << s.alpha << " beta " << s.beta << " gamma " << s.gamma << " K " << K;
    }
  std::printf("[ measured ] max coefficient error of A^-1 B's characteristic polynomial vs eq. VII.16: %.2e\n", worst);
}

TEST(GapCouplingModel, EigenvaluesAreEqVII17) {
  double worst = 0;
  for (const auto& s : kPresets)
    for (double K : kK) {
      const auto num = gap_amplification_eigenvalues(s, K);
      const auto ref = gap_spurious_eigenvalues(s, K);
      EXPECT_NEAR(std::abs(num[0] - 1.0), 0.0, 1e-12);
      // A double root (backward Euler: λ₂ = λ₃ = 0) is a defective eigenvalue, which any
      // eigensolver finds only to about sqrt(machine epsilon).
      const bool double_root = std::abs(ref[0] - ref[1]) < 1e-3;
      const double scale = std::max(1.0, std::abs(ref[0]));
      const double tol = (double_root ? 1e-7 : 1e-12) * scale;
      const double e = std::max(std::min(std::abs(num[1] - ref[0]), std::abs(num[1] - ref[1])),
                                std::min(std::abs(num[2] - ref[0]), std::abs(num[2] - ref[1])));
      if (!double_root) worst = std::max(worst, e / scale);
      EXPECT_LT(e, tol) << "alpha " << s.alpha << " beta " << s.beta << " K " << K;
    }
  std::printf("[ measured ] max relative eigenvalue error vs eq. VII.17 (simple roots): %.2e\n", worst);
}

TEST(GapCouplingModel, ThesisSpecialCases) {
  for (double K : kK) {
    // Explicit (α = β = 0): some γ makes it stable only for K < 3 (the thesis's statement,
    // with γ free; with γ = 0 only for K < 1), whatever Δt (Δt does not enter).
    bool some_gamma = false;
    for (double g = -2; g <= 2; g += 1e-4) some_gamma |= gap_scheme_stable({0, 0, g}, K);
    EXPECT_EQ(some_gamma, K < 3) << K;
    EXPECT_EQ(gap_scheme_stable({0, 0, 0}, K), K < 1) << K;
    // Newmark α = 1/4, β = 1/2: λ = (−K ± 2i√K)/(K + 4), modulus sqrt(K/(K+4)) -> 1.
    const auto nm = gap_spurious_eigenvalues({0.25, 0.5, 0.25}, K);
    EXPECT_NEAR(nm[0].real(), -K / (K + 4), 1e-12 * K);
    EXPECT_NEAR(std::abs(nm[0].imag()), 2 * std::sqrt(K) / (K + 4), 1e-12 * K);
    // Fully implicit Newmark: λ₂ = 0, λ₃ = −K/(K + 2).
    const auto fi = gap_spurious_eigenvalues({0.5, 1, 0}, K);
    EXPECT_NEAR(fi[0].real(), -K / (K + 2), 1e-12);
    EXPECT_NEAR(std::abs(fi[1]), 0.0, 1e-12);
    // β + γ = 1: λ₃ = (α − 1)K/(1 + αK); backward Euler kills both spurious modes (a double
    // root at 0, which the closed form's square root resolves to about 1e-8).
    for (double a : {0.4, 0.6, 0.8, 1.0, 1.5}) {
      const auto l = gap_spurious_eigenvalues({a, 1, 0}, K);
      EXPECT_NEAR(std::abs(l[0]), std::abs((a - 1) * K / (1 + a * K)), a == 1.0 ? 1e-7 : 1e-12);
    }
  }
}

TEST(GapCouplingModel, StabilityBoundaryIsEqVII22) {
  // Random schemes and K: eq. VII.22 holds exactly when both spurious modes lie inside the
  // unit circle (points within 1e-9 of the boundary are skipped).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1.5), logk(-1, 3);
  int stable = 0, unstable = 0;
  for (int n = 0; n < 20000; ++n) {
    const BodyIntegratorFamily s{u(rng), u(rng), u(rng) - 0.5};
    const double K = std::pow(10.0, logk(rng));
    const auto l = gap_spurious_eigenvalues(s, K);
    const double r = std::max(std::abs(l[0]), std::abs(l[1]));
    if (std::abs(r - 1) < 1e-9) continue;
    EXPECT_EQ(gap_scheme_stable(s, K), r < 1) << s.alpha << " " << s.beta << " " << s.gamma << " K " << K << " |l| " << r;
    (r < 1 ? stable : unstable)++;
  }
  std::printf("[ measured ] %d stable and %d unstable random schemes, all classified as eq. VII.22 says\n", stable, unstable);
  EXPECT_GT(stable, 1000);
  EXPECT_GT(unstable, 1000);
}
