// time.locate_impacts (solver/stop_event_locator.hpp): an arrival on a stop and a departure
// from one are found in time to the locator's tolerance, and a located run returns to its time
// grid after each.

#include "solver/stop_event_locator.hpp"
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;
using valvefsi::solver::StopEventLocator;

TEST(StopEventLocator, FindsTheArrivalOfACubicMotionOnAnUpperAndALowerStop) {
  // The "unconstrained step" of size τ ends at q(τ) = q0 + v τ + a τ²/2 + j τ³ (a cubic the
  // locator's quadratic first guess does not know), for both senses of motion.
  for (double sign : {1.0, -1.0}) {
    const double q0 = 1.0, v = 2.0 * sign, a = -3.0 * sign, j = 40.0 * sign, dt = 0.05;
    const auto q = [&](double t) { return q0 + v * t + a * t * t / 2 + j * t * t * t; };
    const double stop = q(0.0317);  // arrival at τ* = 0.0317 s
    StopEventLocator loc;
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
  StopEventLocator loc;
  EXPECT_EQ(loc.start(0, 0.01, 0, 1.0, 1.0, 1.0, 1.0, 0.0), 0.0);
  EXPECT_EQ(loc.start(0, 0.01, 0, 1.0, 1.0, 1.0 - 0.009999, 1.0, 0.0), 0.0);
  EXPECT_FALSE(loc.searching());
}

TEST(StopEventLocator, FindsTheDepartureWhereTheStopsReactionFallsToZero) {
  // The held trial of size τ ends with the reaction R(τ) = r0 (1 − τ/τ*)(1 + 30 τ): not linear,
  // so the first guess from the reaction's trend misses.
  const double r0 = 0.37, root = 0.0213, dt = 0.05;
  const auto R = [&](double t) { return r0 * (1 - t / root) * (1 + 30 * t); };
  // A trend over the previous step, none, or not even the push at the step's start (right
  // after an impact's impulse step).
  for (const auto& [given, r_before] : {std::pair{r0, 0.45}, std::pair{r0, 0.0}, std::pair{double(NAN), 0.0}}) {
    StopEventLocator loc;
    double tau = loc.start_departure(1.0, dt, 2, given, r_before, 0.05);
    ASSERT_TRUE(loc.searching());
    EXPECT_EQ(loc.event(), StopEventLocator::Event::Departure);
    EXPECT_EQ(loc.body(), 2);
    int trials = 0;
    while (!loc.located() && trials < 20) tau = loc.next_departure(tau, R(tau)), ++trials;
    EXPECT_TRUE(loc.located());
    EXPECT_LE(trials, 12);
    EXPECT_LT(std::abs(R(tau)), 1e-8 * r0 * 1.0001) << "the located step ends where the push vanishes";
    EXPECT_NEAR(tau, root, 1e-9) << given << " " << r_before;  // |R'| ≈ r0 / τ* (1 + 30 τ*): 1e-8 r0 is 1.3e-10 s
  }
}

namespace {
const int kNone = -1;
std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
bool on_grid(double t, double grid) { return std::abs(t / grid - std::round(t / grid)) < 1e-9; }
// The last row on the stop at angle `stop` before the leaflet leaves it, from row `from` on.
int last_on(const History& h, int q, double stop, std::size_t from) {
  for (std::size_t k = from; k + 1 < h.rows.size(); ++k)
    if (std::abs(h.rows[k][q] - stop) < 1e-9 && std::abs(h.rows[k + 1][q] - stop) > 1e-9) return int(k);
  return kNone;
}
}  // namespace

TEST(StopEventLocator, TheValveCaseEndsStepsOnItsImpactItsImpulseAndItsDeparturesAndReturnsToTheGrid) {
  // The TU/e leaflet, coarse, Δt 5 ms, over its first cycle: the arrival on the open stop, the
  // impulse step, the departure 3 ms later, and the departure from the closed stop at the next
  // systole; and Δt 2.5 ms over the first, for the impulse.
  const fs::path out = scratch(), half = scratch("half");
  const std::vector<std::string> sets = {"mesh.size_scale=3", "time.dt=0.005", "time.locate_impacts=true"};
  const Result r = run_case(kCasesDir / "tue_validation.toml", out, concat(sets, {"time.end=2.40"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Result r2 = run_case(kCasesDir / "tue_validation.toml", half, concat(sets, {"time.end=0.70", "time.dt=0.0025"}));
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const double grid = 0.005, open = 1.62, closed = 0.384, impulse_step = 1e-5;
  double impulse[2] = {0, 0};
  for (int level = 0; level < 2; ++level) {
    const History h = read_history(level == 0 ? out : half);
    const int t = h.column("time [s]"), q = h.column("theta [rad]"), dt = h.column("dt [s]");
    const int push = h.column("stop_moment [N m/m]");
    int arrival = kNone;  // the first step that ends on the open stop
    for (std::size_t k = 0; k < h.rows.size() && arrival == kNone; ++k)
      if (std::abs(h.rows[k][q] - open) < 1e-9) arrival = int(k);
    ASSERT_GT(arrival, 0) << "the leaflet reaches its stop";
    const double t_arrival = h.rows[arrival][t];
    std::printf("[ measured ] dt %g: arrival at t = %.9f s, impulse %.6f N m/m in %.1e s\n", h.rows[1][dt], t_arrival,
                h.rows[arrival + 1][push], h.rows[arrival + 1][dt]);
    EXPECT_FALSE(on_grid(t_arrival, grid)) << "the arrival is between grid times";
    EXPECT_NEAR(h.rows[arrival + 1][dt], impulse_step, 1e-15) << "the impulse step follows the arrival";
    impulse[level] = h.rows[arrival + 1][push];
    if (level == 1) break;

    // The departure from the open stop, in the step after the impulse: located, where the push
    // vanishes, then back to the grid.
    const int leaves_open = last_on(h, q, open, arrival);
    ASSERT_NE(leaves_open, kNone);
    std::printf("[ measured ] departure from the open stop at t = %.9f s, push %.3e\n", h.rows[leaves_open][t],
                h.rows[leaves_open][push]);
    EXPECT_FALSE(on_grid(h.rows[leaves_open][t], grid));
    EXPECT_LT(std::abs(h.rows[leaves_open][push]), 1e-9);
    EXPECT_TRUE(on_grid(h.rows[leaves_open + 1][t], grid));

    // The departure from the closed stop after 70 ms at rest: the push falls to zero from
    // what it was while the leaflet rested.
    const int leaves_closed = last_on(h, q, closed, leaves_open);
    ASSERT_NE(leaves_closed, kNone) << "the leaflet leaves the closed stop before the end";
    const double rest_push = std::abs(h.rows[leaves_closed - 2][push]);
    std::printf("[ measured ] departure from the closed stop at t = %.9f s, push %.3e against %.3e two steps before\n",
                h.rows[leaves_closed][t], h.rows[leaves_closed][push], rest_push);
    EXPECT_FALSE(on_grid(h.rows[leaves_closed][t], grid));
    EXPECT_GT(rest_push, 1e-6);
    EXPECT_LT(std::abs(h.rows[leaves_closed][push]), 1e-8 * std::abs(h.rows[leaves_closed - 1][push]));
    EXPECT_TRUE(on_grid(h.rows[leaves_closed + 1][t], grid));
    EXPECT_NEAR(h.rows[leaves_closed + 2][dt], grid, 1e-12) << "and on at Δt";
  }
  // The impulse does not depend on Δt (a backward Euler step of Δt spread it over the step).
  EXPECT_NEAR(impulse[1], impulse[0], 1e-3 * std::abs(impulse[0]));
}
