#include "apps/study/grid_convergence.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace valvefsi::app {

GridConvergence grid_convergence(std::vector<double> h, std::vector<double> f) {
  if (h.size() != f.size() || h.size() < 3)
    throw std::invalid_argument("grid convergence needs at least three levels with one value each");
  std::vector<std::size_t> idx(h.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&h](std::size_t a, std::size_t b) { return h[a] < h[b]; });
  GridConvergence g;
  for (int k = 0; k < 3; ++k) g.h[k] = h[idx[k]], g.f[k] = f[idx[k]];
  if (!(g.h[0] > 0) || !(g.h[1] > g.h[0]) || !(g.h[2] > g.h[1]))
    throw std::invalid_argument("grid convergence needs three distinct positive level sizes");
  g.r21 = g.h[1] / g.h[0], g.r32 = g.h[2] / g.h[1];
  const double e21 = g.f[1] - g.f[0], e32 = g.f[2] - g.f[1];
  g.change_finest = std::abs(e21);
  if (e21 == 0 && e32 == 0) {
    g.behaviour = "converged";
    g.order = NAN, g.extrapolated = g.f[0], g.gci_fine = 0;
    return g;
  }
  if (e21 == 0) {  // the two finest agree exactly: nothing to extrapolate
    g.behaviour = "converged";
    g.order = NAN, g.extrapolated = g.f[0], g.gci_fine = 0;
    return g;
  }
  const double s = (e32 / e21) >= 0 ? 1.0 : -1.0;
  g.behaviour = s > 0 ? "monotone" : "oscillatory";
  // Celik's fixed point for unequal ratios: p = |ln|e32/e21| + q(p)| / ln r21,
  // q(p) = ln((r21^p − s)/(r32^p − s)).
  double p = std::abs(std::log(std::abs(e32 / e21))) / std::log(g.r21);
  for (int it = 0; it < 200; ++it) {
    const double a = std::pow(g.r21, p) - s, b = std::pow(g.r32, p) - s;
    const double q = (a > 0 && b > 0) ? std::log(a / b) : 0.0;
    const double next = std::abs(std::log(std::abs(e32 / e21)) + q) / std::log(g.r21);
    if (std::abs(next - p) < 1e-14 * std::max(1.0, p)) {
      p = next;
      break;
    }
    p = next;
  }
  g.order = p;
  const double rp = std::pow(g.r21, p);
  if (!(p > 1e-8) || !std::isfinite(rp)) {  // no convergence to extrapolate (e.g. equal changes)
    g.extrapolated = NAN, g.gci_fine = NAN;
    return g;
  }
  g.extrapolated = (rp * g.f[0] - g.f[1]) / (rp - 1);
  g.gci_fine = g.f[0] != 0 ? 1.25 * std::abs(e21 / g.f[0]) / (rp - 1) : NAN;
  return g;
}

}  // namespace valvefsi::app
