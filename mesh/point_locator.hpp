#pragma once
// Finds the cell of an isoparametric mesh that contains a point, and the point's reference
// coordinates in it (the quadratic map is inverted by Newton's method, so points in curved
// boundary cells are located exactly).

#include "mesh/mesh.hpp"

#include <optional>

namespace valvefsi::mesh {

struct CellPoint {
  int cell = -1;
  Eigen::Vector2d xi;  // reference coordinates in that cell
};

// Returns the first cell containing x (within a relative tolerance, so points on a
// boundary or an edge are found), or nothing if x lies outside the mesh.
std::optional<CellPoint> locate(const Mesh& mesh, const Eigen::Vector2d& x);

}  // namespace valvefsi::mesh
