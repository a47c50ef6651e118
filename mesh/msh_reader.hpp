#pragma once
// Reading meshes through Gmsh: from a .msh file, or from the model Gmsh currently holds.

#include "mesh/mesh.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace valvefsi::mesh {

// Names for physical boundary tags, for files that carry no $PhysicalNames.
using TagNames = std::map<int, std::string>;

// Reads a .msh file (MSH 2.2 or 4.x, ASCII or binary) with 3- or 6-node triangles.
// A linear mesh is raised to order 2 with straight-sided edges (the file has no geometry
// to curve them onto). Boundary group names: `names` if it has the tag, else the file's
// $PhysicalNames, else the decimal tag ("2"). Throws std::runtime_error, one line naming
// the file: "FILE: no such mesh file", "FILE: cannot read mesh (REASON)", or "FILE: ...".
Mesh read_msh(const std::filesystem::path& file, const TagNames& names = {});

// Converts Gmsh's current model (already of order 2) into a Mesh: nodes used by triangles
// renumbered 0..n-1 in Gmsh tag order, cells made counter-clockwise, one facet per 3-node
// line of every 1D physical group. Needs a live GmshSession. Errors start with `what`.
Mesh mesh_from_gmsh_model(const std::string& what, const TagNames& names = {});

}  // namespace valvefsi::mesh
