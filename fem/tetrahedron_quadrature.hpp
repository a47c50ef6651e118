#pragma once
// Quadrature on the reference tetrahedron {ξ, η, ζ ≥ 0, ξ + η + ζ ≤ 1} (weights sum to 1/6):
// Stroud's conical product, Gauss–Legendre rules in the three directions of the collapsed
// cube (the Duffy map ξ = u, η = (1 − u) v, ζ = (1 − u)(1 − v) w). Not the fewest points for
// a degree (Keast's rules have fewer), but exact for every degree from one formula, positive
// weights, and all points inside the cell.

#include <Eigen/Core>

#include <vector>

namespace valvefsi::fem {

struct TetQuadraturePoint {
  Eigen::Vector3d xi;  // reference coordinates
  double weight;
};

// Exact for polynomials of total degree `degree` (1..15); throws std::invalid_argument else.
const std::vector<TetQuadraturePoint>& tetrahedron_rule(int degree);

}  // namespace valvefsi::fem
