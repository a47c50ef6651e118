// The divergence-free projection of a transferred velocity (physics/divergence_free_projection):
// a field that is divergence-free already is kept, a divergent one comes out with ∫ q ∇·u = 0
// for every P1 q to round-off, its held boundary values untouched, and only the open
// boundary's values free; and applied again it changes nothing (a projection).
#include "physics/divergence_free_projection.hpp"
#include "tests/support/square_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace valvefsi;
using namespace valvefsi::testsupport;

namespace {

struct Field {
  mesh::Mesh mesh;
  fem::BlockLayout layout;
  physics::TaylorHoodSpace space;
  Eigen::VectorXd x;
  Field(mesh::Mesh m, const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& u)
      : mesh(std::move(m)), space(mesh, layout), x(Eigen::VectorXd::Zero(layout.total())) {
    for (int i = 0; i < mesh.num_nodes(); ++i) {
      const Eigen::Vector2d v = u(mesh.nodes[i]);
      x[space.velocity(i, 0)] = v[0], x[space.velocity(i, 1)] = v[1];
    }
  }
};

}  // namespace

TEST(DivergenceFreeProjection, KeepsADivergenceFreeFieldAndCorrectsADivergentOne) {
  // (y², x²) is divergence-free and in P2: kept to round-off.
  Field a(rectangle_mesh(4, 3), [](const Eigen::Vector2d& p) { return Eigen::Vector2d(p[1] * p[1], p[0] * p[0]); });
  const Eigen::VectorXd a0 = a.x;
  const auto ra = physics::make_divergence_free(a.space, a.x, {"right"});
  std::printf("[ measured ] divergence-free field: |Bu| %.2e, change %.2e\n", ra.divergence_before, ra.change);
  EXPECT_LT(ra.divergence_before, 1e-14);
  EXPECT_LT(ra.change, 1e-12);
  EXPECT_LT((a.x - a0).lpNorm<Eigen::Infinity>(), 1e-12);

  // (x(2 − x), 0) on [0, 1]²: ∇·u = 2 − 2x, the flux in at x = 0 (zero) and out at x = 1 (one
  // per unit height) unbalanced unless the open boundary "right" gives way.
  Field b(rectangle_mesh(4, 3), [](const Eigen::Vector2d& p) { return Eigen::Vector2d(p[0] * (2 - p[0]), 0.0); });
  const Eigen::VectorXd b0 = b.x;
  const auto rb = physics::make_divergence_free(b.space, b.x, {"right"});
  std::printf("[ measured ] divergent field: |Bu| %.2e -> %.2e, change %.3f\n", rb.divergence_before, rb.divergence_after,
              rb.change);
  EXPECT_GT(rb.divergence_before, 0.1);
  EXPECT_LT(rb.divergence_after, 1e-12 * rb.divergence_before);
  EXPECT_GT(rb.change, 0.1);
  const int right = b.mesh.tag("right");
  std::vector<char> open(b.mesh.num_nodes(), 0);
  for (int i : b.mesh.nodes_on(right)) open[i] = 1;
  int held = 0;
  for (int t : {1, 3, 4})
    for (int i : b.mesh.nodes_on(t)) {
      if (open[i]) continue;  // the corners are on both
      ++held;
      for (int k = 0; k < 2; ++k) EXPECT_EQ(b.x[b.space.velocity(i, k)], b0[b.space.velocity(i, k)]) << i;
    }
  EXPECT_GT(held, 10);
  // Applied again, the result is kept.
  const Eigen::VectorXd once = b.x;
  const auto again = physics::make_divergence_free(b.space, b.x, {"right"});
  EXPECT_LT(again.change, 1e-12);
  EXPECT_LT((b.x - once).lpNorm<Eigen::Infinity>(), 1e-12);
}
