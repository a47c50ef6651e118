// The haemodynamic indices of REFERENCE.md §6 on an analytic cycle whose every index has a
// closed form: forward flow Q0 sin(π t/Ts) with Δp = P0 sin(π t/Ts) and orifice velocity
// V0 sin(π t/Ts), a closing backflow −qb sin(π (t − Ts)/Tb) until closure at Ts + Tb, then a
// constant leakage −ql to the end of the 1 s cycle; a 2D model of depth 0.02 m.
#include "physics/haemodynamic_indices.hpp"

#include <gtest/gtest.h>

#include <cmath>

using valvefsi::physics::haemodynamic_indices;
using valvefsi::physics::ValveSeries;

TEST(HaemodynamicIndices, AnalyticCycleGivesTheClosedForms) {
  const double Ts = 0.3, Tb = 0.05, Q0 = 2e-3, qb = 4e-4, ql = 2e-5, P0 = 1000, V0 = 1.2, depth = 0.02, goa = 0.02;
  ValveSeries s;
  s.depth = depth, s.geometric_orifice_area = goa;
  for (int k = 0; k <= 20000; ++k) {
    const double t = k * 5e-5;
    double q, dp = 0, v = 0;
    if (t < Ts) {
      q = Q0 * std::sin(M_PI * t / Ts), dp = P0 * std::sin(M_PI * t / Ts), v = V0 * std::sin(M_PI * t / Ts);
    } else if (t < Ts + Tb) {
      q = -qb * std::sin(M_PI * (t - Ts) / Tb);
    } else {
      q = -ql;
    }
    s.time.push_back(t), s.flow.push_back(q), s.pressure_drop.push_back(dp), s.orifice_velocity.push_back(v);
    s.closed.push_back(t >= Ts + Tb - 1e-12);
  }
  const auto r = haemodynamic_indices(s);
  const double mmHg = 133.322;
  const double sv = depth * Q0 * 2 * Ts / M_PI * 1e6, vti = 100 * V0 * 2 * Ts / M_PI;
  const double dp_mean = 2 * P0 / M_PI / mmHg;
  const double vclose = depth * qb * 2 * Tb / M_PI * 1e6, vleak = depth * ql * (1 - Ts - Tb) * 1e6;
  std::printf("[ measured ] SV %.6f ml (exact %.6f), VTI %.6f cm (%.6f), EOA %.6f / Gorlin %.6f cm^2, closing %.6f ml "
              "(%.6f), leakage %.6f ml (%.6f), regurgitation %.4f %%\n",
              r.stroke_volume_ml, sv, r.vti_cm, vti, r.eoa_continuity_cm2, r.eoa_gorlin_cm2, r.closing_volume_ml, vclose,
              r.leakage_volume_ml, vleak, r.regurgitation_percent);
  EXPECT_NEAR(r.forward_time_s, Ts, 1e-9);
  EXPECT_NEAR(r.stroke_volume_ml, sv, 1e-6 * sv);
  EXPECT_NEAR(r.vti_cm, vti, 1e-6 * vti);
  EXPECT_NEAR(r.eoa_continuity_cm2, depth * Q0 / V0 * 1e4, 1e-6 * depth * Q0 / V0 * 1e4);
  EXPECT_NEAR(r.dp_mean_forward_mmHg, dp_mean, 1e-6 * dp_mean);
  EXPECT_NEAR(r.dp_max_mmHg, P0 / mmHg, 1e-6);
  EXPECT_NEAR(r.doppler_max_mmHg, 4 * V0 * V0, 1e-6);
  EXPECT_NEAR(r.doppler_mean_forward_mmHg, 2 * V0 * V0, 1e-6);
  EXPECT_NEAR(r.eoa_gorlin_cm2, (sv / Ts) / (51.6 * std::sqrt(dp_mean)), 1e-6);
  EXPECT_NEAR(r.performance_index, r.eoa_continuity_cm2 / (goa * depth * 1e4), 1e-12);
  // The flow jumps to the leakage at closure: the sampled series puts half a sample of it
  // into the closing volume (ql dt / 2 depth = 1e-5 ml here).
  EXPECT_NEAR(r.closing_volume_ml, vclose, 1e-4 * vclose);
  EXPECT_NEAR(r.leakage_volume_ml, vleak, 1e-4 * vleak);
  EXPECT_NEAR(r.regurgitation_percent, 100 * (vclose + vleak) / (vclose + vleak + sv), 1e-3);
}

