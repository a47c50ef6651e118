// The analytic inflow waveforms of apps/boundary_data.hpp: the mitral E/A pulse (its peaks,
// diastasis, periodicity and integral) and the systolic pulse's integral, the numbers the
// bileaflet cases size their stroke volume with.
#include "apps/boundary_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace valvefsi;

namespace {
double integral(const cases::BoundaryConfig& b, double period) {
  const int n = 200000;  // midpoint rule; the waveforms are continuous
  double s = 0;
  for (int i = 0; i < n; ++i) s += app::time_factor(b, (i + 0.5) * period / n);
  return s * period / n;
}
}  // namespace

TEST(InflowWaveforms, MitralPulseHasItsEAndAWavesAndIntegral) {
  cases::BoundaryConfig b;
  b.time_function = cases::TimeFunction::MitralPulse;
  b.period = 1.0, b.e_duration = 0.2, b.a_start = 0.45, b.a_duration = 0.15, b.a_fraction = 0.6;
  b.backflow_duration = b.backflow_fraction = 0;  // what read_case makes of a mitral pulse without them
  EXPECT_NEAR(app::time_factor(b, 0.1), 1.0, 1e-15);    // E peak
  EXPECT_EQ(app::time_factor(b, 0.3), 0.0);             // diastasis
  EXPECT_NEAR(app::time_factor(b, 0.525), 0.6, 1e-15);  // A peak
  EXPECT_EQ(app::time_factor(b, 0.8), 0.0);             // closed through systole
  EXPECT_NEAR(app::time_factor(b, 2.1), 1.0, 1e-12);    // periodic
  // ∫ f = (2/π)(e_duration + a_fraction a_duration)
  EXPECT_NEAR(integral(b, 1.0), 2 / M_PI * (0.2 + 0.6 * 0.15), 1e-9);
  // With a closing backflow after the A wave (ends at 0.6 s): −10 % for 50 ms.
  b.backflow_duration = 0.05, b.backflow_fraction = 0.1;
  EXPECT_NEAR(app::time_factor(b, 0.625), -0.1, 1e-15);
  EXPECT_EQ(app::time_factor(b, 0.66), 0.0);
  EXPECT_NEAR(integral(b, 1.0), 2 / M_PI * (0.2 + 0.6 * 0.15 - 0.1 * 0.05), 1e-9);
}

TEST(InflowWaveforms, SystolicPulseIntegralSizesTheBileafletStrokeVolume) {
  // bileaflet_2d_straight: a 0.35 s half sine, 10 % backflow for 50 ms, parabolic peak
  // 0.936 m/s over 21.9 mm (mean 2/3 of it), depth 21.9 mm: the stroke volume of 4 l/min at
  // 60 bpm, 66.7 ml, less the backflow.
  cases::BoundaryConfig b;
  b.time_function = cases::TimeFunction::SystolicPulse;
  b.period = 1.0, b.systole_duration = 0.35, b.backflow_duration = 0.05, b.backflow_fraction = 0.1;
  const double forward = 2 / M_PI * 0.35, back = 2 / M_PI * 0.05 * 0.1;
  EXPECT_NEAR(integral(b, 1.0), forward - back, 1e-9);
  const double sv_ml = 0.936 * 2.0 / 3.0 * forward * 0.0219 * 0.0219 * 1e6;
  std::printf("[ measured ] systolic pulse forward integral %.6f s, stroke volume %.2f ml\n", forward, sv_ml);
  EXPECT_NEAR(sv_ml, 66.7, 0.1);
}

