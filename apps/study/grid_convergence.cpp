#include "apps/study/grid_convergence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace valvefsi::app {

namespace {

// Celik's fixed point for unequal ratios: p = |ln|e32/e21| + q(p)| / ln r21,
// q(p) = ln((r21^p − s)/(r32^p − s)).
double observed_order(double r21, double r32, double e21, double e32, double s) {
  double p = std::abs(std::log(std::abs(e32 / e21))) / std::log(r21);
  for (int it = 0; it < 200; ++it) {
    const double a = std::pow(r21, p) - s, b = std::pow(r32, p) - s;
    const double q = (a > 0 && b > 0) ? std::log(a / b) : 0.0;
    const double next = std::abs(std::log(std::abs(e32 / e21)) + q) / std::log(r21);
    if (std::abs(next - p) < 1e-14 * std::max(1.0, p)) return next;
    p = next;
  }
  return p;
}

// The verdict on the asymptotic range; outside it, no extrapolation and no band.
void judge(GridConvergence& g, double formal_order) {
  char why[96];
  if (g.behaviour == "converged") {
    g.asymptotic = true, g.verdict = "converged (f1 = f2)";
  } else if (g.behaviour == "oscillatory") {
    g.verdict = "not asymptotic: oscillatory";
  } else if (!(g.order > 1e-8) || !std::isfinite(g.extrapolated)) {
    g.verdict = "not asymptotic: no convergence";
  } else if (formal_order > 0 && std::abs(g.order / formal_order - 1) > 0.25) {
    std::snprintf(why, sizeof why, "not asymptotic: p = %.2f against formal %.3g", g.order, formal_order);
    g.verdict = why;
  } else {
    g.asymptotic = true;
    g.verdict = formal_order > 0 ? "asymptotic" : "monotone (no formal order to compare)";
  }
  if (!g.asymptotic) g.extrapolated = NAN, g.gci_fine = NAN;
}

}  // namespace

GridConvergence grid_convergence(std::vector<double> h, std::vector<double> f, double formal_order) {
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
  if (e21 == 0) {  // the two finest agree exactly: nothing to extrapolate
    g.behaviour = "converged";
    g.order = NAN, g.extrapolated = g.f[0], g.gci_fine = 0;
    judge(g, formal_order);
    return g;
  }
  const double s = (e32 / e21) >= 0 ? 1.0 : -1.0;
  g.behaviour = s > 0 ? "monotone" : "oscillatory";
  g.order = observed_order(g.r21, g.r32, e21, e32, s);
  const double p = g.order, rp = std::pow(g.r21, p);
  if (!(p > 1e-8) || !std::isfinite(rp)) {  // no convergence to extrapolate (e.g. equal changes)
    g.extrapolated = NAN, g.gci_fine = NAN;
  } else {
    g.extrapolated = (rp * g.f[0] - g.f[1]) / (rp - 1);
    g.gci_fine = g.f[0] != 0 ? g.safety_factor * std::abs(e21 / g.f[0]) / (rp - 1) : NAN;
  }
  judge(g, formal_order);
  return g;
}

}  // namespace valvefsi::app
