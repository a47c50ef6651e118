#pragma once
// Locates in time a body's arrival on a stop, or its departure from one, inside a step
// (time.locate_impacts). A step that ends with a body newly on its stop, or newly off it, puts
// the event on the time grid: an O(Δt) error in the event's time that costs BDF2 its order
// over everything after it (the TU/e leaflet's whole-cycle order fell from 2.00 to 1.39 at its
// departure from the open stop). Instead the step is taken again at trial sizes τ until an
// event function meets zero at the step's end, g(τ) = 0, with g < 0 before the event:
//
//  - arrival: the step without the body's stops, g = ±(q(τ) − q_stop); the first trial from
//    the body's motion at the step's start (q + q̇τ + q̈τ²/2 = q_stop);
//  - departure: the step with the body held on its stop, g = −R(τ)/R(0), R the stop's reaction
//    (the wall can only push, R ≥ 0, so the body leaves where R crosses zero; R and q̈ are
//    continuous there, and the held step is the true motion up to it); the first trial from
//    the reaction's linear trend over the previous step;
//
// then the secant and the Illinois false position on the bracket [0, Δt]. The located step (the
// bracket's upper end, or a trial within the tolerance of g = 0) is then taken as the trials
// were (without the stops, or held), the body's impact rule applies at an arrival's end, and
// the stepper lands the next step on the original step's end (solver/step_control.hpp).

#include <algorithm>
#include <cmath>

namespace valvefsi::solver {

class StopEventLocator {
 public:
  enum class Event { Arrival, Departure };

  bool searching() const { return body_ >= 0; }
  bool located() const { return located_; }  // the trial returned is the final step
  int body() const { return body_; }
  Event event() const { return event_; }
  double start_time() const { return t0_; }
  void reset() { body_ = -1, located_ = false; }

  // A step [t, t + dt] put body k on its stop q_stop (sign +1 for an upper stop, −1 for a
  // lower), from q, q̇, q̈ at t: the first trial step, or 0 when the impact is at the step's
  // end already (within 1e-3 Δt) and nothing is to be located.
  double start(double t, double dt, int k, double q_stop, double sign, double q, double qdot, double qddot) {
    const double g0 = sign * (q - q_stop);
    if (g0 > -arrival_tolerance(q_stop)) return 0;  // there already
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
    if (tau > (1 - 1e-3) * dt) return 0;
    begin(Event::Arrival, t, dt, k, g0, arrival_tolerance(q_stop));
    q_stop_ = q_stop, sign_ = sign;
    return tau;
  }

  // The unconstrained trial of size tau ended at q: the next trial, or (located()) the step
  // to take.
  double next(double tau, double q) { return advance(tau, sign_ * (q - q_stop_)); }

  // A step [t, t + dt] took body k off its stop, where it was held at t with the reaction
  // r0 > 0 (r_before at t − dt_before, or dt_before = 0 when unknown; r0 NaN when unknown
  // itself: the first trial's reaction is then the scale of g): the first held trial.
  double start_departure(double t, double dt, int k, double r0, double r_before, double dt_before) {
    begin(Event::Departure, t, dt, k, -1.0, kDepartureTolerance);
    r0_ = r0;
    // R(τ) ≈ r0 + (r0 − r_before) τ / dt_before = 0, inside the step; else mid-step.
    double tau = dt_before > 0 && r_before > r0 ? r0 * dt_before / (r_before - r0) : NAN;
    if (!(tau > 0 && tau < dt)) tau = 0.5 * dt;
    return std::clamp(tau, 1e-3 * dt, (1 - 1e-3) * dt);
  }

  // The held trial of size tau ended with the stop's reaction r: the next trial, or
  // (located()) the step to take.
  double next_departure(double tau, double r) {
    if (!(r0_ > 0)) r0_ = std::abs(r) > 0 ? std::abs(r) : 1.0;
    return advance(tau, -r / r0_);
  }

 private:
  static constexpr double kDepartureTolerance = 1e-8;  // of the reaction at the step's start
  static double arrival_tolerance(double q_stop) { return 1e-10 * std::max(1.0, std::abs(q_stop)); }

  void begin(Event e, double t, double dt, int k, double g0, double tol) {
    event_ = e, t0_ = t, dt_ = dt, body_ = k, located_ = false, tol_ = tol;
    lo_ = 0, g_lo_ = g0, hi_ = dt, g_hi_ = NAN, trials_ = 0, side_ = 0;
  }

  double advance(double tau, double g) {
    ++trials_;
    if (g >= 0) {
      if (side_ == 1) g_lo_ /= 2;  // Illinois: the same end twice
      hi_ = tau, g_hi_ = g, side_ = 1;
    } else {
      if (side_ == -1 && std::isfinite(g_hi_)) g_hi_ /= 2;
      lo_ = tau, g_lo_ = g, side_ = -1;
    }
    if (std::abs(g) < tol_) return located_ = true, tau;
    if (hi_ - lo_ < 1e-9 * dt_ || trials_ >= 12) return located_ = true, hi_;
    if (!std::isfinite(g_hi_)) return hi_;  // no trial past the event yet: the whole step
    return lo_ - g_lo_ * (hi_ - lo_) / (g_hi_ - g_lo_);
  }

  Event event_ = Event::Arrival;
  double t0_ = 0, dt_ = 0, q_stop_ = 0, sign_ = 1, r0_ = 1, tol_ = 0;
  double lo_ = 0, g_lo_ = 0, hi_ = 0, g_hi_ = NAN;
  int body_ = -1, trials_ = 0, side_ = 0;
  bool located_ = false;
};

}  // namespace valvefsi::solver
