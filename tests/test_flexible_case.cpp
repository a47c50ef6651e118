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
