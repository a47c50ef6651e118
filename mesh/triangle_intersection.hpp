#pragma once
// The intersection of two straight-sided triangles, as a convex polygon: the pieces of a
// supermesh, on which products of the two meshes' polynomials are integrated exactly.

#include <Eigen/Core>

#include <array>
#include <vector>

namespace valvefsi::mesh {

using Triangle = std::array<Eigen::Vector2d, 3>;

// Vertices of A ∩ B, counter-clockwise (Sutherland–Hodgman: A clipped by B's three edges,
// B convex). Either triangle may be given in either orientation. Empty, or fewer than three
// vertices, when they only touch.
std::vector<Eigen::Vector2d> intersect(const Triangle& a, const Triangle& b);

// Signed area of a polygon (positive when counter-clockwise).
double polygon_area(const std::vector<Eigen::Vector2d>& p);

}  // namespace valvefsi::mesh
