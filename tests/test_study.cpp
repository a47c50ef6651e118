// Convergence studies: the observed-order / Richardson / GCI arithmetic on exact data, and
// `valvefsi study` end to end on a short valve case, where it must find BDF2's second and
// backward Euler's first order in the leaflet angle θ(t), and resume without rerunning.
#include "apps/study/curve_difference.hpp"
#include "apps/study/grid_convergence.hpp"
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace valvefsi;
using namespace valvefsi::testsupport;

TEST(GridConvergence, RecoversOrderAndLimitOfAnExactPowerLaw) {
  // f = 2 + 0.3 h^p on unequal ratios (1.5, then 2): Celik's iteration must give p exactly.
  for (double p : {1.0, 2.0, 3.0}) {
    const std::vector<double> h = {0.01, 0.015, 0.03};
    std::vector<double> f;
    for (double x : h) f.push_back(2 + 0.3 * std::pow(x, p));
    const auto g = app::grid_convergence({h[2], h[0], h[1]}, {f[2], f[0], f[1]});  // any order
    EXPECT_NEAR(g.order, p, 1e-9) << p;
    EXPECT_NEAR(g.extrapolated, 2.0, 1e-12) << p;
    EXPECT_EQ(g.behaviour, "monotone");
    EXPECT_NEAR(g.r21, 1.5, 1e-15);
    EXPECT_NEAR(g.r32, 2.0, 1e-15);
    // GCI = 1.25 |f1 - f2| / |f1| / (r^p - 1) = 1.25 times the true relative error of f1.
    EXPECT_NEAR(g.gci_fine, 1.25 * 0.3 * std::pow(0.01, p) / f[0], 1e-12);
  }
}

TEST(GridConvergence, FlagsOscillationAndRejectsTooFewLevels) {
  const auto g = app::grid_convergence({1, 2, 4}, {1.0, 1.1, 0.9});
  EXPECT_EQ(g.behaviour, "oscillatory");
  // No band is invented for levels that oscillate.
  EXPECT_FALSE(g.asymptotic);
  EXPECT_TRUE(std::isnan(g.gci_fine));
  EXPECT_TRUE(std::isnan(g.extrapolated));
  EXPECT_EQ(g.verdict, "not asymptotic: oscillatory");
  const auto c = app::grid_convergence({1, 2, 4}, {3.0, 3.0, 3.0});
  EXPECT_EQ(c.behaviour, "converged");
  EXPECT_EQ(c.gci_fine, 0.0);
  EXPECT_THROW(app::grid_convergence({1, 2}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(app::grid_convergence({1, 1, 2}, {1, 2, 3}), std::invalid_argument);
}

TEST(GridConvergence, AnOrderFarFromTheFormalOneIsNotAsymptotic) {
  // f = 2 + 0.3 h^p, ratio 2: p = 2 is within 25 % of a formal 2 (GCI given), p = 1 is not.
  const std::vector<double> h = {0.01, 0.02, 0.04};
  for (double p : {2.0, 1.0}) {
    std::vector<double> f;
    for (double x : h) f.push_back(2 + 0.3 * std::pow(x, p));
    const auto g = app::grid_convergence(h, f, 2.0);
    EXPECT_NEAR(g.order, p, 1e-9);
    EXPECT_EQ(g.asymptotic, p == 2.0) << p;
    if (p == 2.0) {
      EXPECT_EQ(g.verdict, "asymptotic");
      EXPECT_NEAR(g.gci_fine, 1.25 * 0.3 * 1e-4 / f[0], 1e-12);
    } else {
      EXPECT_EQ(g.verdict, "not asymptotic: p = 1.00 against formal 2");
      EXPECT_TRUE(std::isnan(g.gci_fine));
    }
  }
  // Without a formal order a monotone study keeps its GCI (Celik et al.).
  EXPECT_TRUE(app::grid_convergence(h, {2.003, 2.006, 2.012}).asymptotic);
}

namespace {
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& f) {
  std::ifstream in(f);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) head.push_back(c);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string c;
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; std::getline(ss, c, ','); ++k) row[head.at(k)] = c;
    rows.push_back(row);
  }
  return rows;
}
}  // namespace

