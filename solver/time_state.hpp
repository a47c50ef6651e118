#pragma once
// The time of a run and of the step being taken, in the spirit of deal.II's DiscreteTime:
// the TimeStepper owns it and hands it, read-only, to the problem, which passes it on to
// every part that needs Δt or the BDF coefficients (fluid, bodies, beam, contact). Nothing
// else keeps its own copy of the step size.

#include "fem/bdf.hpp"

namespace valvefsi::solver {

struct TimeState {
  int step = 0;            // steps accepted so far: the step being taken is step + 1
  double time = 0;         // t^n, where the step starts [s]
  double dt = 0;           // Δt of the step being taken [s]
  double dt_previous = 0;  // Δt of the step before; 0 when there is none (BDF then starts with BDF1)
  fem::BdfOrder order = fem::BdfOrder::Two;
  bool steady = false;     // a steady solve: no time derivative (dt unused)

  double next_time() const { return time + dt; }  // t^{n+1}
  // du/dt(t^{n+1}) ≈ (a0 u^{n+1} + a1 u^n + a2 u^{n-1}) / Δt, computed here only.
  fem::BdfCoefficients bdf() const { return fem::bdf_coefficients(order, dt, dt_previous); }
};

}  // namespace valvefsi::solver
