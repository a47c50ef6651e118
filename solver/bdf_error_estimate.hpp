#pragma once
// The local error of a variable-step BDF step, by Milne's device (Gresho & Sani; Kay, Gresho,
// Griffiths & Silvester 2010): the step's solution y is compared with an explicit predictor P
// of the same order, the polynomial through the last levels extrapolated to t^{n+1}; both err
// by a multiple of the same derivative, so y − P measures the local error:
//
//   BDF2, P quadratic through t^n, t^{n-1}, t^{n-2} (steps h = Δt_n, h1, h2; H = h + h1):
//     y − x(t^{n+1}) ≈ C x''',  C = (a1 h³ + a2 H³) / (6 a0)        (2h³/9 for equal steps)
//     x(t^{n+1}) − P ≈ D x''',  D = h H (H + h2) / 6                    (h³ for equal steps)
//     so  LTE ≈ C / (C + D) · (y − P)                                    (2/11 for equal steps)
//   backward Euler, P linear through t^n, t^{n-1}:
//     y − x ≈ h² x''/2,  x − P ≈ h H x''/2,  so  LTE ≈ h / (h + H) · (y − P)   (1/3)
//
// (C from the BDF residual of the exact solution, τ = (a1 (−h³) + a2 (−H³)) x''' / (6h), and
// y − x = −h τ / a0; D from the interpolation remainder x''' ∏(t^{n+1} − t_i) / 3!.) The test
// tracks the true local error of steps of ratio 0.5 … 2 on an ODE to a few per cent.

#include "fem/bdf.hpp"

#include <array>

namespace valvefsi::solver {

struct BdfErrorEstimate {
  std::array<double, 3> predictor{1, 0, 0};  // P = w0 x^n + w1 x^{n-1} + w2 x^{n-2}
  double factor = 0;                         // LTE ≈ factor (y − P)
  int order = 0;                             // of the step's method (0: no estimate)
};

// For a step of order 1 or 2 of size h after steps h1 (t^n − t^{n-1}) and h2 (t^{n-1} − t^{n-2});
// a level that is not there has a step 0. No estimate (order 0) without the levels it needs.
inline BdfErrorEstimate bdf_error_estimate(int order, double h, double h1, double h2) {
  BdfErrorEstimate e;
  const double H = h + h1;
  if (order == 1 && h1 > 0) {
    e.predictor = {H / h1, -h / h1, 0};
    e.factor = h / (h + H), e.order = 1;
  } else if (order == 2 && h1 > 0 && h2 > 0) {
    const double H2 = H + h2;  // t^{n+1} − t^{n-2}
    e.predictor = {H * H2 / (h1 * (h1 + h2)), -h * H2 / (h1 * h2), h * H / ((h1 + h2) * h2)};
    const auto a = fem::bdf_coefficients(fem::BdfOrder::Two, h, h1).a;
    const double C = (a[1] * h * h * h + a[2] * H * H * H) / (6 * a[0]), D = h * H * H2 / 6;
    e.factor = C / (C + D), e.order = 2;
  }
  return e;
}

}  // namespace valvefsi::solver
