#include "physics/gap_coupling_model.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <stdexcept>

namespace valvefsi::physics {

double gap_coupling_stiffness(double density_ratio, double gap_fraction) {
  if (!(gap_fraction > 0 && gap_fraction < 1)) throw std::invalid_argument("gap fraction a must lie in (0, 1)");
  return density_ratio * (1 - gap_fraction) / gap_fraction;
}

Eigen::Matrix3d gap_step_matrix_a(const BodyIntegratorFamily& s, double K) {
  Eigen::Matrix3d A;
  A << 0, 1, -s.alpha, 1, 0, -s.beta, 0, K, 1;
  return A;
}

Eigen::Matrix3d gap_step_matrix_b(const BodyIntegratorFamily& s, double K) {
  Eigen::Matrix3d B;
  B << 1, 0, s.gamma, 1, 0, 1 - s.beta, 0, K, 0;
  return B;
}

std::array<std::complex<double>, 3> gap_amplification_eigenvalues(const BodyIntegratorFamily& s, double K) {
  const Eigen::Matrix3d C = gap_step_matrix_a(s, K).partialPivLu().solve(gap_step_matrix_b(s, K));
  const Eigen::Vector3cd ev = Eigen::EigenSolver<Eigen::Matrix3d>(C, false).eigenvalues();
  std::array<std::complex<double>, 3> l = {ev[0], ev[1], ev[2]};
  std::sort(l.begin(), l.end(), [](auto a, auto b) { return std::abs(a - 1.0) < std::abs(b - 1.0); });
  if (std::abs(l[2]) > std::abs(l[1])) std::swap(l[1], l[2]);
  return l;
}

std::array<std::complex<double>, 2> gap_spurious_eigenvalues(const BodyIntegratorFamily& s, double K) {
  const double a = s.alpha, b = s.beta, g = s.gamma;
  const std::complex<double> disc = (a + b + g) * (a + b + g) * K * K - 4 * K * (1 + a * K - b - g);
  const std::complex<double> root = std::sqrt(disc);
  const double den = 2 * (1 + a * K);
  std::array<std::complex<double>, 2> l = {((a - b - g) * K + root) / den, ((a - b - g) * K - root) / den};
  if (std::abs(l[1]) > std::abs(l[0])) std::swap(l[0], l[1]);
  return l;
}

bool gap_scheme_stable(const BodyIntegratorFamily& s, double K) {
  return 1 + K * (1 + 2 * s.alpha - 2 * s.beta - 2 * s.gamma) > 0 && 1 + K * (s.alpha + s.beta + s.gamma - 1) > 0;
}

}  // namespace valvefsi::physics