TEST(StudyCli, TimeStepFamiliesShowSecondOrderForBdf2AndFirstForBackwardEuler) {
  // The TU/e case on a coarse mesh over the first 0.12 s of opening (no stop, no remesh),
  // Δt = 10, 5, 2.5 ms for each scheme; the whole θ(t) and θ̇(t) curves and θ_max are compared.
  const fs::path dir = scratch(), out = dir / "study";
  const fs::path study = dir / "study.toml";
  std::ofstream(study) << "[study]\ncase = \"" << (kCasesDir / "tue_validation.toml").string() << "\"\n"
                       << "outputs = [\"theta_max_deg\", \"pressure_difference_max\"]\n"
                       << "set = [\"mesh.size_scale=3\", \"time.end=0.12\", \"output.fields_every=0\"]\n"
                       << "curve = [\"theta [deg]\", \"theta_dot [rad/s]\"]\n"
                       << "curve_window = [[0, 0.12], [0.03, 0.12]]\njobs = 2\n"
                       << "[[family]]\nname = \"bdf2\"\nparameter = \"time.dt\"\nvalues = [0.0025, 0.005, 0.01]\n"
                       << "[[family]]\nname = \"backward_euler\"\nparameter = \"time.dt\"\nvalues = [0.0025, 0.005, 0.01]\n"
                       << "set = [\"time.scheme=backward_euler\"]\n";
  const Result r = run_valvefsi({"study", study.string(), "--out", out.string()}, dir / "first");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("6 runs (0 already completed)"), std::string::npos) << r.out;
  // Orders of θ(t) over the whole run, and of θ̇(t) after the start (its first steps, from
  // rest with a backward Euler start, converge at order 1.5 over [0, 0.12] s).
  std::map<std::string, double> curve_order, rate_order;
  for (const auto& row : read_csv(out / "curve_orders.csv")) {
    const bool whole = std::stod(row.at("t0")) == 0;
    if (row.at("column") == "theta [deg]" && whole) curve_order[row.at("family")] = std::stod(row.at("order"));
    if (row.at("column") == "theta_dot [rad/s]" && !whole) rate_order[row.at("family")] = std::stod(row.at("order"));
  }
  std::printf("[ measured ] whole-curve order of theta(t): BDF2 %.3f, backward Euler %.3f; of theta_dot(t) for "
              "t >= 0.03 s: %.3f, %.3f\n", curve_order["bdf2"], curve_order["backward_euler"], rate_order["bdf2"],
              rate_order["backward_euler"]);
  EXPECT_GE(curve_order.at("bdf2"), 1.7);
  EXPECT_NEAR(curve_order.at("backward_euler"), 1.0, 0.15);
  EXPECT_GE(rate_order.at("bdf2"), 1.7);
  EXPECT_NEAR(rate_order.at("backward_euler"), 1.0, 0.15);
  std::map<std::string, double> extrapolated, gci;
  for (const auto& row : read_csv(out / "study.csv")) {
    if (row.at("output") != "theta_max_deg") continue;
    extrapolated[row.at("family")] = std::stod(row.at("extrapolated"));
    gci[row.at("family")] = std::stod(row.at("gci_fine"));
    std::printf("[ measured ] %s theta_max: order %s, extrapolated %s, GCI %s\n", row.at("family").c_str(),
                row.at("order").c_str(), row.at("extrapolated").c_str(), row.at("gci_fine").c_str());
  }
  // Both schemes converge to the same limit, within the finer scheme's uncertainty band.
  EXPECT_NEAR(extrapolated.at("bdf2"), extrapolated.at("backward_euler"), 2e-3 * extrapolated.at("bdf2"));
  EXPECT_LT(gci.at("bdf2"), gci.at("backward_euler"));
  EXPECT_TRUE(fs::exists(out / "study.md"));
  EXPECT_TRUE(fs::exists(out / "levels.csv"));
  // The study's figures (scripts/report.py): each output against h, each family's curves.
  for (const char* png : {"study_theta_max_deg.png", "study_pressure_difference_max.png", "study_curves_bdf2.png",
                          "study_curves_backward_euler.png"}) {
    EXPECT_TRUE(fs::exists(out / "figures" / png)) << png;
    EXPECT_NE(read_text(out / "figures" / "README.md").find(std::string("`") + png + "`"), std::string::npos) << png;
  }

  // Resume: nothing is run again, the report is the same.
  const std::string before = read_text(out / "study.csv");
  const Result again = run_valvefsi({"study", study.string(), "--out", out.string()}, dir / "again");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("6 runs (6 already completed)"), std::string::npos) << again.out;
  EXPECT_EQ(read_text(out / "study.csv"), before);

  // Runs are matched by the case they ran, not by their folder's name (which a change of
  // the resolved-case text, e.g. a new key at its default, would change).
  const auto first_run = *fs::directory_iterator(out / "runs");
  fs::rename(first_run.path(), out / "runs" / "renamed_run");
  const Result renamed = run_valvefsi({"study", study.string(), "--out", out.string()}, dir / "renamed");
  ASSERT_EQ(renamed.exit_code, 0) << renamed.err;
  EXPECT_NE(renamed.out.find("6 runs (6 already completed)"), std::string::npos) << renamed.out;
  EXPECT_EQ(read_text(out / "study.csv"), before);
}

