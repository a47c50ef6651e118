#include "physics/field_errors.hpp"

#include "fem/cell_values.hpp"

#include <cmath>

namespace valvefsi::physics {

FlowErrors flow_errors(const TaylorHoodSpace& space, const Eigen::VectorXd& x, const ExactFlow& exact) {
  const auto& mesh = space.mesh();
  fem::CellValues<fem::P2Triangle> cv(6);
  Eigen::Matrix<double, 6, 2> X, U;
  Eigen::Vector3d P;
  FlowErrors e;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const auto d = space.cell(c);
    for (int a = 0; a < 6; ++a) {
      X.row(a) = mesh.nodes[mesh.cells[c][a]].transpose();
      U(a, 0) = x[d[2 * a]];
      U(a, 1) = x[d[2 * a + 1]];
    }
    for (int b = 0; b < 3; ++b) P[b] = x[d[12 + b]];
    cv.reinit(X);
    for (int q = 0; q < cv.num_points(); ++q) {
      const Eigen::Vector2d uh = U.transpose() * cv.n(q);
      const Eigen::Matrix2d gh = U.transpose() * cv.grad(q);
      const double ph = cv.psi(q).dot(P);
      e.u_l2 += cv.jxw(q) * (exact.u(cv.x(q)) - uh).squaredNorm();
      e.u_h1 += cv.jxw(q) * (exact.grad_u(cv.x(q)) - gh).squaredNorm();
      e.p_l2 += cv.jxw(q) * std::pow(exact.p(cv.x(q)) - ph, 2);
    }
  }
  e.u_l2 = std::sqrt(e.u_l2), e.u_h1 = std::sqrt(e.u_h1), e.p_l2 = std::sqrt(e.p_l2);
  return e;
}

}  // namespace valvefsi::physics