// The expanding bileaflet run's cycle 3 (session 9): its closing backflow ended with Q = +7e-6
// m²/s for one sample where the inlet switched to a pressure boundary, and "the last instant
// with Q > 0" put the end of forward flow there, which dropped the backflow before it from
// the closing volume (0.21 ml instead of about 1.3). Here the analytic cycle's backflow gets
// a forward flicker in its middle and another just before closure; the end of forward flow
// must stay at Ts and the closing volume must be the net backflow. A closed flag during the
// forward flow (a second series) must not count as closure.
TEST(HaemodynamicIndices, AForwardFlickerDoesNotMoveTheEndOfForwardFlow) {
  const double Ts = 0.3, Tb = 0.05, Q0 = 2e-3, qb = 4e-4, ql = 2e-5, depth = 0.02, dt = 5e-5;
  const double flicker = 1e-5;  // m²/s, over one sample each
  const int k_mid = int((Ts + 0.5 * Tb) / dt + 0.5), k_late = int((Ts + Tb) / dt + 0.5) - 2;
  ValveSeries s, flagged;
  s.depth = flagged.depth = depth;
  for (int k = 0; k <= 20000; ++k) {
    const double t = k * dt;
    double q = t < Ts ? Q0 * std::sin(M_PI * t / Ts) : t < Ts + Tb ? -qb * std::sin(M_PI * (t - Ts) / Tb) : -ql;
    if (k == k_mid || k == k_late) q = flicker;
    for (auto* v : {&s, &flagged})
      v->time.push_back(t), v->flow.push_back(q), v->pressure_drop.push_back(t < Ts ? 1000.0 : 0.0),
          v->orifice_velocity.push_back(t < Ts ? 1.0 : 0.0);
    s.closed.push_back(t >= Ts + Tb - 1e-12);
    flagged.closed.push_back(s.closed.back() || (t > 0.05 && t < 0.06));
  }
  const auto r = haemodynamic_indices(s), rf = haemodynamic_indices(flagged);
  // The flickers replace two samples of the backflow: the net backflow, trapezoidal.
  double vclose = 0;
  for (std::size_t k = 0; k + 1 < s.time.size(); ++k)
    if (s.time[k] >= Ts - 1e-12 && s.time[k + 1] <= Ts + Tb + 1e-12) vclose -= 0.5 * (s.flow[k] + s.flow[k + 1]) * dt;
  vclose *= 1e6 * depth;
  std::printf("[ measured ] end of forward flow %.6f s, closure %.6f / %.6f s, closing volume %.6f ml (net backflow "
              "%.6f, without the flickers %.6f)\n",
              r.end_forward_s, r.closure_s, rf.closure_s, r.closing_volume_ml, vclose, depth * qb * 2 * Tb / M_PI * 1e6);
  EXPECT_NEAR(r.end_forward_s, Ts, 1e-9);
  EXPECT_NEAR(r.closing_volume_ml, vclose, 1e-9 * vclose);
  EXPECT_GT(r.closing_volume_ml, 0.9 * depth * qb * 2 * Tb / M_PI * 1e6);
  EXPECT_NEAR(r.closure_s, Ts + Tb, 1e-9);
  EXPECT_NEAR(rf.closure_s, Ts + Tb, 1e-9);
  EXPECT_NEAR(rf.closing_volume_ml, r.closing_volume_ml, 1e-12);
  EXPECT_NEAR(rf.leakage_volume_ml, r.leakage_volume_ml, 1e-12);
}

TEST(HaemodynamicIndices, BadSeriesAreRejected) {
  ValveSeries s;
  s.time = {0, 1}, s.flow = {-1, -1}, s.pressure_drop = {0, 0}, s.orifice_velocity = {0, 0};
  EXPECT_THROW(haemodynamic_indices(s), std::invalid_argument);  // no forward flow
  s.flow = {1};
  EXPECT_THROW(haemodynamic_indices(s), std::invalid_argument);  // lengths differ
  s.flow = {1, -1}, s.closed = {true};
  EXPECT_THROW(haemodynamic_indices(s), std::invalid_argument);  // closed flags of another length
}
