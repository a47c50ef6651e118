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
  s.depth = depth, s.geometric_orifice_area = goa, s.closure_time = Ts + Tb;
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

TEST(HaemodynamicIndices, BadSeriesAreRejected) {
  ValveSeries s;
  s.time = {0, 1}, s.flow = {-1, -1}, s.pressure_drop = {0, 0}, s.orifice_velocity = {0, 0};
  EXPECT_THROW(haemodynamic_indices(s), std::invalid_argument);  // no forward flow
  s.flow = {1};
  EXPECT_THROW(haemodynamic_indices(s), std::invalid_argument);  // lengths differ
}
