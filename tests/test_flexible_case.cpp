// The flexible-leaflet case through the valvefsi program: flexible_leaflet_ch11 on a coarse
// mesh for 5 steps writes the summary keys, the per-step tip history and the leaflet shape.
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;

TEST(FlexibleCase, Ch11RunWritesSummaryHistoryAndShape) {
  const fs::path out = scratch();
  const Result r = run_case(kCasesDir / "flexible_leaflet_ch11.toml", out, {"mesh.size_scale=2", "time.end=0.005"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Summary s(out);
  EXPECT_EQ(s.string("status"), "completed");
  EXPECT_EQ(s.number("steps"), 5);
  EXPECT_EQ(s.number("segments"), 10);
  for (const char* key : {"tip_x_max", "tip_y_min", "dofs", "newton_iterations", "factorizations", "wall_seconds",
                          "wss_ventricular_avg_max", "wss_aortic_avg_max"})
    EXPECT_TRUE(std::isfinite(s.number(key))) << key;
  // The leaflet hangs from (0.04, 0.02), 15 mm long: its tip starts at (0.04, 0.005) and the
  // systolic flow pushes it downstream.
  EXPECT_GT(s.number("tip_x_max"), 0.04);
  EXPECT_NEAR(s.number("tip_y_min"), 0.005, 1e-4);
  const History h = read_history(out);
  EXPECT_EQ(h.rows.size(), 5u);
  const History shape = read_history(out, "shape.csv");
  ASSERT_EQ(shape.rows.size(), 6u);  // t = 0 and every step
  ASSERT_EQ(shape.columns.size(), 2u + 2 * 11);
  EXPECT_DOUBLE_EQ(shape.rows[0][2], 0.04);  // x0 = the hinge
  EXPECT_NEAR(shape.rows[0].back(), 0.005, 1e-12);  // y of the tip at rest
}

TEST(FlexibleCase, RestartContinuesToTheSameResultAsAStraightRun) {
  // Full Newton: with the modified one the restarted run refactorizes where the straight run
  // reused an older factorization, converging to the same tolerance by another path.
  const std::vector<std::string> base = {"mesh.size_scale=2", "output.checkpoint_every=2", "newton.reuse_factorization=false"};
  const fs::path straight = scratch("straight"), split = scratch("split");
  auto sets = base;
  sets.push_back("time.end=0.008");
  ASSERT_EQ(run_case(kCasesDir / "flexible_leaflet_ch11.toml", straight, sets).exit_code, 0);
  sets = base;
  sets.push_back("time.end=0.005");  // stops after step 5; the last checkpoint is at step 5
  ASSERT_EQ(run_case(kCasesDir / "flexible_leaflet_ch11.toml", split, sets).exit_code, 0);
  sets = base;
  sets.push_back("time.end=0.008");
  const Result r = run_case(kCasesDir / "flexible_leaflet_ch11.toml", split, sets, true);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const History a = read_history(straight), b = read_history(split);
  // The same steps to 1e-10 (relative): the checkpoint holds the beam's history and the mesh
  // in use, and full Newton's iterates depend on nothing else.
  ASSERT_EQ(a.rows.size(), 8u);
  ASSERT_EQ(b.rows.size(), 8u);
  const int residual = a.column("residual_norm");
  double worst = 0;
  for (std::size_t k = 0; k < 8; ++k)
    for (std::size_t c = 0; c < a.columns.size(); ++c)
      if (int(c) != residual) {
        const double va = a.rows[k][c], vb = b.rows[k][c], tol = 1e-10 * std::abs(va) + 1e-300;
        worst = std::max(worst, std::abs(va - vb) / (std::abs(va) + 1e-300));
        EXPECT_NEAR(va, vb, tol) << "step " << k + 1 << ", " << a.columns[c];
      }
  std::printf("[ measured ] flexible restart: largest relative difference from the straight run %.2e\n", worst);
  const History sa = read_history(straight, "shape.csv"), sb = read_history(split, "shape.csv");
  ASSERT_EQ(sa.rows.size(), sb.rows.size());
  for (std::size_t k = 0; k < sa.rows.size(); ++k)
    for (std::size_t c = 0; c < sa.columns.size(); ++c) EXPECT_NEAR(sa.rows[k][c], sb.rows[k][c], 1e-12);
  EXPECT_EQ(Summary(straight).number("newton_iterations"), Summary(split).number("newton_iterations"));
}

// Rigid leaflets get the same wall shear stress output: four history columns, the summary
// keys and the distributions along both faces at chosen times.
TEST(FlexibleCase, RigidLeafletRunWritesWallShearStressToo) {
  const fs::path out = scratch();
  const Result r = run_case(kCasesDir / "aortic_rigid_ch7_blood.toml", out,
                            {"mesh.size_scale=3", "time.end=0.0049", "output.wss_profile_times=[0.002]"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const History h = read_history(out);
  const double v = h.rows.at(1).at(h.column("wss_ventricular_avg [Pa]")), a = h.rows.at(1).at(h.column("wss_aortic_avg [Pa]"));
  std::printf("[ measured ] step 2: face-averaged wss ventricular %.4g Pa, aortic %.4g Pa\n", v, a);
  EXPECT_GT(v, 0);
  EXPECT_GT(a, 0);
  EXPECT_NEAR(Summary(out).number("wss_ventricular_avg_max"), std::max(v, h.rows[0][h.column("wss_ventricular_avg [Pa]")]), 1e-9);
  const History p = read_history(out, "wss_profiles.csv");
  ASSERT_GT(p.rows.size(), 20u);
  for (const auto& row : p.rows) EXPECT_EQ(row[0], 1);  // written once, at the first step after 2 ms
}

TEST(FlexibleCase, ClosureCaseDrivesTheFlowByPressureAndReportsContactAndIndices) {
  // flexible_leaflet_closure: a pressure inlet, [contact] against the walls and [indices];
  // 6 steps on a coarse mesh, where the pressure has started the flow through the valve.
  const fs::path out = scratch();
  const Result r = run_case(kCasesDir / "flexible_leaflet_closure.toml", out, {"mesh.size_scale=2", "time.end=0.006"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Summary s(out);
  EXPECT_EQ(s.string("status"), "completed");
  EXPECT_EQ(s.number("contact_active_steps"), 0);  // the valve opens from its 0.26 mm gap
  EXPECT_EQ(s.number("indices_depth_m"), 0.02);
  // Forward flow from the first step: a positive stroke volume, and EOA = SV / VTI > 0.
  EXPECT_GT(s.number("stroke_volume_ml"), 0);
  EXPECT_GT(s.number("eoa_continuity_cm2"), 0);
  EXPECT_TRUE(std::isfinite(s.number("dp_max_mmHg")));
  EXPECT_EQ(s.number("closure_time_s"), -1);  // still open
  const History h = read_history(out);
  ASSERT_EQ(h.rows.size(), 6u);
  const int u = h.column("inflow_velocity [m/s]"), gap = h.column("contact_gap_min [m]");
  EXPECT_GT(h.rows.back()[u], h.rows.front()[u]);  // the pressure accelerates the flow
  EXPECT_GT(h.rows.back()[u], 0);
  for (const auto& row : h.rows) EXPECT_GT(row[gap], -1e-9);  // never closer than min_gap
  EXPECT_TRUE(fs::exists(out / "indices.md"));
}

TEST(FlexibleCase, RigidLeafletRunReportsTheIndicesToo) {
  // [indices] on a rigid-leaflet case (added by --set): the same summary keys. The stroke
  // volume is the forward flow's integral, so it lies between the trapezoid of the plug
  // inflow U(t) h over the steps (the inlet's corner nodes are the walls', u = 0, which
  // takes a little off) and 90 % of it.
  const fs::path out = scratch();
  const Result r = run_case(kCasesDir / "aortic_rigid_ch7_blood.toml", out,
                            {"mesh.size_scale=3", "time.end=0.0098", "indices.depth=0.02", "indices.orifice_point=[0.1, 0.01]"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Summary s(out);
  const History h = read_history(out);
  const int t = h.column("time [s]"), u = h.column("inflow_velocity [m/s]");
  double sv = 0;  // [m³] over the steps, with the channel height 0.02 m and depth 0.02 m
  for (std::size_t k = 1; k < h.rows.size(); ++k)
    sv += 0.5 * (h.rows[k][u] + h.rows[k - 1][u]) * 0.02 * 0.02 * (h.rows[k][t] - h.rows[k - 1][t]);
  std::printf("[ measured ] stroke volume %.6g ml, plug trapezoid %.6g ml\n", s.number("stroke_volume_ml"), sv * 1e6);
  EXPECT_LE(s.number("stroke_volume_ml"), sv * 1e6 * (1 + 1e-9));
  EXPECT_GT(s.number("stroke_volume_ml"), 0.9 * sv * 1e6);
  EXPECT_GT(s.number("eoa_continuity_cm2"), 0);
  EXPECT_GT(s.number("eoa_gorlin_cm2"), 0);
  EXPECT_EQ(s.number("closing_volume_ml"), 0);  // forward flow only so far
  EXPECT_TRUE(fs::exists(out / "indices.md"));
}
