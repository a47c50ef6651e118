#pragma once
// 3D meshes through Gmsh: the current model's second-order tetrahedra as a TetMesh, a .msh file
// of them, and the Schäfer–Turek 3D channel.

#include "mesh/tet_mesh.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <string>

namespace valvefsi::mesh {

// Gmsh's current model (meshed, order 2) as a TetMesh: the nodes of the 10-node tetrahedra
// renumbered 0..n-1 in Gmsh tag order, every cell positively oriented (a negative one has its
// vertices 1 and 2 swapped, with their edges), one facet per 6-node triangle of every 2D
// physical group. Needs a live GmshSession. Throws std::runtime_error starting with `what`:
// no tetrahedra (a 2D mesh given to a 3D case), a degenerate tetrahedron, a boundary triangle
// on no tetrahedron.
TetMesh tet_mesh_from_gmsh_model(const std::string& what);

// Reads a .msh file of 10-node tetrahedra (or 4-node ones, raised to order 2 with straight
// edges). Errors name the file.
TetMesh read_tet_msh(const std::filesystem::path& file);

// `build` makes and meshes the geometry in a fresh model of a session; Gmsh's own errors
// become "<what>: Gmsh failed (<reason>)".
TetMesh tet_mesh_with_gmsh(const std::string& what, const std::function<void()>& build);

// Schäfer & Turek (1996) 3D-1Z/3D-3Z: the channel [0, length] x [0, height] x [0, height] minus
// the cylinder of `radius` along z through (center, ·), groups "inlet" (x = 0), "outlet",
// "walls" (y and z = 0 or height), "cylinder"; sizes h_cylinder on the cylinder growing to
// h_far at refine_distance from it, curved second-order cells on the cylinder. msh_file, if
// not empty: the mesh also written there (MSH 4.1 ASCII, the four face groups tagged 1..4 in
// that order and the volume group 10), so another code can solve on exactly these cells.
struct ChannelCylinder3dGeometry {
  double length = 2.5, height = 0.41, radius = 0.05;
  Eigen::Vector2d center{0.5, 0.2};
  double h_far = 0.04, h_cylinder = 0.01, refine_distance = 0.2;
  std::filesystem::path msh_file;
};
TetMesh channel_cylinder_3d(const ChannelCylinder3dGeometry& g);

}  // namespace valvefsi::mesh
