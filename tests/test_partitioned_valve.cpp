// The thesis's partitioned coupling modes (ch. VII.2.5, VII.3.2) on the chapter VII valve
// (blood, backward Euler, coarse mesh), against the monolithic solver on the same mesh:
//  - the dM/dθ̈ subiterations (eq. VII.40–41) converge to the monolithic solution;
//  - relaxed subiterations converge below ω_c = 2/(1 − D/I) and diverge above it, D = dM/dθ̈
//    measured by the derivative mode: the valve's counterpart of 2/(1 + αK);
//  - the explicit scheme (α = β = γ = 0, one fluid solve per step; Tables VII.1–VII.2) grows
//    by a factor per step that does not shrink with Δt, close to D/I.
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;

namespace {
const std::vector<std::string> kCoarse = {"mesh.size_scale=3"};

History run(const std::string& tag, std::vector<std::string> sets, int expect_exit = 0, fs::path* out_dir = nullptr) {
  const fs::path out = scratch(tag);
  sets.insert(sets.begin(), kCoarse.begin(), kCoarse.end());
  const Result r = run_case(kCasesDir / "aortic_rigid_ch7_blood.toml", out, sets);
  EXPECT_EQ(r.exit_code, expect_exit) << r.err;
  if (out_dir) *out_dir = out;
  return read_history(out);
}

std::vector<double> column(const History& h, const std::string& name) {
  std::vector<double> v;
  const int c = h.column(name);
  for (const auto& row : h.rows) v.push_back(row.at(c));
  return v;
}

constexpr double kInertia = 1.9545e-6;  // urdf/ch7_leaflet_I1.9545e-6.urdf
}  // namespace

TEST(PartitionedValve, DerivativeSubiterationsConvergeToTheMonolithicSolution) {
  const auto mono = column(run("mono", {"time.end=0.00735"}), "theta_ddot [rad/s2]");
  fs::path out;
  const auto part = column(run("derivative", {"time.end=0.00735", "coupling.mode=\"derivative\"",
                                              "coupling.relative_drop=1e-6"}, 0, &out),
                           "theta_ddot [rad/s2]");
  ASSERT_EQ(mono.size(), 3u);
  ASSERT_EQ(part.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    std::printf("[ measured ] step %d: theta_ddot monolithic %.6f, partitioned dM/dtheta_ddot %.6f rad/s^2\n", k + 1,
                mono[k], part[k]);
    EXPECT_NEAR(part[k], mono[k], 1e-4 * std::abs(mono[k]));
  }
  const History c = read_history(out, "coupling.csv");
  const auto D = column(c, "dM_dthetaddot [kg m2/m]");
  std::printf("[ measured ] dM/dtheta_ddot = %.4g kg m^2/m = %.1f I: critical relaxation 2/(1 - D/I) = %.4f\n", D[0],
              D[0] / kInertia, 2 / (1 - D[0] / kInertia));
  EXPECT_LT(D[0], -10 * kInertia);  // the added mass dominates the leaflet's inertia
  // Secant-Newton: a few fluid solves per step (two for the derivative, then 1–2 updates).
  EXPECT_LE(c.rows.size(), 3u * 5u);
}

