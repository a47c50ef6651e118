#pragma once
// The clinical haemodynamic indices of a valve over one cycle (REFERENCE.md §6, thesis ch. III
// and X), from time series any run writes: the flow rate through the valve, the pressure
// drop between two stations, the velocity at an orifice point, and the time the valve closes.
//
//   Δp: mean over forward flow (Q > 0) and maximum over the cycle [mmHg, 1 mmHg = 133.322 Pa];
//   Doppler gradient 4 v² [mmHg, v in m/s]: maximum and forward-flow mean;
//   VTI = ∫ v dt over forward flow [cm]; SV = ∫ Q dt over forward flow [ml];
//   EOA by continuity SV / VTI [cm²]; by Gorlin Q̄_fwd / (51.6 √Δp̄_fwd) with Q̄_fwd = SV / t_fwd
//   [cm², ml/s, mmHg]; performance index EOA / GOA;
//   closing volume: the volume that flows back from the end of forward flow to closure,
//   leakage volume: the backflow from closure to the end of the cycle [ml]; regurgitation
//   V_reg / (V_reg + SV) [%] as the thesis defines it.
// The end of forward flow is where the volume passed, ∫ Q dt from the cycle's start, is
// largest: a flicker of Q about zero (a leaflet settling, a boundary condition switching) does
// not move it, whereas "the last instant with Q > 0" would jump to the flicker and drop the
// backflow before it from the closing volume. Closure is the first closed sample after it.
// A 2D model's flow rate is per metre of depth [m²/s]: `depth` [m] turns it into m³/s (and
// the GOA given per metre of depth, in m, into an area).
// Time integrals use the trapezoidal rule on the samples, with forward-flow intervals cut at
// the zero crossings of Q (linear interpolation).

#include <vector>

namespace valvefsi::physics {

struct ValveSeries {
  std::vector<double> time;          // [s], increasing, one cycle
  std::vector<double> flow;          // Q through the valve [m³/s, or m²/s in 2D (× depth)]
  std::vector<double> pressure_drop; // upstream − downstream [Pa]
  std::vector<double> orifice_velocity;  // [m/s], for VTI and the Doppler gradient
  std::vector<bool> closed;          // per sample: the valve is shut (empty: never)
  double depth = 1.0;                // m (2D: the model's depth; 3D: 1)
  double geometric_orifice_area = 0; // GOA [m², or m in 2D (× depth)]; 0: no PI
};

struct HaemodynamicIndices {
  double dp_mean_forward_mmHg = 0, dp_max_mmHg = 0;
  double doppler_max_mmHg = 0, doppler_mean_forward_mmHg = 0;
  double vti_cm = 0, stroke_volume_ml = 0, forward_time_s = 0;
  double eoa_continuity_cm2 = 0, eoa_gorlin_cm2 = 0, performance_index = 0;
  double closing_volume_ml = 0, leakage_volume_ml = 0, regurgitation_percent = 0;
  double end_forward_s = 0;          // the end of forward flow [s]
  double closure_s = -1;             // closure [s]; −1: not closed after the forward flow
};

// Throws std::invalid_argument for series of different lengths (a non-empty `closed`
// included), fewer than 2 samples, or no forward flow.
HaemodynamicIndices haemodynamic_indices(const ValveSeries& s);

}  // namespace valvefsi::physics
