// time.locate_impacts (solver/impact_locator.hpp): an arrival on a stop is found in time to
// the locator's tolerance, and a located run returns to its time grid after the impact.

#include "solver/impact_locator.hpp"
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;
using valvefsi::solver::ImpactLocator;

TEST(ImpactLocator, FindsTheArrivalOfACubicMotionOnAnUpperAndALowerStop) {
  // The "unconstrained step" of size τ ends at q(τ) = q0 + v τ + a τ²/2 + j τ³ (a cubic the
  // locator's quadratic first guess does not know), for both senses of motion.
  for (double sign : {1.0, -1.0}) {
    const double q0 = 1.0, v = 2.0 * sign, a = -3.0 * sign, j = 40.0 * sign, dt = 0.05;
    const auto q = [&](double t) { return q0 + v * t + a * t * t / 2 + j * t * t * t; };
    const double stop = q(0.0317);  // arrival at τ* = 0.0317 s
    ImpactLocator loc;
    double tau = loc.start(0.0, dt, 0, stop, sign, q0, v, a);
    ASSERT_GT(tau, 0);
    int trials = 0;
    while (!loc.located() && trials < 20) tau = loc.next(tau, q(tau)), ++trials;
    EXPECT_TRUE(loc.located());
    EXPECT_LE(trials, 12);
    EXPECT_GT(sign * (q(tau) - stop), -1.1e-10) << "the located step reaches the stop";
    EXPECT_NEAR(tau, 0.0317, 1e-9) << sign;  // |g| < 1e-10 with q̇ ≈ 2
  }
  // Already on the stop, or arriving within 1e-3 Δt of the step's end: nothing to locate.
  ImpactLocator loc;
  EXPECT_EQ(loc.start(0, 0.01, 0, 1.0, 1.0, 1.0, 1.0, 0.0), 0.0);
  EXPECT_EQ(loc.start(0, 0.01, 0, 1.0, 1.0, 1.0 - 0.009999, 1.0, 0.0), 0.0);
  EXPECT_FALSE(loc.searching());
}

TEST(ImpactLocator, TheValveCaseEndsAStepOnItsImpactAndReturnsToTheGrid) {
  // The TU/e leaflet, coarse, Δt 5 ms, to just past its first arrival on the open stop.
  const fs::path out = scratch();
  const Result r = run_case(kCasesDir / "tue_validation.toml", out,
                            {"mesh.size_scale=3", "time.dt=0.005", "time.end=0.72", "time.locate_impacts=true"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const History h = read_history(out);
  const int t = h.column("time [s]"), q = h.column("theta [rad]"), dt = h.column("dt [s]");
  double top = -1e300;
  for (const auto& row : h.rows) top = std::max(top, row[q]);
  int arrival = -1;  // the first step that ends on the open stop (the highest angle)
  for (std::size_t k = 0; k < h.rows.size() && arrival < 0; ++k)
    if (h.rows[k][q] > top - 1e-9) arrival = int(k);
  ASSERT_GT(arrival, 0) << "the leaflet reaches its stop";
  const double t_arrival = h.rows[arrival][t], grid = 0.005;
  const double off = t_arrival / grid - std::round(t_arrival / grid);
  std::printf("[ measured ] arrival at t = %.9f s (step %.4f of the grid), theta %.12f rad\n", t_arrival,
              t_arrival / grid, h.rows[arrival][q]);
  EXPECT_GT(std::abs(off), 1e-6) << "the arrival is between grid times";
  EXPECT_LT(h.rows[arrival][dt], grid);
  // The next step ends on the grid (or, for a remainder under 5 %, the one after), and the
  // run goes on at Δt.
  const double t_next = h.rows[arrival + 1][t];
  EXPECT_NEAR(t_next / grid, std::round(t_next / grid), 1e-9);
  EXPECT_NEAR(h.rows[arrival + 2][dt], grid, 1e-12);
}