TEST(PartitionedValve, RelaxedSubiterationsConvergeOnlyBelowTheCriticalRelaxation) {
  fs::path out;
  run("derivative_d", {"time.end=0.00245", "coupling.mode=\"derivative\""}, 0, &out);
  const double D = read_history(out, "coupling.csv").rows.at(0).at(
      read_history(out, "coupling.csv").column("dM_dthetaddot [kg m2/m]"));
  const double critical = 2 / (1 - D / kInertia);
  char below[64], above[64];
  std::snprintf(below, sizeof below, "coupling.omega=%.6g", 0.8 * critical);
  std::snprintf(above, sizeof above, "coupling.omega=%.6g", 1.25 * critical);
  const std::vector<std::string> relaxed = {"time.end=0.00245", "time.max_step_cuts=1", "coupling.mode=\"relaxed\"",
                                            "coupling.max_subiterations=60"};
  auto sets = relaxed;
  sets.push_back(below);
  fs::path ok_dir, bad_dir;
  run("relaxed_below", sets, 0, &ok_dir);
  sets = relaxed;
  sets.push_back(above);
  run("relaxed_above", sets, 3, &bad_dir);
  // Above ω_c the subiteration error is multiplied by 1 − ω (1 − D/I) = −1.5 per solve (the
  // leaflet starts on its lower stop, so later subiterates are clamped to it: the first pair
  // shows the factor).
  const History h = read_history(bad_dir, "coupling.csv");
  const auto r = column(h, "residual [N m/m]");
  ASSERT_GT(r.size(), 2u);
  const double ratio = r[1] / r[0];
  std::printf("[ measured ] omega_c %.4f; at 1.25 omega_c the residual ratio per subiteration is %.3f (affine: -1.5)\n",
              critical, ratio);
  EXPECT_NEAR(ratio, -1.5, 0.15);
  const History ok = read_history(ok_dir, "coupling.csv");
  const auto rok = column(ok, "residual [N m/m]");
  EXPECT_LT(std::abs(rok.back()), 1e-3 * std::abs(rok.front()));
}

TEST(PartitionedValve, ExplicitSchemeGrowsByTheSameFactorWhateverTheTimeStep) {
  // Tables VII.1–VII.2: I = 3.909e-6, Δt = 1 ms and 0.01 ms, one fluid solve per step. The
  // thesis labels them α = β = γ = 0, but its θ and θ̇ columns obey θⁿ⁺¹ = θⁿ + Δt θ̇ⁿ +
  // Δt²/2 θ̈ⁿ, i.e. γ = 1/2: with that, the 1D model's dominant root is ≈ −K/2 per step; with
  // γ = 0 it is a complex pair ±i√K, so the growth shows over two steps (≈ −K).
  for (double gamma : {0.5, 0.0}) {
    double growth[2];
    int k = 0;
    for (const char* dt : {"0.001", "0.00001"}) {
      const double step = std::stod(dt);
      char end[48], tdt[48], g[48];
      std::snprintf(end, sizeof end, "time.end=%.10g", 3 * step);
      std::snprintf(tdt, sizeof tdt, "time.dt=%s", dt);
      std::snprintf(g, sizeof g, "body.gamma=%g", gamma);
      const auto a = column(run(std::string("explicit_") + dt + "_" + std::to_string(int(2 * gamma)),
                                {tdt, end, "body.urdf=\"urdf/ch7_leaflet_I3.909e-6.urdf\"", "body.integrator=\"family\"",
                                 "body.alpha=0", "body.beta=0", g, "coupling.mode=\"explicit\""}),
                            "theta_ddot [rad/s2]");
      ASSERT_EQ(a.size(), 3u);
      std::printf("[ measured ] explicit gamma %.1f, dt = %s s: theta_ddot = %.5g, %.5g, %.5g rad/s^2\n", gamma, dt, a[0],
                  a[1], a[2]);
      // The first step (body still at rest) is the thesis's 284.91 (1 ms) and 269.71 (0.01 ms).
      EXPECT_NEAR(a[0], step > 1e-4 ? 284.91 : 269.71, 0.05 * a[0]);
      growth[k++] = gamma > 0 ? a[2] / a[1] : a[2] / a[0];
      EXPECT_LT(growth[k - 1], -10);
    }
    std::printf("[ measured ] growth %s: %.2f (1 ms), %.2f (0.01 ms)\n", gamma > 0 ? "per step" : "per two steps",
                growth[0], growth[1]);
    EXPECT_NEAR(growth[0] / growth[1], 1.0, 0.15);  // a smaller step does not help
  }
}
