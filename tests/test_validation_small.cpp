// Reduced Schäfer-Turek (1996) validation through the valvefsi program: the shipped cases
// on coarse meshes (--set), each run well under a minute on one core. The bounds are looser
// than the benchmark ranges; each was set from a measured value (in the comment) with margin,
// tight enough that a wrong sign, a factor 2 or a missing term fails. The full-resolution
// checks are in validation/.
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;

namespace {

// Measured value, printed so the test log shows the numbers.
double show(const char* what, double v, double ref = NAN) {
  if (std::isfinite(ref))
    std::printf("[ measured ] %-40s %.10g  (reference %.10g, rel. error %+.3f %%)\n", what, v, ref,
                100 * (v - ref) / ref);
  else
    std::printf("[ measured ] %-40s %.10g\n", what, v);
  std::fflush(stdout);
  return v;
}

void expect_rel(double v, double ref, double tol, const char* what) {
  EXPECT_LE(std::abs(v - ref), tol * std::abs(ref)) << what << " = " << v << ", reference " << ref << " +- "
                                                     << 100 * tol << " %";
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// 8 362 unknowns (h_far 0.05, h_cylinder 0.006 = D/17, h_wake 0.025) for the unsteady cases.
std::vector<std::string> unsteady_mesh() { return mesh_sets(0.05, 0.006, 0.025); }

Summary run_ok(const char* case_name, const fs::path& out, const std::vector<std::string>& sets) {
  const Result r = run_case(kCasesDir / (std::string(case_name) + ".toml"), out, sets);
  std::printf("[ measured ] %s: exit %d, %.1f s wall\n", case_name, r.exit_code, r.seconds);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  Summary s(out);
  EXPECT_EQ(s.string("status"), "completed") << s.text;
  show("dofs", s.number("dofs"));
  return s;
}

}  // namespace

TEST(ValidationSmall, Cylinder2D1SteadyCoarse) {
  // 13 255 unknowns (h_far 0.04, h_cylinder 0.004, h_wake 0.02).
  // Measured: c_D 5.580005 (+0.009 %), c_L 0.0104003 (-2.1 %), dp 0.1175088 (-0.009 %), 5 Newton its.
  const Summary s = run_ok("cylinder_2d1", scratch(), mesh_sets(0.04, 0.004, 0.02));
  const double n = s.number("dofs");
  EXPECT_GE(n, 10000);
  EXPECT_LE(n, 15000);
  expect_rel(show("c_D", s.number("drag_coefficient"), 5.57953523384), 5.57953523384, 0.005, "c_D");
  expect_rel(show("c_L", s.number("lift_coefficient"), 0.010618948146), 0.010618948146, 0.10, "c_L");
  expect_rel(show("dp", s.number("pressure_difference"), 0.11752016697), 0.11752016697, 0.01, "dp");
  EXPECT_LE(show("newton_iterations", s.number("newton_iterations")), 6);
  EXPECT_GE(s.number("newton_iterations"), 2);  // a Newton solve, not a Stokes one
}

TEST(ValidationSmall, Cylinder2D3SineInflowBdf2AndBackwardEuler) {
  // dt = 0.02 (400 steps), the case's BDF2 and modified Newton, full interval [0, 8].
  // Measured: c_D,max 2.95302 at t 3.94 (+0.07 %), c_L,max 0.41109 at t 5.90 (-14 %: the lift
  // peak is under-resolved at this dt and mesh), dp(8) -0.111695 (+0.09 %).
  const fs::path dir = scratch();
  const Summary b = run_ok("cylinder_2d3", dir / "bdf2", concat(unsteady_mesh(), {"time.dt=0.02"}));
  EXPECT_EQ(b.number("steps"), 400);
  EXPECT_EQ(b.number("step_cuts"), 0);
  EXPECT_NEAR(b.number("end_time"), 8.0, 1e-9);
  const double cd = show("c_D,max", b.number("drag_coefficient_max"), 2.950921575);
  const double t_cd = show("t(c_D,max)", b.number("t_drag_coefficient_max"), 3.93625);
  const double cl = show("c_L,max", b.number("lift_coefficient_max"), 0.47795);
  const double t_cl = show("t(c_L,max)", b.number("t_lift_coefficient_max"), 5.693125);
  const double dp = show("dp(t = 8)", b.number("pressure_difference_final"), -0.1116);
  expect_rel(cd, 2.950921575, 0.02, "c_D,max");
  EXPECT_NEAR(t_cd, 3.93625, 0.1);
  expect_rel(cl, 0.47795, 0.25, "c_L,max");  // measured -14 %
  EXPECT_NEAR(t_cl, 5.693125, 0.3);           // measured +0.21 s
  expect_rel(dp, -0.1116, 0.03, "dp(8)");     // measured +0.09 %
  // The last row of history.csv is the summary's final state.
  const History h = read_history(dir / "bdf2");
  ASSERT_EQ(h.rows.size(), 400u);
  EXPECT_NEAR(h.rows.back()[h.column("time [s]")], 8.0, 1e-9);
  EXPECT_NEAR(h.rows.back()[h.column("pressure_difference [Pa]")], dp, 1e-9 * std::abs(dp));

  // Backward Euler, same mesh and dt: first order, its numerical damping suppresses the
  // shedding that produces the lift peak (measured c_L,max 0.00115 at t 0.92), while the
  // inertia-dominated drag peak is unaffected (measured 2.95316 at t 3.94).
  const Summary e = run_ok("cylinder_2d3", dir / "backward_euler",
                           concat(unsteady_mesh(), {"time.dt=0.02", "time.scheme=backward_euler"}));
  const double cl_be = show("backward Euler c_L,max", e.number("lift_coefficient_max"), 0.47795);
  const double cd_be = show("backward Euler c_D,max", e.number("drag_coefficient_max"), 2.950921575);
  EXPECT_GT(std::abs(cl_be - 0.47795), std::abs(cl - 0.47795));
  EXPECT_LT(cl_be, 0.5 * cl);
  expect_rel(cd_be, 2.950921575, 0.02, "backward Euler c_D,max");
}

TEST(ValidationSmall, Cylinder2D2SheddingShortRun) {
  // Impulsive start at Re 100, dt = 0.01 to t = 6: shedding develops by t ~ 3, and the
  // summary's period statistics use the second half of the run (t in [3, 6]).
  // Measured: St 0.29604, over the last period c_L,max 0.93375 and c_D,max 3.20749.
  const Summary s = run_ok("cylinder_2d2", scratch(), concat(unsteady_mesh(), {"time.dt=0.01", "time.end=6"}));
  EXPECT_EQ(s.number("steps"), 600);
  ASSERT_TRUE(json_number(s.text, "strouhal_number").has_value()) << "no periodic shedding:\n" << s.text;
  const double st = show("Strouhal number", s.number("strouhal_number"), 0.3);
  const double cl = show("c_L,max (last period)", s.number("lift_coefficient_max_last_period"), 1.0);
  const double cd = show("c_D,max (last period)", s.number("drag_coefficient_max_last_period"), 3.23);
  show("lift period [s]", s.number("lift_period"));
  EXPECT_GE(st, 0.27);  // reference 0.295-0.305
  EXPECT_LE(st, 0.32);
  expect_rel(cl, 1.0, 0.15, "c_L,max last period");  // reference 0.99-1.01; measured -6.6 %
  expect_rel(cd, 3.23, 0.03, "c_D,max last period");  // reference 3.22-3.24; measured -0.7 %
}
