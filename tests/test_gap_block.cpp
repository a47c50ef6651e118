// The finite-element gap case (cases/gap_block.toml: a block on a prismatic joint in a 2D
// channel with 1 mm gaps, density ratio 1, K = 4 by eq. VII.14), coarse mesh, Δt = 1 ms:
//  - the added mass measured by one dF/ds̈ step gives K_eff = −(dF/ds̈)/m, a little above the
//    1D model's K (the 1D model counts only the gap's fluid);
//  - after the inflow's jerk, the spurious mode of the monolithic solution decays with the
//    eigenvalue of eq. VII.17 at K_eff: killed at once by backward Euler, −K/(K+2) for the
//    fully implicit Newmark, a complex pair of modulus √(K/(K+4)) for the trapezoidal rule;
//  - the explicit partitioned scheme diverges (K_eff > 1) whatever Δt.
#include "tests/support/run_valvefsi.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;

namespace {
constexpr double kMass = 0.08;  // urdf/gap_block.urdf
constexpr int kAnyExit = -999;   // a diverging run may stop with an error: either is fine

std::vector<double> run_accelerations(const std::string& tag, std::vector<std::string> sets, int expect_exit = 0,
                                      fs::path* dir = nullptr) {
  const fs::path out = scratch(tag);
  sets.insert(sets.begin(), {"mesh.size_scale=3", "output.progress_every=1000"});
  const Result r = run_case(kCasesDir / "gap_block.toml", out, sets);
  if (expect_exit != kAnyExit) {
    EXPECT_EQ(r.exit_code, expect_exit) << r.err;
  }
  if (dir) *dir = out;
  const History h = read_history(out);
  std::vector<double> a;
  for (const auto& row : h.rows) a.push_back(row.at(h.column("s_ddot [m/s2]")));
  return a;
}

double k_eff() {
  fs::path dir;
  run_accelerations("derivative", {"time.end=0.001", "coupling.mode=\"derivative\"", "coupling.relative_drop=1e-8"}, 0,
                    &dir);
  const History c = read_history(dir, "coupling.csv");
  return -c.rows.at(0).at(c.column("dF_dsddot [kg/m]")) / kMass;
}

// Second differences of s̈ (the spurious mode c λⁿ (λ − 1)², the physical drift removed).
std::vector<double> second_differences(const std::vector<double>& a) {
  std::vector<double> e;
  for (std::size_t k = 2; k < a.size(); ++k) e.push_back(a[k] - 2 * a[k - 1] + a[k - 2]);
  return e;
}

std::vector<std::string> family(double alpha, double beta, double gamma) {
  char a[40], b[40], g[40];
  std::snprintf(a, sizeof a, "body.alpha=%g", alpha);
  std::snprintf(b, sizeof b, "body.beta=%g", beta);
  std::snprintf(g, sizeof g, "body.gamma=%g", gamma);
  return {"body.integrator=\"family\"", a, b, g};
}
}  // namespace

TEST(GapBlock, MeasuredCouplingStiffnessIsSomewhatAboveTheGapModels) {
  const double K = k_eff();
  std::printf("[ measured ] K_eff = %.3f (eq. VII.14: K = 4)\n", K);
  EXPECT_GT(K, 4.0);
  EXPECT_LT(K, 8.0);
}

TEST(GapBlock, SpuriousModesDecayAsEquationVII17PredictsAtTheMeasuredK) {
  const double K = k_eff();
  // Backward Euler: the mode is killed at once; only the slow physical drift is left.
  const auto be = run_accelerations("be", family(1, 1, 0));
  double worst = 0;
  for (double e : second_differences(be)) worst = std::max(worst, std::abs(e));
  std::printf("[ measured ] backward Euler: max |second difference of s''| = %.2e m/s^2 (s'' = %.4f)\n", worst, be[0]);
  EXPECT_LT(worst, 1e-4 * std::abs(be[0]));
  // Fully implicit Newmark: one real mode, λ = −K/(K+2).
  const auto fi = second_differences(run_accelerations("fully_implicit", family(0.5, 1, 0)));
  const double lambda = fi[5] / fi[4], predicted = -K / (K + 2);
  std::printf("[ measured ] fully implicit Newmark: lambda %.4f, eq. VII.17 at K_eff %.4f\n", lambda, predicted);
  EXPECT_NEAR(lambda, predicted, 0.03 * std::abs(predicted));
  // Trapezoidal Newmark: a complex pair; |λ|² = −c₀ of the two-term recurrence it obeys.
  const auto tr = second_differences(run_accelerations("trapezoidal", family(0.25, 0.5, 0.25)));
  const int n = int(tr.size()) - 2;
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd b(n);
  for (int k = 0; k < n; ++k) A(k, 0) = tr[k + 1], A(k, 1) = tr[k], b[k] = tr[k + 2];
  const Eigen::Vector2d c = A.colPivHouseholderQr().solve(b);
  const double modulus = std::sqrt(-c[1]), expected = std::sqrt(K / (K + 4));
  std::printf("[ measured ] second-order Newmark: |lambda| %.4f, eq. VII.17 at K_eff %.4f\n", modulus, expected);
  EXPECT_NEAR(modulus, expected, 0.03 * expected);
}

TEST(GapBlock, ExplicitPartitionedCouplingDivergesWhateverTheTimeStepAndMonolithicDoesNot) {
  for (const char* dt : {"0.001", "0.0001"}) {
    char end[40], tdt[40];
    std::snprintf(end, sizeof end, "time.end=%.8g", 12 * std::stod(dt));
    std::snprintf(tdt, sizeof tdt, "time.dt=%s", dt);
    const auto a = run_accelerations(std::string("explicit_") + dt,
                                     {tdt, end, "time.max_step_cuts=0", "body.integrator=\"explicit\"",
                                      "coupling.mode=\"explicit\""},
                                     kAnyExit);
    const double grown = a.empty() ? 0 : std::abs(a.back()) / std::abs(a.front());
    std::printf("[ measured ] explicit, dt = %s s: %zu steps, |s''| grew %.3g times\n", dt, a.size(), grown);
    EXPECT_TRUE(a.size() < 12 || grown > 10);
  }
  const auto be = run_accelerations("monolithic_be", {});
  for (double v : be) EXPECT_NEAR(v, be[0], 0.01 * std::abs(be[0]));
}
