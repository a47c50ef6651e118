// The thesis's (α, β, γ) body integrators on the chapter VII valve (blood, I = 1.9545e-6,
// Δt = 2.45 ms, backward-Euler fluid), solved monolithically: the first three accelerations
// must show the patterns of Table VII.3 — backward Euler smooth, second-order Newmark
// alternating in sign and growing, β = 1/γ = 0 with α = 0.4 oscillating and growing, α = 1.5
// over-damped (rising monotonically) — as the stability analysis of ch. VII.2 predicts.
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;

namespace {
std::vector<double> first_accelerations(double alpha, double beta, double gamma) {
  char tag[64], a_set[40], b_set[40], g_set[40];
  std::snprintf(tag, sizeof tag, "a%g_b%g_g%g", alpha, beta, gamma);
  std::snprintf(a_set, sizeof a_set, "body.alpha=%.17g", alpha);
  std::snprintf(b_set, sizeof b_set, "body.beta=%.17g", beta);
  std::snprintf(g_set, sizeof g_set, "body.gamma=%.17g", gamma);
  const fs::path out = scratch(tag);
  const Result r = run_case(kCasesDir / "aortic_rigid_ch7_blood.toml", out,
                            {"mesh.size_scale=3", "time.end=0.00735", "body.integrator=family", a_set, b_set, g_set});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const History h = read_history(out);
  const auto col = std::find(h.columns.begin(), h.columns.end(), "theta_ddot [rad/s2]") - h.columns.begin();
  std::vector<double> a;
  for (const auto& row : h.rows) a.push_back(row.at(col));
  EXPECT_EQ(a.size(), 3u);
  std::printf("[ measured ] alpha %.2f beta %.2f gamma %.2f: theta_ddot = %.3f, %.3f, %.3f rad/s^2\n", alpha, beta, gamma,
              a.at(0), a.at(1), a.at(2));
  return a;
}
}  // namespace

TEST(IntegratorFamilyValve, BackwardEulerIsSmooth) {
  const auto a = first_accelerations(1, 1, 0);  // thesis 7.576, 7.587, 7.592
  for (double v : a) EXPECT_NEAR(v, a[0], 0.1 * a[0]);
  EXPECT_GT(a[0], 0);
}

TEST(IntegratorFamilyValve, SecondOrderNewmarkAlternatesAndGrows) {
  const auto a = first_accelerations(0.25, 0.5, 0.25);  // thesis 29.2, -26.2, 51.1
  EXPECT_GT(a[0], 0);
  EXPECT_LT(a[1], 0);
  EXPECT_GT(a[2], a[0]);
}

TEST(IntegratorFamilyValve, AlphaBelowOneHalfOscillatesAndGrows) {
  const auto a = first_accelerations(0.4, 1, 0);  // thesis 18.6, -8.4, 30.8
  EXPECT_LT(a[1], a[0]);
  EXPECT_GT(a[2], a[0]);
  EXPECT_GT(a[2] - a[1], a[0] - a[1]);  // the swing grows
}

TEST(IntegratorFamilyValve, AlphaAboveOneIsOverDamped) {
  const auto a = first_accelerations(1.5, 1, 0);  // thesis 5.08, 6.75, 7.31
  EXPECT_LT(a[0], a[1]);
  EXPECT_LT(a[1], a[2]);
}

TEST(IntegratorFamilyValve, FamilyNeedsABackwardEulerFluid) {
  const fs::path dir = scratch();
  const Result r = run_valvefsi({"check", (kCasesDir / "tue_validation.toml").string(), "--set", "body.integrator=newmark_implicit"},
                                dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("key 'body.integrator': the (alpha, beta, gamma) family runs with a backward-Euler fluid"),
            std::string::npos)
      << r.err;
}
