#pragma once
// The fixed walls of a mesh as contact obstacles: every boundary facet of a group becomes
// the polyline vertex → mid node → vertex (two chords of the curved P2 edge), oriented so
// that the fluid is on its left (physics/contact_gap.hpp). The chords of a concave wall
// (the sinus, seen from the fluid) lie inside the fluid by the sagitta h²/(8R), 1.4e-5 m for
// 1.5 mm facets on a 20 mm arc: contact there stops that much early, never late.

#include "mesh/mesh.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace valvefsi::physics {

std::vector<std::vector<Eigen::Vector2d>> wall_polylines(const mesh::Mesh& mesh, const std::string& group);

}  // namespace valvefsi::physics
