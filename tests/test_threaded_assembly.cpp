// The element assembly on several threads (fem/cell_partition): every node owned by one
// thread, every cell visited, and the Navier–Stokes residual and Jacobian the same to the last
// bit on 1, 2 and 3 threads, on meshes (triangles, tetrahedra) whose cells are numbered at random.

#include "fem/cell_partition.hpp"
#include "fem/solve_failure.hpp"
#include "fem/threads.hpp"
#include "mesh/tet_mesh.hpp"
#include "physics/navier_stokes_3d.hpp"
#include "support/flow_problem.hpp"
#include "support/square_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

using namespace valvefsi;

namespace {

// A curved 24 × 20 mesh (960 cells) with its cells in random order.
mesh::Mesh shuffled_mesh() {
  mesh::Mesh m = testsupport::rectangle_mesh(24, 20, 0, 0, 2, 1, 0.2);
  std::mt19937 gen(11);
  std::shuffle(m.cells.begin(), m.cells.end(), gen);
  return m;
}

struct Sums {
  Eigen::VectorXd F;
  std::vector<double> J;
};

// A transient, moving-mesh, SUPG assembly at a random state on `threads` threads.
Sums assemble_on(int threads) {
  testsupport::FlowProblem fp(shuffled_mesh(), {1.2, 0.003, /*streamline_stabilisation=*/true});
  const int n = fp.layout.total();
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> uni(-1, 1);
  Eigen::VectorXd x(n), xn(n), xnn(n), w(2 * fp.mesh.num_nodes());
  for (int i = 0; i < n; ++i) x[i] = uni(gen), xn[i] = uni(gen), xnn[i] = uni(gen);
  for (int i = 0; i < w.size(); ++i) w[i] = 0.1 * uni(gen);
  physics::TimeLevels tl;
  tl.steady = false, tl.dt = 0.01, tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, 0.01, 0.008);
  tl.previous = &xn, tl.before_previous = &xnn;
  fp.ns.set_time_levels(tl);
  fp.ns.set_mesh_velocity(&w);
  fem::set_thread_count(threads);
  Sums s{Eigen::VectorXd::Zero(n), {}};
  fp.J.set_zero();
  fp.ns.add(x, s.F, &fp.J);
  s.J = fp.J.values();
  fem::set_thread_count(0);
  return s;
}

}  // namespace

TEST(CellPartition, EveryNodeHasOneOwnerAndEveryCellIsVisited) {
  const mesh::Mesh m = shuffled_mesh();
  for (int parts : {1, 2, 3, 5}) {
    SCOPED_TRACE("parts " + std::to_string(parts));
    const fem::CellPartition p(m.cells, m.nodes, parts);
    ASSERT_EQ(p.parts(), parts);
    std::vector<int> owners(m.num_nodes(), 0), visits(m.num_cells(), 0);
    // A node is owned once in every cell that has it: count it per (cell, node) pair.
    std::vector<int> owned_pairs(m.num_cells() * 6, 0);
    for (int t = 0; t < parts; ++t) {
      const auto cells = p.cells(t);
      const auto owned = p.owned(t);
      ASSERT_TRUE(std::is_sorted(cells.begin(), cells.end()));
      for (std::size_t i = 0; i < cells.size(); ++i) {
        ++visits[cells[i]];
        EXPECT_NE(owned[i], 0u);
        for (int a = 0; a < 6; ++a)
          if (owned[i] >> a & 1u) ++owned_pairs[cells[i] * 6 + a];
      }
    }
    int shared = 0;
    for (int c = 0; c < m.num_cells(); ++c) {
      EXPECT_GE(visits[c], 1) << "cell " << c;
      shared += visits[c] > 1;
      for (int a = 0; a < 6; ++a) EXPECT_EQ(owned_pairs[c * 6 + a], 1) << "cell " << c << " node " << a;
    }
    EXPECT_EQ(shared, p.shared_cells());
    // Slabs: the border is a line of cells across the mesh, not a scatter.
    if (parts > 1) {
      EXPECT_LE(p.shared_cells(), 3 * (parts - 1) * 2 * 24) << "cells integrated twice";
    }
    std::printf("[ measured ] %d parts: %d of %d cells on a border\n", parts, p.shared_cells(), m.num_cells());
  }
}

