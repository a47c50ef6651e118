#pragma once
// Time discretisation of a rigid body's generalized coordinate q (a hinge angle [rad] or a
// slide position [m]): given q^{n+1}, the formulas give q̇^{n+1} and q̈^{n+1}, affine in
// q^{n+1}, so a monolithic Newton iteration has the exact derivatives dq̇/dq, dq̈/dq.
//
// Schemes:
//  - BDF1 (backward Euler) and BDF2, consistent with the fluid's formulas:
//      q̇^{n+1} = (a0 q^{n+1} + a1 q^n + a2 q^{n-1}) / Δt,
//      q̈^{n+1} = (a0 q̇^{n+1} + a1 q̇^n + a2 q̇^{n-1}) / Δt.
//  - The thesis's family (eq. VII.11, REFERENCE.md §2), α ≠ 0:
//      q̇^{n+1} = q̇^n + (1−β) Δt q̈^n + β Δt q̈^{n+1}
//      q^{n+1} = q^n + Δt q̇^n + γ Δt² q̈^n + α Δt² q̈^{n+1}
//    Backward Euler is α = β = 1, γ = 0 (and equals BDF1); Newmark is γ = 1/2 − α.

#include "fem/bdf.hpp"

#include <string>

namespace valvefsi::physics {

struct BodyState {
  double q = 0, qdot = 0, qddot = 0;
};

struct NewmarkFamily {
  double alpha = 1, beta = 1, gamma = 0;
  static NewmarkFamily backward_euler() { return {1, 1, 0}; }
  static NewmarkFamily trapezoidal() { return {0.25, 0.5, 0.25}; }      // Newmark 2nd order
  static NewmarkFamily fully_implicit() { return {0.5, 1, 0}; }         // Newmark α = 1/2, β = 1
};

class BodyTimeIntegrator {
 public:
  enum class Scheme { Bdf, Newmark };

  // BDF, with the step's coefficients (solver::TimeState::bdf(): BDF1, or BDF2 from the second
  // step on), the same formula as the fluid's.
  static BodyTimeIntegrator bdf() { return BodyTimeIntegrator(Scheme::Bdf, {}); }
  // Throws std::invalid_argument for α = 0 (the explicit family has no q̈(q) formula:
  // it is a partitioned scheme, not an implicit one) unless `allow_explicit`: a partitioned
  // coupling drives the body by q̈ (the *_from_acceleration formulas), which exist for α = 0.
  static BodyTimeIntegrator newmark(NewmarkFamily f, bool allow_explicit = false);

  // Prepares a step of size dt from the levels n (now) and n−1 (before; ignored by BDF1 and
  // by the Newmark family), with the step's BDF coefficients (ignored by the Newmark family).
  void start_step(double dt, const fem::BdfCoefficients& bdf, const BodyState& now, const BodyState& before);

  double velocity(double q) const { return v0_ + v1_ * q; }      // q̇^{n+1}
  double acceleration(double q) const { return a0_ + a1_ * q; }  // q̈^{n+1}
  // The same formulas driven by q̈^{n+1} (a partitioned coupling's unknown); valid for every
  // scheme, including the explicit α = 0, where q^{n+1} does not depend on q̈^{n+1}.
  double position_from_acceleration(double qddot) const { return q0_ + qa_ * qddot; }
  double velocity_from_acceleration(double qddot) const { return w0_ + wa_ * qddot; }
  BodyState state_from_acceleration(double qddot) const {
    return {position_from_acceleration(qddot), velocity_from_acceleration(qddot), qddot};
  }
  // dq^{n+1}/dq̈^{n+1} (> 0; 0 for the explicit scheme).
  double dposition_dacceleration() const { return qa_; }
  // q(q̈) can be inverted: the monolithic formulas q̇(q), q̈(q) exist.
  bool implicit() const { return qa_ != 0; }
  double dvelocity_dq() const { return v1_; }
  double dacceleration_dq() const { return a1_; }
  BodyState state(double q) const { return {q, velocity(q), acceleration(q)}; }

 private:
  BodyTimeIntegrator(Scheme s, NewmarkFamily f) : scheme_(s), family_(f) {}
  Scheme scheme_;
  NewmarkFamily family_;
  double v0_ = 0, v1_ = 0, a0_ = 0, a1_ = 0;  // q̇ = v0 + v1 q, q̈ = a0 + a1 q
  double q0_ = 0, qa_ = 0, w0_ = 0, wa_ = 0;  // q = q0 + qa q̈, q̇ = w0 + wa q̈
};

}  // namespace valvefsi::physics
