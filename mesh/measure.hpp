#pragma once
// Exact measures of an isoparametric quadratic mesh: the area it encloses and the length
// of a boundary group, both on the curved (P2) geometry.

#include "mesh/mesh.hpp"

namespace valvefsi::mesh {

// det J of a P2 map is quadratic, so the 3-point degree-2 rule gives the exact area [m²].
double p2_area(const Mesh& m);

// Length [m] of the facets of one group along the quadratic edges
// x(s) = v0 (1−s)(1−2s) + v1 s(2s−1) + m 4s(1−s), by 5-point Gauss–Legendre.
double p2_length(const Mesh& m, int tag);

}  // namespace valvefsi::mesh