TEST(InflowWaveforms, ClosedPhaseRampsTheBackPressureUpAndDownWithinEachPeriod) {
  cases::BoundaryConfig b;
  b.time_function = cases::TimeFunction::SystolicPulse;
  b.period = 1.0, b.systole_duration = 0.35, b.backflow_duration = 0.05;
  b.closed_phase = {true, 0.4, 10666.0, 0.05};
  EXPECT_FALSE(app::in_closed_phase(b, 0.399));
  EXPECT_EQ(app::closed_phase_pressure(b, 0.399), 0.0);      // a velocity inlet still
  EXPECT_TRUE(app::in_closed_phase(b, 0.4));
  EXPECT_NEAR(app::closed_phase_pressure(b, 0.4), 0.0, 1e-9);  // it starts at zero
  EXPECT_NEAR(app::closed_phase_pressure(b, 0.425), -5333.0, 1e-9);  // half way up the ramp
  EXPECT_NEAR(app::closed_phase_pressure(b, 0.7), -10666.0, 1e-9);   // the plateau
  EXPECT_NEAR(app::closed_phase_pressure(b, 0.975), -5333.0, 1e-9);  // half way down
  EXPECT_NEAR(app::closed_phase_pressure(b, 1.0 - 1e-12), 0.0, 1e-6);  // zero again at the period's end
  EXPECT_FALSE(app::in_closed_phase(b, 1.1));                  // the next beat's ejection
  EXPECT_NEAR(app::closed_phase_pressure(b, 2.7), -10666.0, 1e-9);   // periodic
  b.closed_phase.present = false;
  EXPECT_FALSE(app::in_closed_phase(b, 0.7));
}

// The kinks the steps land on (time.land_on_kinks): over two periods (less the kinks at their
// ends), a second difference of each waveform on a δ = 1e-4 s grid is of the size δ·[f'] where a
// reported kink is within δ, and at most δ²f'' (f'' ≤ 400 s⁻², 4e-6) elsewhere: above and below
// 2e-5, so that no joint is missed or invented.
TEST(InflowWaveforms, TheKinksAreWhereTheDerivativeJumpsAndNowhereElse) {
  cases::BoundaryConfig aortic, systolic, mitral;
  aortic.time_function = cases::TimeFunction::AorticPulse;
  aortic.period = 2.45, aortic.start_time = 2.05, aortic.pulse_mean = 0.04, aortic.pulse_amplitude = 0.11;
  aortic.peak_velocity = 1;
  systolic.time_function = cases::TimeFunction::SystolicPulse;
  systolic.period = 1.0, systolic.systole_duration = 0.35, systolic.backflow_duration = 0.05, systolic.backflow_fraction = 0.1;
  mitral.time_function = cases::TimeFunction::MitralPulse;
  mitral.period = 1.0, mitral.e_duration = 0.2, mitral.a_start = 0.45, mitral.a_duration = 0.15, mitral.a_fraction = 0.6;
  mitral.backflow_duration = 0.05, mitral.backflow_fraction = 0.1;
  const std::pair<const cases::BoundaryConfig*, int> cases_and_kinks[] = {{&aortic, 4}, {&systolic, 5}, {&mitral, 9}};
  for (const auto& [b, expected] : cases_and_kinks) {
    const double T = b->period, d = 1e-4;
    std::vector<double> kinks;
    for (double t = d; (t = app::next_kink(*b, t)) < 2 * T - d;) kinks.push_back(t);
    EXPECT_EQ(int(kinks.size()), expected);
    int missed = 0;
    double smooth_max = 0;
    std::vector<double> at_kink(kinks.size(), 0.0);  // the largest second difference within d of each kink
    for (double t = d; t < 2 * T - d; t += d) {
      const double second = std::abs(app::time_factor(*b, t + d) - 2 * app::time_factor(*b, t) + app::time_factor(*b, t - d));
      bool near = false;
      for (std::size_t k = 0; k < kinks.size(); ++k)
        if (std::abs(kinks[k] - t) < d) near = true, at_kink[k] = std::max(at_kink[k], second);
      if (!near) smooth_max = std::max(smooth_max, second), missed += second > 2e-5;
    }
    const double weakest = kinks.empty() ? 0 : *std::min_element(at_kink.begin(), at_kink.end());
    std::printf("[ measured ] %d kinks in two periods; second differences: smooth at most %.2e, the weakest kink %.2e\n",
                int(kinks.size()), smooth_max, weakest);
    EXPECT_EQ(missed, 0);
    EXPECT_GT(weakest, 2e-5);
  }
}
