#pragma once
// The thesis's generic 1D test case for fluid–structure coupling (ch. VII.2, REFERENCE.md
// §2.1): a rigid body of front area A_b in a tube of area A, gap fraction a = A_g/A, the
// inviscid gap flow coupling body acceleration to the inflow acceleration with the
// "coupling stiffness" K = (ρ_f/ρ_s)(1 − a)/a (eq. VII.14).
//
// With the body integrated by the (α, β, γ) family of eq. VII.11 and the fluid by backward
// Euler, one step is A φⁿ⁺¹ = B φⁿ + D (eq. VII.13/15) for φ = [ẋΔt, ẋ_NS Δt, ẍΔt²]:
//
//       | 0  1  −α |        | 1  0  γ     |
//   A = | 1  0  −β |,   B = | 1  0  1 − β |
//       | 0  K   1 |        | 0  K  0     |
//
// (rows: fluid mass balance through the gap, body velocity update, gap momentum). The
// eigenvalues of C = A⁻¹B are λ₁ = 1 (the physical mode) and the two spurious modes of
// eq. VII.17; the scheme is stable for this K when |λ₂,₃| ≤ 1, for every K when
// eq. VII.22 holds.

#include <Eigen/Core>

#include <array>
#include <complex>

namespace valvefsi::physics {

struct BodyIntegratorFamily {
  double alpha = 1, beta = 1, gamma = 0;  // eq. VII.11; backward Euler by default
};

// K of eq. VII.14 from the density ratio ρ_f/ρ_s and the gap fraction a ∈ (0, 1).
double gap_coupling_stiffness(double density_ratio, double gap_fraction);

Eigen::Matrix3d gap_step_matrix_a(const BodyIntegratorFamily& s, double K);
Eigen::Matrix3d gap_step_matrix_b(const BodyIntegratorFamily& s, double K);

// Eigenvalues of A⁻¹B computed numerically, sorted: the one nearest 1 first, then the other
// two by decreasing modulus.
std::array<std::complex<double>, 3> gap_amplification_eigenvalues(const BodyIntegratorFamily& s, double K);

// λ₂,₃ of eq. VII.17 (closed form), larger modulus first.
std::array<std::complex<double>, 2> gap_spurious_eigenvalues(const BodyIntegratorFamily& s, double K);

// Eq. VII.22: stable at this K (Routh–Hurwitz on the bilinear transform, eq. VII.20).
bool gap_scheme_stable(const BodyIntegratorFamily& s, double K);

}  // namespace valvefsi::physics
