// time.until_periodic (solver/periodic_state.hpp): the run ends at the first full period
// whose cycle difference max |θ(t) − θ(t − T)| is below the tolerance, and a run so ended is
// the longer run's prefix.

#include "solver/periodic_state.hpp"
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;
using valvefsi::solver::PeriodicState;

namespace {
// A periodic signal (T = 1) with a decaying transient.
double signal(double t) { return std::sin(2 * std::numbers::pi * t) + 0.5 * std::exp(-t / 0.7); }
}  // namespace

TEST(PeriodicState, EndsAtTheFirstPeriodBelowTheToleranceAndSurvivesACheckpoint) {
  const double dt = 0.01, tol = 0.05;
  PeriodicState p(0, 1.0, tol, signal(0));
  double stop = -1;
  std::optional<PeriodicState> copy;
  for (int k = 1; k <= 1000 && stop < 0; ++k) {
    const double t = k * dt;
    if (p.met(t, {signal(t)})) stop = t;
    if (k == 150) {  // a restart in the middle of period 2
      const fs::path file = scratch() / "periodic.bin";
      valvefsi::solver::CheckpointWriter w;
      p.save(w);
      w.write(file);
      copy.emplace(0, 1.0, tol, 0.0);
      copy->load(valvefsi::solver::CheckpointReader(file));
    } else if (k > 150) {
      EXPECT_EQ(copy->met(t, {signal(t)}), stop > 0) << t;
    }
  }
  // Over period c + 1 (c ≥ 1) the difference is the transient's, largest at its start t = c:
  // 0.5 e^{-(c-1)/0.7} (1 − e^{-1/0.7}) = 0.380, 0.0911, 0.0218 (< tol): the run ends at t = 4.
  const auto expected = [](int c) { return 0.5 * std::exp(-(c - 1) / 0.7) * (1 - std::exp(-1 / 0.7)); };
  ASSERT_EQ(p.differences().size(), 3u);
  for (int c = 1; c <= 3; ++c) EXPECT_NEAR(p.differences()[c - 1], expected(c), 1e-12) << "period " << c + 1;
  EXPECT_GT(p.differences()[1], tol);
  EXPECT_LT(p.differences()[2], tol);
  EXPECT_NEAR(stop, 4.0, 1e-12);
  EXPECT_EQ(copy->differences(), p.differences());
}

TEST(PeriodicState, AValveRunStopsWhereTheLongerRunFirstFallsBelowAndIsItsPrefix) {
  // The TU/e leaflet on a coarse mesh with a 0.3 s pulse: four periods straight; the cycle
  // differences of that run (computed here from its history) set a tolerance that the
  // second, until_periodic, run must stop at.
  const fs::path dir = scratch(), a = dir / "straight", b = dir / "until";
  const std::vector<std::string> sets = {"mesh.size_scale=3", "time.dt=0.01", "time.end=1.2",
                                         "boundary.inlet.period=0.3", "boundary.inlet.start_time=0.25"};
  const fs::path tue = kCasesDir / "tue_validation.toml";
  ASSERT_EQ(run_case(tue, a, sets).exit_code, 0);
  const History ha = read_history(a);
  const int t = ha.column("time [s]"), q = ha.column("theta [deg]");
  std::vector<double> diff;  // periods 2, 3, 4: max over the period's steps of |θ(t) − θ(t − T)|
  for (int c = 1; c < 4; ++c) {
    double d = 0;
    for (const auto& row : ha.rows)
      if (row[t] > c * 0.3 + 1e-9 && row[t] <= (c + 1) * 0.3 + 1e-9)
        for (const auto& back : ha.rows)  // the steps land on t − T (T a multiple of Δt)
          if (std::abs(back[t] - (row[t] - 0.3)) < 1e-9) d = std::max(d, std::abs(row[q] - back[q]));
    diff.push_back(d);
  }
  std::printf("[ measured ] cycle differences %.4g %.4g %.4g deg\n", diff[0], diff[1], diff[2]);
  const double tol = 0.5 * (diff[1] + std::max(diff[0], diff[2]));
  ASSERT_NE(diff[1], std::max(diff[0], diff[2]));
  int first = 0;
  while (diff[first] >= tol) ++first;
  std::vector<std::string> until = sets;
  until.push_back("time.until_periodic=" + std::to_string(tol));
  const Result r = run_case(tue, b, until);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Summary sb(b);
  EXPECT_NEAR(sb.number("end_time"), 0.3 * (first + 2), 1e-9);
  EXPECT_NE(sb.string("stopped_early").find("periodic"), std::string::npos);
  const History hb = read_history(b);
  ASSERT_LE(hb.rows.size(), ha.rows.size());
  EXPECT_NEAR(hb.rows.back()[t], 0.3 * (first + 2), 1e-9);
  for (std::size_t k = 0; k < hb.rows.size(); ++k) EXPECT_EQ(hb.raw_rows[k], ha.raw_rows[k]) << "step " << k + 1;
}
