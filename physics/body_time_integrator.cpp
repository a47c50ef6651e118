#include "physics/body_time_integrator.hpp"

#include <stdexcept>

namespace valvefsi::physics {

BodyTimeIntegrator BodyTimeIntegrator::newmark(NewmarkFamily f, bool allow_explicit) {
  if (f.alpha == 0 && !allow_explicit)
    throw std::invalid_argument("body integrator: alpha = 0 (explicit) has no implicit form; "
                                "use a partitioned coupling mode for it");
  return BodyTimeIntegrator(Scheme::Newmark, f);
}

void BodyTimeIntegrator::start_step(double dt, const fem::BdfCoefficients& c, const BodyState& now,
                                    const BodyState& before) {
  if (scheme_ == Scheme::Bdf) {
    // q̇ = (a0 q + a1 q^n + a2 q^{n-1}) / Δt
    v1_ = c.a[0] / dt;
    v0_ = (c.a[1] * now.q + c.a[2] * before.q) / dt;
    // q̈ = (a0 q̇ + a1 q̇^n + a2 q̇^{n-1}) / Δt, with q̇ affine in q as above
    a1_ = c.a[0] * v1_ / dt;
    a0_ = (c.a[0] * v0_ + c.a[1] * now.qdot + c.a[2] * before.qdot) / dt;
    // Inverted: q̇ = (Δt q̈ − a1 q̇^n − a2 q̇^{n-1}) / a0, q = (Δt q̇ − a1 q^n − a2 q^{n-1}) / a0.
    wa_ = dt / c.a[0];
    w0_ = -(c.a[1] * now.qdot + c.a[2] * before.qdot) / c.a[0];
    qa_ = dt * wa_ / c.a[0];
    q0_ = (dt * w0_ - c.a[1] * now.q - c.a[2] * before.q) / c.a[0];
    return;
  }
  const auto [alpha, beta, gamma] = family_;
  q0_ = now.q + dt * now.qdot + gamma * dt * dt * now.qddot;
  qa_ = alpha * dt * dt;
  w0_ = now.qdot + (1 - beta) * dt * now.qddot;
  wa_ = beta * dt;
  if (alpha == 0) {  // explicit: no q̈(q)
    a0_ = a1_ = v0_ = v1_ = 0;
    return;
  }
  // q̈^{n+1} from the position formula, then q̇^{n+1} from the velocity formula.
  a1_ = 1.0 / (alpha * dt * dt);
  a0_ = -(now.q + dt * now.qdot + gamma * dt * dt * now.qddot) * a1_;
  v1_ = beta * dt * a1_;
  v0_ = now.qdot + (1 - beta) * dt * now.qddot + beta * dt * a0_;
}

}  // namespace valvefsi::physics
