#pragma once
// The thesis's partitioned coupling of one rigid body to a fluid solver (ch. VII.2.5,
// VII.3.2, eq. VII.40–41): the interface equation of a time step is the scalar
//
//     r(q̈) = F(q̈) − m q̈ = 0,
//
// where q̈ is the body's acceleration at n+1, F(q̈) the fluid's generalized force after a
// fluid solve on the position q(q̈) given by the body's time integrator, and m the body's
// inertia. Each evaluation of F is a full fluid solve; nothing here knows about fluids.
//
// Modes:
//  - Explicit: one fluid solve at the predictor q̈ⁿ, then q̈ⁿ⁺¹ = F/m (no subiterations;
//    with the α = β = γ = 0 integrator the position does not depend on q̈ⁿ⁺¹, Table VII.1).
//  - Relaxed: q̈ₖ₊₁ = q̈ₖ + ω (Fₖ/m − q̈ₖ) (eq. VII.27; ω = 1 is the thesis's "explicit
//    coupling in the subiterations"). For F affine with slope D = dF/dq̈ < 0 (added mass),
//    the error is multiplied by 1 − ω (1 − D/m) per subiteration: converges iff
//    ω < 2 / (1 − D/m), the thesis's 2/(1 + αK).
//  - Derivative: q̈₀ = q̈ⁿ, q̈₁ = q̈ⁿ + δ, D = (F₁ − F₀)/δ (two fluid solves), then
//    q̈ₖ₊₁ = (Fₖ − D q̈ₖ)/(m − D) (eq. VII.41) with D kept for the step: a secant-Newton
//    iteration, exact in one update for affine F.
// Convergence (the thesis's test): |rₖ| ≤ relative_drop |r₀| (a 3-decade drop by default)
// or |rₖ| ≤ absolute_tolerance.
//
// Stops: q̈ is kept in [lower, upper] (the accelerations whose positions reach the stops). A
// subiterate clamped to a bound whose residual pushes further out (r ≥ 0 at upper, r ≤ 0 at
// lower) is converged: the body rests on the stop and −r is the stop's force (complementarity).

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace valvefsi::physics {

enum class CouplingMode { Monolithic, Explicit, Relaxed, Derivative };

struct PartitionedCouplingSettings {
  CouplingMode mode = CouplingMode::Derivative;
  double omega = 0.025;        // Relaxed: relaxation factor
  double delta = 0.1;          // Derivative: acceleration perturbation [q̈ units], thesis 0.1 rad/s²
  double relative_drop = 1e-3; // convergence: |r_k| ≤ relative_drop |r_0|
  double absolute_tolerance = 0;  // or |r_k| ≤ this [force units]
  int max_subiterations = 30;  // fluid solves per step, at most
};

struct CouplingIterate {
  double qddot = 0;    // the acceleration this fluid solve was made for
  double force = 0;    // F(q̈)
  double residual = 0; // F − m q̈
};

struct CouplingReport {
  bool converged = false;
  bool on_lower = false, on_upper = false;  // converged resting on a stop
  double qddot = 0;                         // the accepted acceleration
  double stop_force = 0;                    // −r when on a stop, else 0
  double derivative = std::numeric_limits<double>::quiet_NaN();  // D = dF/dq̈ (Derivative mode)
  std::vector<CouplingIterate> history;     // one entry per fluid solve
  std::string reason;                       // why it failed
};

// `force(q̈)` solves the fluid for the body at the position of q̈ and returns F; it throws
// std::runtime_error if the fluid solve fails (the report then says so, with the history so
// far). `predictor` is q̈ⁿ. [lower, upper]: the admissible accelerations (±inf: no stop).
CouplingReport solve_partitioned(const PartitionedCouplingSettings& s, double mass, double predictor,
                                 const std::function<double(double qddot)>& force,
                                 double lower = -std::numeric_limits<double>::infinity(),
                                 double upper = std::numeric_limits<double>::infinity());

}  // namespace valvefsi::physics