TEST(StudyCli, BadStudyFileNamesTheKey) {
  const fs::path dir = scratch();
  const fs::path study = dir / "bad.toml";
  std::ofstream(study) << "[study]\ncase = \"" << (kCasesDir / "tue_validation.toml").string() << "\"\n"
                       << "outputs = [\"theta_max_deg\"]\n[[family]]\nname = \"dt\"\nparameter = \"time.dt\"\n"
                       << "values = [0.001, 0.002]\n";
  const Result r = run_valvefsi({"study", study.string(), "--out", (dir / "out").string()}, dir / "run");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("key 'family[0].values': at least three levels"), std::string::npos) << r.err;
}

// Whole-curve differences at the times both levels have: a time of the coarse level alone (a
// located event at 0.13 s) would compare against the finer level interpolated linearly between
// 0.10 and 0.15 s, whose error (6e-4 on t²) is larger than the levels' difference (1e-3 t).
TEST(CurveDifference, ComparesOnlyAtTimesBothLevelsHave) {
  app::Curve coarse{{0.0, 0.1, 0.13, 0.2}, {}}, mid{{0.0, 0.05, 0.1, 0.15, 0.2}, {}};
  for (double t : coarse.t) coarse.v.push_back(t * t);
  for (double t : mid.t) mid.v.push_back(t * t + 1e-3 * t);
  EXPECT_NEAR(app::curve_difference(coarse, coarse, mid, {0.0, 0.2}), 2e-4, 1e-15);
  EXPECT_NEAR(app::curve_difference(coarse, coarse, mid, {0.0, 0.15}), 1e-4, 1e-15);  // the window's own times
  EXPECT_GT(std::abs(app::value_at(mid, 0.13) - 0.13 * 0.13), 6e-4);  // what interpolation would have put in
  EXPECT_TRUE(app::has_time(mid, 0.15 + 5e-11));
  EXPECT_FALSE(app::has_time(mid, 0.15 + 1e-9));
  EXPECT_EQ(app::curve_difference(coarse, coarse, mid, {0.12, 0.14}), 0.0);  // no shared time there
  // Levels without common times (adaptive steps): at the coarse times, interpolated.
  EXPECT_NEAR(app::interpolated_difference(coarse, coarse, mid, {0.12, 0.14}),
              std::abs(0.13 * 0.13 - app::value_at(mid, 0.13)), 1e-15);
}
