// Mesh motion by extension of boundary displacements: exactness on fields the discrete
// operator must reproduce, exact boundary kinematics, quality under a large rigid rotation
// of a disc, one factorization for many solves, and linearity of the mesh velocity.

#include "mesh/channel_cylinder.hpp"
#include "mesh/mesh_motion.hpp"
#include "mesh/quality.hpp"
#include "tests/support/square_mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

using namespace valvefsi::mesh;
using Eigen::Vector2d;
using Eigen::VectorXd;

namespace {

const std::vector<std::string> kSquareSides = {"bottom", "right", "top", "left"};

// Perturbed straight 8×8 square: interior nodes are not on a regular grid.
Mesh square() { return valvefsi::testsupport::rectangle_mesh(8, 8, 0, 0, 1, 1, 0.25); }

std::set<int> boundary_nodes(const Mesh& m) {
  std::set<int> b;
  for (const auto& f : m.facets) b.insert(f.begin(), f.end());
  return b;
}

// Nodal values of an affine displacement A X + b.
VectorXd affine_field(const Mesh& m, const Eigen::Matrix2d& A, const Vector2d& b) {
  VectorXd g(2 * m.num_nodes());
  for (int i = 0; i < m.num_nodes(); ++i) g.segment<2>(2 * i) = A * m.nodes[i] + b;
  return g;
}

// Max over interior nodes of |d - exact|.
double interior_error(const Mesh& m, const VectorXd& d, const VectorXd& exact) {
  const std::set<int> b = boundary_nodes(m);
  double e = 0;
  for (int i = 0; i < m.num_nodes(); ++i)
    if (!b.count(i)) e = std::max(e, (d.segment<2>(2 * i) - exact.segment<2>(2 * i)).norm());
  return e;
}

const char* model_name(MotionModel m) { return m == MotionModel::kLaplace ? "laplace" : "elastic"; }

// Coarse Schäfer–Turek channel: the disc plays the leaflet.
ChannelCylinderGeometry coarse_channel() {
  ChannelCylinderGeometry g;
  g.h_far = 0.04;
  g.h_cylinder = 0.008;
  g.h_wake = 0.03;
  return g;
}
const Mesh& channel() {
  static const Mesh m = mesh_channel_cylinder(coarse_channel());
  return m;
}
const Vector2d kCentre(0.2, 0.2);

}  // namespace

TEST(MeshMotion, AffineFieldReproducedWithConstantStiffness) {
  const Mesh m = square();
  Eigen::Matrix2d A;
  A << 0.03, -0.07, 0.05, 0.02;
  const VectorXd exact = affine_field(m, A, Vector2d(0.01, -0.02));
  for (MotionModel model : {MotionModel::kLaplace, MotionModel::kElasticity}) {
    MeshMotion mm(m, kSquareSides, {.model = model, .stiffening = 0.0});
    const VectorXd d = mm.solve(exact);
    const double e = interior_error(m, d, exact);
    std::printf("[ measure  ] %s, chi 0: affine field interior error %.2e\n", model_name(model), e);
    EXPECT_LT(e, 1e-12) << model_name(model);
  }
}

TEST(MeshMotion, RigidRotationOfWholeBoundaryIsAffineSoExactForLaplaceChi0) {
  // x -> c + R(X - c) is affine in X, so with constant stiffness P2 Laplace reproduces it
  // exactly even at 0.3 rad; with chi > 0 the stiffness jumps and it does not.
  const Mesh m = square();
  const double th = 0.3;
  Eigen::Matrix2d R;
  R << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
  const Vector2d c(0.5, 0.5);
  const VectorXd exact = affine_field(m, R - Eigen::Matrix2d::Identity(), c - R * c);
  MeshMotion flat(m, kSquareSides, {.stiffening = 0.0});
  EXPECT_LT(interior_error(m, flat.solve(exact), exact), 1e-12);
  MeshMotion stiff(m, kSquareSides, {.stiffening = 1.0});
  EXPECT_GT(interior_error(m, stiff.solve(exact), exact), 1e-6);
}

TEST(MeshMotion, TranslationReproducedForAnyStiffening) {
  const Mesh m = square();
  const VectorXd exact = affine_field(m, Eigen::Matrix2d::Zero(), Vector2d(0.013, -0.021));
  for (MotionModel model : {MotionModel::kLaplace, MotionModel::kElasticity})
    for (double chi : {0.0, 1.0, 2.0}) {
      MeshMotion mm(m, kSquareSides, {.model = model, .stiffening = chi});
      const double e = interior_error(m, mm.solve(exact), exact);
      EXPECT_LT(e, 1e-12) << model_name(model) << " chi " << chi;
    }
}

