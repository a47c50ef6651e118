// Remeshing on a lattice of angles (solver/remesh_lattice.hpp): a time-step family makes the
// same meshes, so the levels of a study differ by their time error and not by Gmsh's.

#include "solver/remesh_lattice.hpp"
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
}  // namespace

TEST(RemeshLattice, NewMeshesOnlyAtLatticeAnglesAndDueAStepAway) {
  const RemeshLattice off, lattice{0.05};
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

TEST(RemeshLattice, TwoTimeStepsOfTheValveCaseRemeshAtTheSameAnglesOntoTheSameMeshes) {
  // The TU/e leaflet on a coarse mesh over its first opening, Δt 5 and 2.5 ms, with the L2
  // projection: the same remeshes (angles on the 0.06 rad lattice, node counts).
  const fs::path dir = scratch();
  std::vector<std::vector<double>> angles, nodes;
  for (const char* dt : {"0.005", "0.0025"}) {
    const fs::path out = dir / dt;
    const Result r = run_case(kCasesDir / "tue_validation.toml", out,
                              {"mesh.size_scale=3", "time.end=0.3", std::string("time.dt=") + dt,
                               "mesh_motion.remesh_angle_step=0.06", "mesh_motion.transfer=\"projection\""});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const History h = read_history(out, "remeshes.csv");
    std::vector<double> a, n;
    for (const auto& row : h.rows) a.push_back(row[h.column("theta [rad]")]), n.push_back(row[h.column("nodes_after")]);
    angles.push_back(a), nodes.push_back(n);
  }
  ASSERT_GE(angles[0].size(), 2u);
  EXPECT_EQ(nodes[0], nodes[1]);
  ASSERT_EQ(angles[0].size(), angles[1].size());
  for (std::size_t k = 0; k < angles[0].size(); ++k) {
    EXPECT_NEAR(angles[0][k], angles[1][k], 1e-12) << "remesh " << k;
    if (k > 0) {
      const double steps = (angles[0][k] - angles[0][k - 1]) / 0.06;
      EXPECT_NEAR(steps, std::round(steps), 1e-9) << "remesh " << k;
    }
  }
  std::printf("[ measured ] %zu remeshes at the same lattice angles for both Δt\n", angles[0].size());
}
