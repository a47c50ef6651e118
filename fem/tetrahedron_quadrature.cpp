#include "fem/tetrahedron_quadrature.hpp"

#include <array>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

namespace valvefsi::fem {
namespace {

// Gauss–Legendre nodes and weights on [0, 1], n points: Newton on P_n from Chebyshev guesses.
std::vector<std::array<double, 2>> gauss_legendre01(int n) {
  std::vector<std::array<double, 2>> r(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1, p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);  // P_n' from P_n = p1, P_{n-1} = p0
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    // On [−1, 1] the weight is 2 / ((1 − x²) P_n'²); on [0, 1] half of it.
    r[static_cast<std::size_t>(i)] = {0.5 * (1 - x), 1.0 / ((1 - x * x) * dp * dp)};
  }
  return r;
}

std::vector<TetQuadraturePoint> conical_product(int degree) {
  // In u the integrand has degree ≤ degree + 2 (the Jacobian (1 − u)²), in v ≤ degree + 1.
  const int n = (degree + 3 + 1) / 2;
  const auto g = gauss_legendre01(n);
  std::vector<TetQuadraturePoint> pts;
  pts.reserve(static_cast<std::size_t>(n * n * n));
  for (const auto& [u, wu] : g)
    for (const auto& [v, wv] : g)
      for (const auto& [w, ww] : g)
        pts.push_back({Eigen::Vector3d(u, (1 - u) * v, (1 - u) * (1 - v) * w),
                       wu * wv * ww * (1 - u) * (1 - u) * (1 - v)});
  return pts;
}

}  // namespace

const std::vector<TetQuadraturePoint>& tetrahedron_rule(int degree) {
  constexpr int kMax = 15;
  if (degree < 1 || degree > kMax)
    throw std::invalid_argument("tetrahedron_rule: degree " + std::to_string(degree) + " not in 1.." +
                                std::to_string(kMax));
  static std::array<std::vector<TetQuadraturePoint>, kMax + 1> rules;
  static std::once_flag once;
  std::call_once(once, [] {
    for (int d = 1; d <= kMax; ++d) rules[static_cast<std::size_t>(d)] = conical_product(d);
  });
  return rules[static_cast<std::size_t>(degree)];
}

}  // namespace valvefsi::fem
