// Remeshing on a lattice of angles (solver/remesh_lattice.hpp): a time-step family makes the
// same meshes, so the levels of a study differ by their time error and not by Gmsh's.

#include "solver/remesh_lattice.hpp"
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;
using valvefsi::solver::RemeshLattice;

namespace {
Eigen::VectorXd v(std::initializer_list<double> x) {
  Eigen::VectorXd r(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (double a : x) r[i++] = a;
  return r;
}
// The TU/e leaflet on a coarse mesh over its first opening (to 0.3 s) at Δt 5 and 2.5 ms with
// `sets`: per run, one column of remeshes.csv and the new meshes' node counts.
struct RemeshLog {
  std::vector<double> values, nodes;
};
std::vector<RemeshLog> remesh_logs(const fs::path& dir, const std::string& column, const std::vector<std::string>& sets) {
  std::vector<RemeshLog> logs;
  for (const char* dt : {"0.005", "0.0025"}) {
    const fs::path out = dir / dt;
    std::vector<std::string> all = {"mesh.size_scale=3", "time.end=0.3", std::string("time.dt=") + dt};
    all.insert(all.end(), sets.begin(), sets.end());
    const Result r = run_case(kCasesDir / "tue_validation.toml", out, all);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const History h = read_history(out, "remeshes.csv");
    RemeshLog log;
    for (const auto& row : h.rows) log.values.push_back(row[h.column(column)]), log.nodes.push_back(row[h.column("nodes_after")]);
    logs.push_back(log);
  }
  return logs;
}
}  // namespace

TEST(RemeshLattice, NewMeshesOnlyAtLatticeAnglesAndDueAStepAway) {
  const RemeshLattice off, lattice{0.05, {}};
  EXPECT_FALSE(off.due(v({1.0}), v({0.0})));
  EXPECT_EQ(off.mesh_at(v({0.123}), v({0.1}))[0], 0.123);
  EXPECT_FALSE(lattice.due(v({0.3 + 0.0499}), v({0.3})));
  EXPECT_TRUE(lattice.due(v({0.3 - 0.0501}), v({0.3})));
  EXPECT_NEAR(lattice.mesh_at(v({0.3 + 0.052}), v({0.3}))[0], 0.35, 1e-15);
  EXPECT_NEAR(lattice.mesh_at(v({0.3 + 0.131}), v({0.3}))[0], 0.45, 1e-15);
  // The quality forcing a remesh within half a step: one step on, the way the angle went.
  EXPECT_NEAR(lattice.mesh_at(v({0.3 - 0.01}), v({0.3}))[0], 0.25, 1e-15);
  // Two leaflets: each on its own lattice line.
  const Eigen::VectorXd two = lattice.mesh_at(v({0.3 + 0.06, 1.2 - 0.004}), v({0.3, 1.2}));
  EXPECT_NEAR(two[0], 0.35, 1e-15);
  EXPECT_NEAR(two[1], 1.2, 1e-15);
}

TEST(RemeshLattice, PointsComeFromTheOriginSoAMeshMadeOffTheLatticeReturnsToIt) {
  const RemeshLattice lattice{0.05, v({0.3})};
  // From a mesh made off the lattice (the fallback at the current angle, 0.337): back on it.
  EXPECT_EQ(lattice.mesh_at(v({0.39}), v({0.337}))[0], 0.3 + 0.05 * 2);
  EXPECT_EQ(lattice.mesh_at(v({0.36}), v({0.337}))[0], 0.3 + 0.05 * 1);
  // Forced by the quality within half a step of the mesh's lattice point: one step on.
  EXPECT_EQ(lattice.mesh_at(v({0.345}), v({0.3 + 0.05}))[0], 0.3 + 0.05 * 0);
  // Ten steps as one jump or as ten remeshes: the same bits (Gmsh's mesh may change with them).
  Eigen::VectorXd mesh = v({0.3});
  for (int k = 1; k <= 10; ++k) mesh = lattice.mesh_at(mesh + v({0.05 * 1.01}), mesh);
  EXPECT_EQ(mesh[0], lattice.mesh_at(v({0.3 + 0.5}), v({0.3}))[0]);
}

TEST(RemeshLattice, TwoTimeStepsOfTheValveCaseRemeshAtTheSameAnglesOntoTheSameMeshes) {
  // The TU/e leaflet on a coarse mesh over its first opening, Δt 5 and 2.5 ms, with the L2
  // projection: the same remeshes (angles on the 0.06 rad lattice, node counts).
  const auto logs = remesh_logs(scratch(), "theta [rad]",
                                {"mesh_motion.remesh_angle_step=0.06", "mesh_motion.transfer=\"projection\""});
  const std::vector<double>&a = logs[0].values, &b = logs[1].values;
  ASSERT_GE(a.size(), 2u);
  EXPECT_EQ(logs[0].nodes, logs[1].nodes);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k], b[k], 1e-12) << "remesh " << k;
    if (k > 0) {
      const double steps = (a[k] - a[k - 1]) / 0.06;
      EXPECT_NEAR(steps, std::round(steps), 1e-9) << "remesh " << k;
    }
  }
  std::printf("[ measured ] %zu remeshes at the same lattice angles for both Δt\n", a.size());
}

