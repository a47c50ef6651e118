#pragma once
// Locates in time a body's arrival on a stop inside a step (time.locate_impacts). A step
// that ends with a body newly on its stop put the impact on the time grid, an O(Δt) error in
// the impact's time that costs BDF2 its order over everything after it. Instead the step is
// taken again, with that body's stops left out, at trial sizes τ until its unconstrained
// coordinate at the step's end meets the stop, g(τ) = ±(q(τ) − q_stop) = 0: the first trial
// from the body's motion at the step's start (q + q̇τ + q̈τ²/2 = q_stop), then the secant
// and the Illinois false position on the bracket [0, Δt]. The located step (the bracket's
// upper end, or a trial within 1e-10 of the stop) is then taken with the stops, and the
// body's impact rule applies at its end; the stepper lands the next step on the original
// step's end (solver/step_control.hpp).

#include <algorithm>
#include <cmath>

namespace valvefsi::solver {

class ImpactLocator {
 public:
  bool searching() const { return body_ >= 0; }
  bool located() const { return located_; }  // the trial returned is the final, stops-on step
  int body() const { return body_; }
  double start_time() const { return t0_; }
  void reset() { body_ = -1, located_ = false; }

  // A step [t, t + dt] put body k on its stop q_stop (sign +1 for an upper stop, −1 for a
  // lower), from q, q̇, q̈ at t: the first trial step, or 0 when the impact is at the step's
  // end already (within 1e-3 Δt) and nothing is to be located.
  double start(double t, double dt, int k, double q_stop, double sign, double q, double qdot, double qddot) {
    const double g0 = sign * (q - q_stop);
    if (g0 > -tolerance(q_stop)) return 0;  // there already
    t0_ = t, dt_ = dt, q_stop_ = q_stop, sign_ = sign, body_ = k, located_ = false;
    lo_ = 0, g_lo_ = g0, hi_ = dt, g_hi_ = NAN, trials_ = 0, side_ = 0;
    // The first root of g0 + s q̇ τ + s q̈ τ²/2 in (0, dt], else the linear one, else mid-step.
    const double a = 0.5 * sign * qddot, b = sign * qdot;
    double tau = NAN;
    if (std::abs(a) > 1e-300) {
      const double disc = b * b - 4 * a * g0;
      if (disc >= 0) {
        const double r1 = (-b + std::sqrt(disc)) / (2 * a), r2 = (-b - std::sqrt(disc)) / (2 * a);
        for (double r : {std::min(r1, r2), std::max(r1, r2)})
          if (r > 0 && r <= dt) { tau = r; break; }
      }
    }
    if (!(tau > 0) && b > 0) tau = -g0 / b;
    if (!(tau > 0 && tau < dt)) tau = 0.5 * dt;
    if (tau > (1 - 1e-3) * dt) return reset(), 0.0;
    return tau;
  }

  // The unconstrained trial of size tau ended at q: the next trial, or (located()) the step
  // to take with the stops.
  double next(double tau, double q) {
    const double g = sign_ * (q - q_stop_);
    ++trials_;
    if (g >= 0) {
      if (side_ == 1) g_lo_ /= 2;  // Illinois: the same end twice
      hi_ = tau, g_hi_ = g, side_ = 1;
    } else {
      if (side_ == -1 && std::isfinite(g_hi_)) g_hi_ /= 2;
      lo_ = tau, g_lo_ = g, side_ = -1;
    }
    if (std::abs(g) < tolerance(q_stop_)) return located_ = true, tau;
    if (hi_ - lo_ < 1e-9 * dt_ || trials_ >= 12) return located_ = true, hi_;
    if (!std::isfinite(g_hi_)) return hi_;  // no trial past the stop yet: the whole step, unconstrained
    return lo_ - g_lo_ * (hi_ - lo_) / (g_hi_ - g_lo_);
  }

 private:
  static double tolerance(double q_stop) { return 1e-10 * std::max(1.0, std::abs(q_stop)); }
  double t0_ = 0, dt_ = 0, q_stop_ = 0, sign_ = 1;
  double lo_ = 0, g_lo_ = 0, hi_ = 0, g_hi_ = NAN;
  int body_ = -1, trials_ = 0, side_ = 0;
  bool located_ = false;
};

}  // namespace valvefsi::solver
