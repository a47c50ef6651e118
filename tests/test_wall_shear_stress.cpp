// Wall shear stress on the leaflet's faces, against fields whose stress is known exactly: a
// linear (uniform-strain) and a quadratic velocity field, which P2 represents exactly, on the
// valve channel with a straight and with a curved (segment-chain) leaflet. The faces are
// classified by the chain's geometry; the analytic shear uses each face's exact normal.
#include "mesh/valve_channel.hpp"
#include "physics/wall_shear_stress.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace valvefsi;
using Eigen::Vector2d;

namespace {
constexpr double kMu = 0.004;

// ∇u of the test field at x (u = (a y + b x + q y², c x − b y)).
Eigen::Matrix2d gradient(const Vector2d& x) {
  const double a = 3.0, b = 1.5, c = -2.0, q = 40.0;
  Eigen::Matrix2d g;
  g << b, a + 2 * q * x[1], c, -b;
  return g;
}

void check(const mesh::ValveChannelGeometry& g, const char* name) {
  const mesh::Mesh m = mesh::mesh_valve_channel(g);
  fem::BlockLayout layout;
  physics::TaylorHoodSpace space(m, layout);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(layout.total());
  for (int i = 0; i < m.num_nodes(); ++i) {
    const Vector2d p = m.nodes[i];
    x[space.velocity(i, 0)] = 3.0 * p[1] + 1.5 * p[0] + 40.0 * p[1] * p[1];
    x[space.velocity(i, 1)] = -2.0 * p[0] - 1.5 * p[1];
  }
  const auto joints = mesh::leaflet_joints(g);
  const physics::WallShearStress wss(space, "leaflet", kMu);
  const auto samples = wss.samples(x, physics::segment_chain_faces(joints, g.leaflet_thickness));
  double worst = 0, scale = 0, along_max = 0;
  int faces[2] = {0, 0};
  for (const auto& s : samples) {
    if (s.where.face == physics::LeafletFace::Neither) continue;
    // The exact normal of the face the point is on (segment by arc length).
    const int N = int(joints.size()) - 1;
    const double dl = g.leaflet_length / N;
    const int i = std::min(N - 1, int(s.where.s / dl));
    const Vector2d d = (joints[i + 1] - joints[i]).normalized(), n(-d[1], d[0]);
    const Eigen::Matrix2d G = gradient(s.x);
    const Vector2d tau = kMu * (G + G.transpose()) * n;
    const double exact = (tau - tau.dot(n) * n).norm();
    worst = std::max(worst, std::abs(s.wss - exact));
    scale = std::max(scale, exact);
    along_max = std::max(along_max, s.where.s);
    ++faces[s.where.face == physics::LeafletFace::Aortic];
  }
  const auto sum = physics::WallShearStress::summarise(samples);
  std::printf("[ measured ] %s: %d ventricular and %d aortic samples, max |wss - exact| = %.2e Pa (of %.3f); face "
              "lengths %.6f / %.6f m\n",
              name, faces[0], faces[1], worst, scale, sum.ventricular.length, sum.aortic.length);
  EXPECT_LT(worst, 1e-10 * scale);
  EXPECT_GT(faces[0], 30);
  EXPECT_GT(faces[1], 30);
  // Each face spans the leaflet from 0.6 t off the hinge to the tip.
  EXPECT_NEAR(sum.ventricular.length + sum.aortic.length, 2 * g.leaflet_length, 0.1 * g.leaflet_length);
  EXPECT_GT(along_max, 0.95 * g.leaflet_length);
}
}  // namespace

TEST(WallShearStress, ExactOnBothFacesOfAStraightLeaflet) {
  mesh::ValveChannelGeometry g;
  g.leaflet_length = 0.02;
  g.h_far = 0.003, g.h_leaflet = 0.001, g.h_gap = 0.0008, g.h_sinus = 0.002;
  check(g, "straight leaflet");
}

TEST(WallShearStress, ExactOnBothFacesOfACurvedChain) {
  mesh::ValveChannelGeometry g;
  g.leaflet_length = 0.015, g.leaflet_thickness = 6e-4;
  for (int i = 0; i < 10; ++i) g.leaflet_angles.push_back(0.384 + 0.08 * i);
  g.h_far = 0.003, g.h_leaflet = 0.0008, g.h_gap = 0.0008, g.h_sinus = 0.002;
  check(g, "curved 10-segment leaflet");
}