TEST(RemeshLattice, ARemeshTimeStepIsConsideredOnlyAtItsMultiples) {
  const RemeshLattice any{0.05, {}}, grid{0.05, {}, 0.01};
  EXPECT_TRUE(any.considered_at(0.0123, 0.001));
  EXPECT_EQ(any.horizon(0.001), 0.001);
  EXPECT_TRUE(grid.considered_at(0.03, 0.001));
  EXPECT_TRUE(grid.considered_at(0.001 * 30 * (1 + 1e-14), 0.001));  // a time summed from steps
  EXPECT_FALSE(grid.considered_at(0.031, 0.001));
  EXPECT_EQ(grid.horizon(0.001), 0.01);
}

TEST(RemeshLattice, WithARemeshTimeStepTwoTimeStepsRemeshAtTheSameTimes) {
  // The TU/e leaflet on a coarse mesh, Δt 5 and 2.5 ms: on the angle lattice alone the two
  // levels remesh up to a step apart (0.1225 and 0.12495 s at Δt 4.9 and 2.45 ms); with
  // mesh_motion.remesh_time_step = 0.01 s at the same times, each a multiple of 0.01 s, onto
  // the same meshes.
  const fs::path dir = scratch();
  const auto logs = remesh_logs(dir, "time [s]", {"mesh_motion.remesh_time_step=0.01", "output.fields_every=0"});
  const std::vector<std::vector<double>> times = {logs[0].values, logs[1].values}, nodes = {logs[0].nodes, logs[1].nodes};
  ASSERT_GE(times[0].size(), 3u);
  ASSERT_EQ(times[0].size(), times[1].size());
  EXPECT_EQ(nodes[0], nodes[1]);
  for (std::size_t k = 0; k < times[0].size(); ++k) {
    EXPECT_NEAR(times[0][k], times[1][k], 1e-12) << "remesh " << k;
    EXPECT_NEAR(times[0][k] / 0.01, std::round(times[0][k] / 0.01), 1e-9) << "remesh " << k;
  }
  std::printf("[ measured ] %zu remeshes at the same times for both Δt, the first at %.4f s\n", times[0].size(),
              times[0][0]);
  // The key's rules, each a one-line error naming it.
  const Result bad = run_case(kCasesDir / "tue_validation.toml", dir / "bad",
                              {"mesh.size_scale=3", "time.end=0.01", "mesh_motion.remesh_time_step=0.003"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("mesh_motion.remesh_time_step"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("multiple of time.dt"), std::string::npos) << bad.err;
}

TEST(RemeshLattice, AfterEachRemeshTheStepsOfAGradedGridReturnToTheTimeGrid) {
  // mesh_motion.remesh_grading = T = 0.01 s on the TU/e coarse case (Δt 5 ms, remeshes at
  // multiples of 0.01 s): the steps a remesh starts are those of the grid s_k = k² Δt² / (4T),
  // s the time since the remesh: 0.625 ms, 1.875 ms, then the 2.5 ms left to the 5 ms grid,
  // whole steps from there; the remeshes fall at the times of the run without it.
  const fs::path dir = scratch();
  const std::vector<std::string> base = {"mesh.size_scale=3", "time.end=0.3", "time.dt=0.005",
                                         "mesh_motion.remesh_time_step=0.01", "output.fields_every=0"};
  std::vector<std::string> graded = base;
  graded.push_back("mesh_motion.remesh_grading=0.01");
  ASSERT_EQ(run_case(kCasesDir / "tue_validation.toml", dir / "whole", base).exit_code, 0);
  const Result r = run_case(kCasesDir / "tue_validation.toml", dir / "graded", graded);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const History whole = read_history(dir / "whole", "remeshes.csv"), h = read_history(dir / "graded");
  const History remeshes = read_history(dir / "graded", "remeshes.csv");
  ASSERT_GE(remeshes.rows.size(), 3u);
  ASSERT_EQ(remeshes.rows.size(), whole.rows.size());
  for (std::size_t k = 0; k < whole.rows.size(); ++k)
    EXPECT_NEAR(remeshes.rows[k][remeshes.column("time [s]")], whole.rows[k][whole.column("time [s]")], 1e-12);
  const int t = h.column("time [s]"), dt = h.column("dt [s]"), remeshed = h.column("remeshed");
  int ramps = 0;
  for (std::size_t i = 0; i + 2 < h.rows.size(); ++i) {
    if (!(h.rows[i][remeshed] > 0)) continue;
    ++ramps;
    EXPECT_NEAR(h.rows[i][dt], 6.25e-4, 1e-15) << "row " << i;
    EXPECT_NEAR(h.rows[i + 1][dt], 1.875e-3, 1e-15) << "row " << i + 1;
    EXPECT_NEAR(h.rows[i + 2][dt], 2.5e-3, 1e-15) << "row " << i + 2;
    EXPECT_NEAR(h.rows[i + 2][t] / 0.005, std::round(h.rows[i + 2][t] / 0.005), 1e-9) << "row " << i + 2;
  }
  EXPECT_EQ(ramps, int(remeshes.rows.size()));
  const std::size_t whole_steps = read_history(dir / "whole").rows.size();
  EXPECT_EQ(h.rows.size(), whole_steps + 2 * remeshes.rows.size());
  // Back on the grid: the last row of the run and every 0.05 s of it are rows.
  std::set<long> times;
  for (const auto& row : h.rows) times.insert(std::lround(row[t] * 1e7));
  for (int k = 1; k <= 6; ++k) EXPECT_TRUE(times.count(std::lround(k * 0.05 * 1e7))) << "t = " << k * 0.05;
  std::printf("[ measured ] %d remeshes, %zu steps (whole steps: %zu), each remesh's steps 0.625, 1.875, 2.5 ms\n",
              ramps, h.rows.size(), whole_steps);
  // Only with fixed steps: a one-line error naming the key.
  const Result bad = run_case(kCasesDir / "tue_validation.toml", dir / "bad",
                              {"mesh.size_scale=3", "time.end=0.01", "mesh_motion.remesh_grading=0.01", "time.adaptive=true"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("mesh_motion.remesh_grading"), std::string::npos) << bad.err;
}

TEST(RemeshLattice, AMeshTheLatticeWouldFoldIsMadeAtTheCurrentAngleAndTheNextOnTheLatticeAgain) {
  // The long TU/e leaflet falls below the quality trigger 0.015 rad after its start (0.48 rad),
  // where the lattice's next angle, 0.54 rad, carried back to 0.495 rad folds a cell: that run
  // failed at step 29. Now that one mesh is made at the current angle.
  const fs::path out = scratch();
  const Result r = run_case(kCasesDir / "tue_validation_long_leaflet.toml", out, {"time.end=0.12"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const History h = read_history(out, "remeshes.csv");
  ASSERT_GE(h.rows.size(), 2u);
  const int angle = h.column("theta [rad]"), after = h.column("quality_after");
  const double steps0 = (h.rows[0][angle] - 0.48) / 0.06, steps1 = (h.rows[1][angle] - 0.48) / 0.06;
  std::printf("[ measured ] remeshes at %.6f rad (quality after %.3f) and %.6f rad (%.3f)\n", h.rows[0][angle],
              h.rows[0][after], h.rows[1][angle], h.rows[1][after]);
  EXPECT_GT(std::abs(steps0 - std::round(steps0)), 0.05) << "the first mesh off the lattice";
  EXPECT_GE(h.rows[0][after], 0.3);
  EXPECT_EQ(h.rows[1][angle], 0.48 + 0.06 * std::round(steps1)) << "the next one on it, bit for bit";
  EXPECT_EQ(json_number(read_text(out / "summary.json"), "off_lattice_remeshes"), 1.0);
}
