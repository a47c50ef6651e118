#pragma once
// Quadrature rules on the reference triangle {(ξ,η): ξ,η ≥ 0, ξ+η ≤ 1} (weights sum to 1/2)
// and on the reference segment [0, 1] (weights sum to 1).

#include <Eigen/Core>

#include <vector>

namespace valvefsi::fem {

struct QuadraturePoint {
  Eigen::Vector2d xi;  // reference coordinates
  double weight;
};

// Symmetric Gauss rule on the triangle exact for polynomials of total degree `degree`
// (supported: 1..6; Dunavant's rules). Throws std::invalid_argument otherwise.
const std::vector<QuadraturePoint>& triangle_rule(int degree);

struct LinePoint {
  double s;  // in [0, 1]
  double weight;
};

// Gauss–Legendre on [0, 1] with n points (exact to degree 2n-1), n = 1..5.
const std::vector<LinePoint>& line_rule(int points);

}  // namespace valvefsi::fem
