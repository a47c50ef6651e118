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
  if (n < 2 || s.flow.size() != n || s.pressure_drop.size() != n || s.orifice_velocity.size() != n)
    throw std::invalid_argument("haemodynamic_indices: time, flow, pressure_drop and orifice_velocity need the same "
                                "number (>= 2) of samples");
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
  // Backflow volumes: −∫ Q dt where Q < 0, before and after closure (after the forward flow).
  std::vector<double> back(n);
  for (std::size_t k = 0; k < n; ++k) back[k] = -s.flow[k];
  double t_end_forward = a;  // the last forward-flow instant
  for (std::size_t k = 0; k < n; ++k)
    if (s.flow[k] > 0) t_end_forward = k + 1 < n && s.flow[k + 1] <= 0
                                           ? t[k] + (t[k + 1] - t[k]) * s.flow[k] / (s.flow[k] - s.flow[k + 1])
                                           : t[k];
  const double t_close = s.closure_time >= 0 ? std::clamp(s.closure_time, t_end_forward, b) : b;
  r.closing_volume_ml = 1e6 * s.depth * integral(t, back, back, true, t_end_forward, t_close);
  r.leakage_volume_ml = 1e6 * s.depth * integral(t, back, back, true, t_close, b);
  const double reg = r.closing_volume_ml + r.leakage_volume_ml;
  r.regurgitation_percent = 100 * reg / (reg + r.stroke_volume_ml);
  return r;
}

}  // namespace valvefsi::physics
