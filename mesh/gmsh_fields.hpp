#pragma once
// Pieces the Gmsh mesh generators share once their geometry exists in the current model:
// size fields and the physical groups the case files name.

#include <Eigen/Core>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace valvefsi::mesh {

// A Threshold field on `in`: size_min within dist_min, size_max beyond dist_max.
int threshold_field(int in, double size_min, double size_max, double dist_min, double dist_max);
// The distance to a point, as a MathEval field (exact, unlike sampled Distance fields).
int distance_to_point_field(const Eigen::Vector2d& p);

// Names the boundary curves (tag → curves, one group per (tag, name)) and the fluid
// surface. Throws std::runtime_error "<what>: no curve for NAME" for an empty group.
void add_physical_groups(const std::string& what, const std::vector<std::pair<int, const char*>>& names,
                         const std::map<int, std::vector<int>>& curves, int fluid_surface, int fluid_tag);

}  // namespace valvefsi::mesh
