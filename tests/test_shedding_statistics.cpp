// Shedding period and last-period extremes of a synthetic lift signal with a start-up
// transient, sampled like a time-stepping run.

#include "apps/shedding_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

using valvefsi::app::periodic_stats;

TEST(SheddingStatistics, PeriodAndExtremesOfASampledSine) {
  const double T = 0.3318, dt = 0.005, A = 0.99, mean = 0.02;
  std::vector<double> t, cd, cl, dp;
  for (int k = 1; k <= 2400; ++k) {
    const double s = k * dt, grow = 1 - std::exp(-s / 1.5);  // amplitude grows, then saturates
    t.push_back(s);
    cl.push_back(mean + A * grow * std::sin(2 * M_PI * s / T));
    cd.push_back(3.2 + 0.03 * grow * std::sin(4 * M_PI * s / T));
    dp.push_back(2.48 + 0.02 * std::sin(2 * M_PI * s / T + 1));
  }
  const auto st = periodic_stats(t, cd, cl, dp);
  ASSERT_TRUE(st.found);
  EXPECT_NEAR(st.period, T, 1e-4 * T);
  EXPECT_NEAR(st.cl_max, mean + A, 2e-3);   // sampling at dt ≈ T/66 misses the peak by < 0.2 %
  EXPECT_NEAR(st.cd_max, 3.23, 2e-3);
  EXPECT_NEAR(st.dp_max, 2.50, 2e-3);
}

TEST(SheddingStatistics, NoPeriodWithoutOscillation) {
  std::vector<double> t, c;
  for (int k = 0; k < 100; ++k) t.push_back(0.01 * k), c.push_back(1.0 - std::exp(-t.back()));
  EXPECT_FALSE(periodic_stats(t, c, c, c).found);
}
