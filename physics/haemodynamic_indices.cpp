#include "physics/haemodynamic_indices.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace valvefsi::physics {
namespace {
constexpr double kMmHg = 133.322;  // Pa

// ∫ f dt over the parts of [a, b] where the weight w > 0 (w = Q: forward flow), trapezoidal,
// with each interval cut at w's zero crossing.
double integral(const std::vector<double>& t, const std::vector<double>& f, const std::vector<double>& w,
                bool forward_only, double a, double b) {
  double sum = 0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    double t0 = std::max(t[k], a), t1 = std::min(t[k + 1], b);
    if (t1 <= t0) continue;
    auto lerp = [&](const std::vector<double>& v, double tt) {
      const double s = (tt - t[k]) / (t[k + 1] - t[k]);
      return (1 - s) * v[k] + s * v[k + 1];
    };
    if (forward_only) {
      double w0 = lerp(w, t0), w1 = lerp(w, t1);
      if (w0 <= 0 && w1 <= 0) continue;
      if (w0 < 0 || w1 < 0) {  // cut at the crossing
        const double tc = t0 + (t1 - t0) * w0 / (w0 - w1);
        (w0 < 0 ? t0 : t1) = tc;
      }
    }
    sum += 0.5 * (lerp(f, t0) + lerp(f, t1)) * (t1 - t0);
  }
  return sum;
}
}  // namespace

HaemodynamicIndices haemodynamic_indices(const ValveSeries& s) {
  const std::size_t n = s.time.size();
  if (n < 2 || s.flow.size() != n || s.pressure_drop.size() != n || s.orifice_velocity.size() != n ||
      (!s.closed.empty() && s.closed.size() != n))
    throw std::invalid_argument("haemodynamic_indices: time, flow, pressure_drop, orifice_velocity (and closed) need "
                                "the same number (>= 2) of samples");
  const auto& t = s.time;
  const double a = t.front(), b = t.back();
  const std::vector<double> one(n, 1.0);
  HaemodynamicIndices r;
  r.forward_time_s = integral(t, one, s.flow, true, a, b);
  if (!(r.forward_time_s > 0)) throw std::invalid_argument("haemodynamic_indices: no forward flow in the series");
  const double sv = s.depth * integral(t, s.flow, s.flow, true, a, b);  // m³
  r.stroke_volume_ml = sv * 1e6;
  r.vti_cm = 100 * integral(t, s.orifice_velocity, s.flow, true, a, b);
  r.dp_mean_forward_mmHg = integral(t, s.pressure_drop, s.flow, true, a, b) / r.forward_time_s / kMmHg;
  r.dp_max_mmHg = *std::max_element(s.pressure_drop.begin(), s.pressure_drop.end()) / kMmHg;
  std::vector<double> doppler(n);
  for (std::size_t k = 0; k < n; ++k) doppler[k] = 4 * s.orifice_velocity[k] * s.orifice_velocity[k];
  r.doppler_max_mmHg = *std::max_element(doppler.begin(), doppler.end());
  r.doppler_mean_forward_mmHg = integral(t, doppler, s.flow, true, a, b) / r.forward_time_s;
  r.eoa_continuity_cm2 = r.vti_cm > 0 ? r.stroke_volume_ml / r.vti_cm : 0;  // ml / cm = cm²
  const double q_mean_ml_s = r.stroke_volume_ml / r.forward_time_s;
  r.eoa_gorlin_cm2 = r.dp_mean_forward_mmHg > 0 ? q_mean_ml_s / (51.6 * std::sqrt(r.dp_mean_forward_mmHg)) : 0;
  if (s.geometric_orifice_area > 0)
    r.performance_index = r.eoa_continuity_cm2 / (s.geometric_orifice_area * s.depth * 1e4);
  // The end of forward flow: the largest volume passed, at a sample or at a zero crossing
  // of Q inside an interval (where Q turns from forward to back).
  double volume = 0, best = 0, t_end_forward = a;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double q0 = s.flow[k], q1 = s.flow[k + 1], dt = t[k + 1] - t[k];
    if (q0 > 0 && q1 < 0) {
      const double tc = dt * q0 / (q0 - q1);
      if (volume + 0.5 * q0 * tc > best) best = volume + 0.5 * q0 * tc, t_end_forward = t[k] + tc;
    }
    volume += 0.5 * (q0 + q1) * dt;
    if (volume > best) best = volume, t_end_forward = t[k + 1];
  }
  double t_close = -1;
  for (std::size_t k = 0; k < s.closed.size() && t_close < 0; ++k)
    if (s.closed[k] && t[k] >= t_end_forward) t_close = t[k];
  r.end_forward_s = t_end_forward, r.closure_s = t_close;
  if (t_close < 0) t_close = b;
  std::vector<double> back(n);
  for (std::size_t k = 0; k < n; ++k) back[k] = -s.flow[k];
  r.closing_volume_ml = 1e6 * s.depth * integral(t, back, one, false, t_end_forward, t_close);
  r.leakage_volume_ml = 1e6 * s.depth * integral(t, back, back, true, t_close, b);
  const double reg = r.closing_volume_ml + r.leakage_volume_ml;
  r.regurgitation_percent = 100 * reg / (reg + r.stroke_volume_ml);
  return r;
}

}  // namespace valvefsi::physics