TEST(MeshMotion, StiffnessIsOneOnSmallestCellAndFallsWithArea) {
  const Mesh& m = channel();
  MeshMotion mm(m, {"cylinder"}, {.stiffening = 2.0});
  const auto& k = mm.cell_stiffness();
  EXPECT_DOUBLE_EQ(*std::max_element(k.begin(), k.end()), 1.0);
  EXPECT_LT(*std::min_element(k.begin(), k.end()), 1e-2);  // far cells are much larger
}

// Quality of the moved mesh for a rigid rotation of the disc, per stiffening exponent and
// angle; also checks the exact boundary kinematics on every solve.
struct DiscTable {
  std::vector<double> angles, chis;
  std::vector<std::vector<MotionQuality>> q;  // [chi][angle]
};
DiscTable rotate_disc(const Mesh& m, MotionModel model, const std::vector<double>& chis,
                      const std::vector<double>& angles) {
  const std::vector<int> disc = m.nodes_on(m.tag("cylinder"));
  DiscTable t{angles, chis, {}};
  for (double chi : chis) {
    MeshMotion mm(m, {"cylinder"}, {.model = model, .stiffening = chi});
    t.q.emplace_back();
    for (double th : angles) {
      const VectorXd d = mm.solve_rigid_rotation("cylinder", kCentre, th);
      const auto x = mm.positions(d);
      // Disc nodes land exactly on the rotated positions; every other boundary node stays.
      const Eigen::Matrix2d R = Eigen::Rotation2Dd(th).toRotationMatrix();
      double e_disc = 0;
      for (int i : disc) e_disc = std::max(e_disc, (x[i] - (kCentre + R * (m.nodes[i] - kCentre))).norm());
      EXPECT_LT(e_disc, 1e-14);
      for (int i : mm.fixed_nodes()) {
        EXPECT_EQ(d[2 * i], 0.0);
        EXPECT_EQ(d[2 * i + 1], 0.0);
        EXPECT_EQ(x[i], m.nodes[i]);
      }
      t.q.back().push_back(mm.quality_after(d));
    }
  }
  std::printf("[ measure  ] %s, %d nodes: min radius ratio, whole mesh / cells touching the disc"
              " (reference %.3f; 'x' = inverted)\n[ measure  ]   angle",
              model_name(model), m.num_nodes(), [&] {
                const auto q = cell_quality(m);
                return *std::min_element(q.begin(), q.end());
              }());
  for (double chi : chis) std::printf("      chi=%.0f     ", chi);
  std::printf("\n");
  for (std::size_t ia = 0; ia < angles.size(); ++ia) {
    std::printf("[ measure  ]   %.1f  ", angles[ia]);
    for (std::size_t ic = 0; ic < chis.size(); ++ic) {
      const MotionQuality& q = t.q[ic][ia];
      std::printf("  %.3f / %.3f%s", q.min_quality, q.min_quality_moving, q.inverted ? "x " : "  ");
    }
    std::printf("\n");
  }
  return t;
}

const std::vector<double> kAngles = {0.2, 0.4, 0.6, 0.8, 1.0, 1.2};
const std::vector<double> kChis = {0.0, 1.0, 2.0};
constexpr std::size_t kAt1Rad = 4;

TEST(MeshMotion, RotatingDiscElasticity) {
  const DiscTable t = rotate_disc(channel(), MotionModel::kElasticity, kChis, kAngles);
  // Stiffened pseudo-elasticity keeps every cell valid up to 1.2 rad (~69 degrees).
  for (std::size_t ic = 1; ic < kChis.size(); ++ic)
    for (std::size_t ia = 0; ia < kAngles.size(); ++ia)
      EXPECT_FALSE(t.q[ic][ia].inverted) << "chi " << kChis[ic] << " angle " << kAngles[ia] << ": "
                                         << t.q[ic][ia].message;
  EXPECT_TRUE(t.q[0][kAt1Rad].inverted || t.q[0][kAt1Rad].min_quality < 0.05);  // chi 0 fails
  EXPECT_GT(t.q[1][kAt1Rad].min_quality, t.q[0][kAt1Rad].min_quality);
  EXPECT_GT(t.q[1][kAt1Rad].min_quality_moving, t.q[0][kAt1Rad].min_quality_moving);
  EXPECT_GT(t.q[1].back().min_quality, 0.2);
}

TEST(MeshMotion, RotatingDiscLaplace) {
  const DiscTable t = rotate_disc(channel(), MotionModel::kLaplace, kChis, kAngles);
  // Component-wise Laplace shears the first ring of cells by ~2 sin(angle): with chi = 1 it
  // stays valid to 1.0 rad (curved P2 maps of the first ring invert near 1.2 rad).
  for (std::size_t ia = 0; ia <= kAt1Rad; ++ia)
    EXPECT_FALSE(t.q[1][ia].inverted) << "angle " << kAngles[ia] << ": " << t.q[1][ia].message;
  EXPECT_GT(t.q[1][kAt1Rad].min_quality, t.q[0][kAt1Rad].min_quality);
  EXPECT_GT(t.q[1][kAt1Rad].min_quality_moving, t.q[0][kAt1Rad].min_quality_moving);
}

