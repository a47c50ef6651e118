#include "physics/inflow_waveforms.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

namespace {
// The first time after t that is `offset` plus one of the `phases` [s] plus a whole number of
// periods. (Above t by more than 1e-12 periods: a step ending on a kink does not find it again.)
double next_of(const std::vector<double>& phases, double period, double offset, double t) {
  if (!(period > 0) || !std::isfinite(t)) return INFINITY;  // the readers require a period; a guard against a loop
  const double tol = 1e-12 * period;
  double best = INFINITY;
  for (double phase : phases) {
    const double base = offset + phase;
    double k = std::floor((t - base) / period);
    double when = base + k * period;
    while (when <= t + tol) when = base + (++k) * period;
    best = std::min(best, when);
  }
  return best;
}
}  // namespace

double aortic_pulse_next_kink(const PulseWaveform& w, double t) {
  return next_of({0.0, 0.37 * w.period}, w.period, -w.start_time, t);
}

double systolic_pulse_next_kink(const PulseWaveform& w, double t) {
  std::vector<double> at{0.0, w.systole_duration};
  if (w.backflow_fraction != 0 && w.backflow_duration > 0) at.push_back(w.systole_duration + w.backflow_duration);
  return next_of(at, w.period, 0.0, t);
}

double mitral_pulse_next_kink(const PulseWaveform& w, double t) {
  std::vector<double> at{0.0, w.e_duration};
  const bool a_wave = w.a_fraction != 0 && w.a_duration > 0;
  const bool backflow = w.backflow_fraction != 0 && w.backflow_duration > 0;
  if (a_wave) at.push_back(w.a_start);
  if (a_wave || backflow) at.push_back(w.a_start + w.a_duration);
  if (backflow) at.push_back(w.a_start + w.a_duration + w.backflow_duration);
  return next_of(at, w.period, 0.0, t);
}

}  // namespace valvefsi::physics
