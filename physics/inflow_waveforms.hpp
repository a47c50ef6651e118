#pragma once
// The physiological inflow waveforms of the valve cases, as time factors f(t) (or a velocity
// [m/s] for the aortic pulse), periodic in `period` [s].
//  - aortic pulse, the thesis's eq. VIII.12 (REFERENCE.md §3): systole (37 % of the period) a
//    sine arc, then a slower, half-amplitude arc through the backflow minimum; continuous at
//    τ = 0.37 and τ = 1; u = mean + amplitude · (arc), time shifted by start_time;
//  - systolic pulse: a sine arc of systole_duration, then a closing backflow of
//    backflow_fraction over backflow_duration, then rest;
//  - mitral pulse: the E wave (a sine arc of e_duration), the A wave (a_fraction of it, from
//    a_start over a_duration), then the closing backflow as above.

namespace valvefsi::physics {

struct PulseWaveform {
  double period = 1;                              // [s]
  double start_time = 0;                          // aortic: t = 0 is start_time in the pulse [s]
  double mean = 0, amplitude = 0;                 // aortic [m/s]
  double systole_duration = 0;                    // systolic [s]
  double backflow_duration = 0, backflow_fraction = 0;  // systolic, mitral
  double e_duration = 0, a_start = 0, a_duration = 0, a_fraction = 0;  // mitral
};

double aortic_pulse(const PulseWaveform& w, double t);    // u(t) [m/s]
double systolic_pulse(const PulseWaveform& w, double t);  // f(t)
double mitral_pulse(const PulseWaveform& w, double t);    // f(t)

// The waveforms' kinks: the first time after t at which the derivative jumps (the joints of
// the arcs: τ = 0 and 0.37 of the aortic pulse; the starts and ends of the systolic and
// mitral arcs). A BDF2 step across one differences the velocity over the kink, an error that
// depends on where the kink falls in the step (solver/time_stepper.hpp can land on them).
double aortic_pulse_next_kink(const PulseWaveform& w, double t);
double systolic_pulse_next_kink(const PulseWaveform& w, double t);
double mitral_pulse_next_kink(const PulseWaveform& w, double t);

}  // namespace valvefsi::physics
