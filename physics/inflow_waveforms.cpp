#include "physics/inflow_waveforms.hpp"

#include <cmath>

namespace valvefsi::physics {

double aortic_pulse(const PulseWaveform& w, double t) {
  double tau = std::fmod(w.start_time + t, w.period) / w.period;
  if (tau < 0) tau += 1;
  return tau < 0.37 ? w.mean + w.amplitude * std::sin(2 * M_PI * tau / 0.74)
                    : w.mean + 0.5 * w.amplitude * std::sin(2 * M_PI * (tau + 0.26) / 1.26);
}

double systolic_pulse(const PulseWaveform& w, double t) {
  double tau = std::fmod(t, w.period);
  if (tau < 0) tau += w.period;
  if (tau < w.systole_duration) return std::sin(M_PI * tau / w.systole_duration);
  tau -= w.systole_duration;
  if (tau < w.backflow_duration) return -w.backflow_fraction * std::sin(M_PI * tau / w.backflow_duration);
  return 0.0;
}

double mitral_pulse(const PulseWaveform& w, double t) {
  double tau = std::fmod(t, w.period);
  if (tau < 0) tau += w.period;
  if (tau < w.e_duration) return std::sin(M_PI * tau / w.e_duration);
  if (tau >= w.a_start && tau < w.a_start + w.a_duration) return w.a_fraction * std::sin(M_PI * (tau - w.a_start) / w.a_duration);
  const double after = tau - w.a_start - w.a_duration;  // the closing backflow, if any
  if (after >= 0 && after < w.backflow_duration) return -w.backflow_fraction * std::sin(M_PI * after / w.backflow_duration);
  return 0.0;
}

}  // namespace valvefsi::physics
