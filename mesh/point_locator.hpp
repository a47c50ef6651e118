#pragma once
// Finds the cell of an isoparametric mesh that contains a point, and the point's reference
// coordinates in it (the quadratic map is inverted by Newton's method, so points in curved
// boundary cells are located exactly). A uniform bucket grid over the cells' bounding
// boxes makes each query O(1) on quasi-uniform meshes, which solution transfer between
// remeshed meshes (every node of one mesh located in the other) needs.

#include "mesh/mesh.hpp"

#include <optional>
#include <vector>

namespace valvefsi::mesh {

struct CellPoint {
  int cell = -1;
  Eigen::Vector2d xi;  // reference coordinates in that cell
};

class PointLocator {
 public:
  // Keeps a reference to the mesh: rebuild after the nodes move.
  explicit PointLocator(const Mesh& mesh);
  // The first cell containing x (within a relative tolerance, so points on a boundary or
  // an edge are found), or nothing if x lies outside the mesh.
  std::optional<CellPoint> locate(const Eigen::Vector2d& x) const;
  // The located cell if x is inside; otherwise the nearby cell (within one bucket) whose
  // image of the reference triangle comes closest to x, with ξ clamped into the triangle.
  // For points a curved boundary of another discretisation puts a hair outside this one.
  CellPoint nearest(const Eigen::Vector2d& x, double* distance = nullptr) const;
  // Cells whose bucket range meets the box [lo, hi] (a superset of those whose bounding
  // box overlaps it), sorted: the candidate pairs of a mesh-to-mesh intersection.
  std::vector<int> cells_near(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const;

 private:
  std::optional<CellPoint> try_cell(int c, const Eigen::Vector2d& x) const;
  const Mesh& mesh_;
  Eigen::Vector2d lo_, cell_size_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> buckets_;
};

// Reference coordinates ξ of x in cell c: the straight-sided inverse, refined by Newton on
// the quadratic map. For x outside the cell, ξ falls outside the reference triangle (the
// polynomial map extended).
Eigen::Vector2d reference_point(const Mesh& mesh, int c, const Eigen::Vector2d& x);

// One-off query (builds a locator).
std::optional<CellPoint> locate(const Mesh& mesh, const Eigen::Vector2d& x);

}  // namespace valvefsi::mesh