TEST(MeshMotion, FactorizesOnceForManySolves) {
  const Mesh& m = channel();
  for (MotionModel model : {MotionModel::kLaplace, MotionModel::kElasticity}) {
    MeshMotion mm(m, {"cylinder"}, {.model = model});
    for (int k = 0; k < 10; ++k) mm.solve_rigid_rotation("cylinder", kCentre, 0.1 * k);
    const auto& s = mm.statistics();
    EXPECT_EQ(s.symbolic_analyses, 1);
    EXPECT_EQ(s.factorizations, 1);
    EXPECT_EQ(s.solves, model == MotionModel::kLaplace ? 20 : 10);  // one per component for Laplace
  }
}

TEST(MeshMotion, DiscreteMeshVelocityIsExtensionOfBoundaryVelocity) {
  const Mesh& m = channel();
  MeshMotion mm(m, {"cylinder"}, {.stiffening = 1.0});
  const Vector2d a(0.004, -0.003);
  auto g_at = [&](double t) {  // translation a sin(t) of the disc
    return mm.rigid_motion_data("cylinder", kCentre, 0.0, a * std::sin(t));
  };
  const double t = 0.7, dt = 0.01;
  const auto x1 = mm.positions(mm.solve(g_at(t)));
  const auto x0 = mm.positions(mm.solve(g_at(t - dt)));
  const VectorXd w_ext = mm.solve((g_at(t) - g_at(t - dt)) / dt);
  double e = 0, wmax = 0;
  for (int i = 0; i < m.num_nodes(); ++i) {
    const Vector2d w = (x1[i] - x0[i]) / dt;
    e = std::max(e, (w - w_ext.segment<2>(2 * i)).norm());
    wmax = std::max(wmax, w.norm());
  }
  std::printf("[ measure  ] mesh velocity: max |w| %.3e, max |w - E g'| %.2e\n", wmax, e);
  EXPECT_GT(wmax, 1e-3);
  EXPECT_LT(e, 1e-12);
}

TEST(MeshMotion, RotationRateDataIsDerivativeOfRotationData) {
  const Mesh& m = channel();
  MeshMotion mm(m, {"cylinder"});
  const double th = 0.8, h = 1e-6;
  const VectorXd fd = (mm.rigid_motion_data("cylinder", kCentre, th + h) -
                       mm.rigid_motion_data("cylinder", kCentre, th - h)) / (2 * h);
  EXPECT_LT((fd - mm.rigid_rotation_rate_data("cylinder", kCentre, th)).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(MeshMotion, RejectsUnknownGroupAndWrongSizes) {
  const Mesh m = square();
  EXPECT_THROW(MeshMotion(m, {"leaflet"}), std::out_of_range);
  MeshMotion mm(m, {"top"});
  EXPECT_THROW(mm.solve(VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(mm.rigid_motion_data("left", Vector2d::Zero(), 0.1), std::invalid_argument);
}

TEST(MeshMotion, DefaultChannelTimingAndQuality) {
  // The Schäfer–Turek defaults: ~20k nodes, h from 0.004 on the disc to 0.02 far away.
  const Mesh m = mesh_channel_cylinder(ChannelCylinderGeometry{});
  for (MotionModel model : {MotionModel::kLaplace, MotionModel::kElasticity}) {
    const auto t0 = std::chrono::steady_clock::now();
    MeshMotion mm(m, {"cylinder"}, {.model = model});
    const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto t1 = std::chrono::steady_clock::now();
    for (int k = 1; k <= 5; ++k) mm.solve_rigid_rotation("cylinder", kCentre, 0.1 * k);
    const double per = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() / 5;
    const auto& s = mm.statistics();
    std::printf("[ measure  ] %s %d nodes: setup %.3f s (assembly %.3f, symbolic %.3f, numeric %.3f),"
                " per solve %.4f s, LU nnz %.0f\n",
                model_name(model), m.num_nodes(), setup, mm.assembly_seconds(), s.symbolic_seconds,
                s.factor_seconds, per, s.lu_nonzeros);
    EXPECT_EQ(s.factorizations, 1);
  }
  const DiscTable t = rotate_disc(m, MotionModel::kElasticity, kChis, kAngles);
  for (std::size_t ia = 0; ia < kAngles.size(); ++ia) EXPECT_FALSE(t.q[1][ia].inverted);
  EXPECT_GT(t.q[1][kAt1Rad].min_quality, t.q[0][kAt1Rad].min_quality);
  rotate_disc(m, MotionModel::kLaplace, kChis, kAngles);
}
