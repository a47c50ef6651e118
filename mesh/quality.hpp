#pragma once
// Element validity and shape quality of isoparametric P2 triangles.

#include "mesh/mesh.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace valvefsi::mesh {

// det of the Jacobian of the P2 map of one cell at reference point (xi, eta) of the unit
// triangle (vertices (0,0), (1,0), (0,1)); node order as in Mesh. Positive = orientation kept.
double p2_jacobian_det(const std::array<Eigen::Vector2d, 6>& x, double xi, double eta);

// The 6 node positions of cell c.
std::array<Eigen::Vector2d, 6> cell_nodes(const Mesh& m, int c);

// Per cell: min det J / max det J over the 6 nodes and 3 interior quadrature points
// (1 for straight-sided cells, <= 0 if inverted); the minimum over all cells.
double min_scaled_jacobian(const Mesh& m);

// Per cell: radius ratio 2 r_in / r_circ of the vertex triangle (1 = equilateral, 0 = flat).
std::vector<double> cell_quality(const Mesh& m);

// An inverted cell: a type of its own, so that a caller can name what made it (the element
// sizes of a generated mesh, the file of a read one).
class InvertedCellError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InvertedCellError "WHAT: cell K is inverted (det J = D at xi=..., eta=...)" for
// the first cell whose det J <= 0 at a node or quadrature point.
void check_cells(const Mesh& m, const std::string& what);

}  // namespace valvefsi::mesh
