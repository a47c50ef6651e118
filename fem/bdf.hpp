#pragma once
// Backward differentiation formulas with variable step:
//   du/dt(t_{n+1}) ≈ (a0 u^{n+1} + a1 u^n + a2 u^{n-1}) / dt_n.
// BDF2 with ω = dt_n / dt_{n-1}: a0 = (1+2ω)/(1+ω), a1 = -(1+ω), a2 = ω²/(1+ω).

#include <array>

namespace valvefsi::fem {

enum class BdfOrder { One = 1, Two = 2 };

struct BdfCoefficients {
  std::array<double, 3> a{1.0, -1.0, 0.0};
  int order = 1;
};

inline BdfCoefficients bdf_coefficients(BdfOrder order, double dt, double dt_previous) {
  BdfCoefficients c;
  if (order == BdfOrder::One || dt_previous <= 0) return c;  // BDF2 starts with one BE step
  const double w = dt / dt_previous;
  c.a = {(1 + 2 * w) / (1 + w), -(1 + w), w * w / (1 + w)};
  c.order = 2;
  return c;
}

}  // namespace valvefsi::fem
