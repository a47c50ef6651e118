// The bileaflet-valve case through the valvefsi program: bileaflet_2d_straight on a coarse
// mesh for 5 steps of the systolic inflow writes the summary, and the two leaflets open
// together (mirror images: the mesh is not exactly symmetric, so to 0.05°).
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;

TEST(BileafletCase, StraightCaseRunsAndBothLeafletsOpenAlike) {
  const fs::path out = scratch();
  const Result r = run_case(kCasesDir / "bileaflet_2d_straight.toml", out, {"mesh.size_scale=2", "time.end=0.005"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Summary s(out);
  EXPECT_EQ(s.string("status"), "completed");
  EXPECT_EQ(s.number("steps"), 5);
  EXPECT_GT(s.number("phi_upper_max_deg"), 26.0);  // opening from the URDF's 26°
  EXPECT_NEAR(s.number("phi_upper_max_deg"), s.number("phi_lower_max_deg"), 0.05);
  EXPECT_EQ(s.number("contact_active_steps"), 0);
  EXPECT_GT(s.number("stroke_volume_ml"), 0);
  for (const char* key : {"eoa_continuity_cm2", "eoa_gorlin_cm2", "dp_mean_forward_mmHg", "dp_max_mmHg",
                          "closing_volume_ml", "leakage_volume_ml", "regurgitation_percent", "dofs", "newton_iterations",
                          "newton_backtracks", "newton_fresh_retries", "factorizations", "wall_seconds"})
    EXPECT_TRUE(std::isfinite(s.number(key))) << key;
  const History h = read_history(out);
  ASSERT_EQ(h.rows.size(), 5u);
  const int q0 = h.column("q0 [rad]"), q1 = h.column("q1 [rad]");
  for (const auto& row : h.rows) EXPECT_NEAR(row[q0] + row[q1], M_PI, 1e-3);  // θ_lower = π − φ_lower
}
