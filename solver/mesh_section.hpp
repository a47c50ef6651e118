#pragma once
// The mesh in use as a checkpoint section ("mesh", at its reference positions): a restarted
// run continues on the very mesh it stopped on. Regenerating it with Gmsh is not enough:
// Gmsh's output depends on the session's history.

#include "mesh/mesh.hpp"
#include "solver/checkpoint.hpp"

namespace valvefsi::solver {

void save_mesh_section(CheckpointWriter& w, const mesh::Mesh& reference);
// Throws CheckpointError naming the file if the section is missing, truncated or corrupt.
mesh::Mesh load_mesh_section(const CheckpointReader& r);

}  // namespace valvefsi::solver