TEST(ThreadedAssembly, NavierStokesSumsAreBitIdenticalOnOneTwoAndThreeThreads) {
  const Sums one = assemble_on(1);
  ASSERT_GT(one.F.norm(), 0);
  for (int threads : {2, 3}) {
    const Sums many = assemble_on(threads);
    EXPECT_EQ(std::memcmp(one.F.data(), many.F.data(), sizeof(double) * one.F.size()), 0)
        << "residual on " << threads << " threads, max |difference| " << (one.F - many.F).cwiseAbs().maxCoeff();
    EXPECT_TRUE(one.J == many.J) << "Jacobian on " << threads << " threads";
  }
}

TEST(ThreadedAssembly, AnInvertedCellIsReportedAsOnOneThread) {
  testsupport::FlowProblem fp(shuffled_mesh(), {1.0, 0.01});
  // Fold two cells far apart (on different threads' sides): the lower one is named.
  const auto fold = [&](int c) { std::swap(fp.mesh.cells[c][1], fp.mesh.cells[c][2]); };
  int left = -1, right = -1;
  for (int c = 0; c < fp.mesh.num_cells(); ++c) {
    const double x = fp.mesh.nodes[fp.mesh.cells[c][0]].x();
    if (x < 0.3 && left < 0 && c > 100) left = c;
    if (x > 1.7 && right < 0 && c > 100) right = c;
  }
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  fold(left), fold(right);
  const int first = std::min(left, right);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(fp.layout.total()), F = x;
  for (int threads : {1, 2}) {
    fem::set_thread_count(threads);
    try {
      fp.ns.add(x, F, nullptr);
      ADD_FAILURE() << "no failure on " << threads << " threads";
    } catch (const fem::SolveFailure& e) {
      EXPECT_NE(std::string(e.what()).find("cell " + std::to_string(first) + " "), std::string::npos)
          << threads << " threads: " << e.what();
    }
  }
  fem::set_thread_count(0);
}

// The same on tetrahedra: a transient Navier–Stokes residual and Jacobian on a box of 1 296
// cells, numbered at random, at a random state.
namespace {
Sums assemble_3d_on(int threads) {
  mesh::TetMesh m = mesh::box_tet_mesh({0, 0, 0}, {2, 1, 1}, {6, 6, 6});
  std::mt19937 gen(5);
  std::shuffle(m.cells.begin(), m.cells.end(), gen);
  fem::BlockLayout layout;
  const physics::TaylorHoodSpace3 space(m, layout);
  physics::NavierStokes3 ns(space, {1.2, 0.003});
  std::vector<std::vector<int>> groups;
  ns.add_couplings(groups);
  fem::CscMatrix J = fem::CscMatrix::from_couplings(layout.total(), groups);
  const int n = layout.total();
  std::uniform_real_distribution<double> uni(-1, 1);
  Eigen::VectorXd x(n), xn(n), xnn(n);
  for (int i = 0; i < n; ++i) x[i] = uni(gen), xn[i] = uni(gen), xnn[i] = uni(gen);
  physics::TimeLevels tl;
  tl.steady = false, tl.dt = 0.01, tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, 0.01, 0.008);
  tl.previous = &xn, tl.before_previous = &xnn;
  ns.set_time_levels(tl);
  fem::set_thread_count(threads);
  Sums s{Eigen::VectorXd::Zero(n), {}};
  J.set_zero();
  ns.add(x, s.F, &J);
  s.J = J.values();
  fem::set_thread_count(0);
  return s;
}
}  // namespace

TEST(ThreadedAssembly, NavierStokes3dSumsAreBitIdenticalOnOneTwoAndThreeThreads) {
  const Sums one = assemble_3d_on(1);
  ASSERT_GT(one.F.norm(), 0);
  for (int threads : {2, 3}) {
    const Sums many = assemble_3d_on(threads);
    EXPECT_EQ(std::memcmp(one.F.data(), many.F.data(), sizeof(double) * one.F.size()), 0)
        << "residual on " << threads << " threads, max |difference| " << (one.F - many.F).cwiseAbs().maxCoeff();
    EXPECT_TRUE(one.J == many.J) << "Jacobian on " << threads << " threads";
  }
}
