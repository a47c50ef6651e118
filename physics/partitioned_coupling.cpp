#include "physics/partitioned_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace valvefsi::physics {

CouplingReport solve_partitioned(const PartitionedCouplingSettings& s, double mass, double predictor,
                                 const std::function<double(double)>& force, double lower, double upper) {
  if (s.mode == CouplingMode::Monolithic) throw std::invalid_argument("solve_partitioned: mode is monolithic");
  if (!(mass > 0)) throw std::invalid_argument("solve_partitioned: the body's inertia must be > 0");
  CouplingReport rep;
  auto evaluate = [&](double qdd) {
    const double f = force(qdd);
    rep.history.push_back({qdd, f, f - mass * qdd});
    return rep.history.back();
  };
  // Converged on a stop: the clamped iterate's residual pushes further into the stop.
  auto rests_on_stop = [&](const CouplingIterate& it) {
    if (it.qddot >= upper && it.residual >= 0) return rep.on_upper = true;
    if (it.qddot <= lower && it.residual <= 0) return rep.on_lower = true;
    return false;
  };
  auto accept = [&](const CouplingIterate& it) {
    rep.converged = true;
    rep.qddot = it.qddot;
    if (rep.on_lower || rep.on_upper) rep.stop_force = -it.residual;
    return rep;
  };
  try {
    double qdd = std::clamp(predictor, lower, upper);
    CouplingIterate it = evaluate(qdd);
    if (s.mode == CouplingMode::Explicit) {
      // Staggered: the fluid's force decides the acceleration, without a second solve.
      const double a = it.force / mass;
      rep.on_upper = a > upper, rep.on_lower = a < lower;
      rep.converged = true;
      rep.qddot = std::clamp(a, lower, upper);
      if (rep.on_lower || rep.on_upper) rep.stop_force = -(it.force - mass * rep.qddot);
      return rep;
    }
    const double r0 = std::abs(it.residual);
    auto converged = [&](const CouplingIterate& c, bool allow_drop) {
      return std::abs(c.residual) <= s.absolute_tolerance || (allow_drop && std::abs(c.residual) <= s.relative_drop * r0) ||
             rests_on_stop(c);
    };
    if (converged(it, false)) return accept(it);
    double D = 0;
    if (s.mode == CouplingMode::Derivative) {
      // The perturbed solve goes inwards if the outward one would cross a stop.
      const double step = qdd + s.delta <= upper ? s.delta : -s.delta;
      const CouplingIterate second = evaluate(qdd + step);
      D = (second.force - it.force) / step;
      rep.derivative = D;
      it = second;
      if (converged(it, true)) return accept(it);
      if (!(mass - D != 0) || !std::isfinite(D)) {
        rep.reason = "dF/dq̈ is not usable (m − D = 0)";
        return rep;
      }
    }
    while (int(rep.history.size()) < s.max_subiterations) {
      const double next = s.mode == CouplingMode::Relaxed ? it.qddot + s.omega * (it.force / mass - it.qddot)
                                                          : (it.force - D * it.qddot) / (mass - D);
      if (!std::isfinite(next)) {
        rep.reason = "the subiteration produced a non-finite acceleration";
        return rep;
      }
      it = evaluate(std::clamp(next, lower, upper));
      if (converged(it, true)) return accept(it);
    }
    char msg[160];
    std::snprintf(msg, sizeof msg, "no convergence in %d fluid solves (|r| %.3g, first %.3g)", s.max_subiterations,
                  std::abs(it.residual), r0);
    rep.reason = msg;
  } catch (const std::runtime_error& e) {
    rep.reason = std::string("fluid solve failed: ") + e.what();
  }
  return rep;
}

}  // namespace valvefsi::physics
