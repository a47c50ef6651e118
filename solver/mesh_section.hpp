#pragma once
// The mesh in use as a checkpoint section ("mesh", at its reference positions): a restarted
// run continues on the very mesh it stopped on, bit for bit, whatever Gmsh would make of the
// same geometry in another build or version (its meshes jump with round-off changes of the
// geometry: validation/README.md, the TU/e figures).

#include "mesh/mesh.hpp"
#include "solver/checkpoint.hpp"

namespace valvefsi::solver {

void save_mesh_section(CheckpointWriter& w, const mesh::Mesh& reference);
// Throws CheckpointError naming the file if the section is missing, truncated or corrupt.
mesh::Mesh load_mesh_section(const CheckpointReader& r);

// A fixed mesh's fingerprint (a weighted sum of its node coordinates) as section "flow_mesh": a
// restart on another mesh (other sizes, another Gmsh) is refused, naming the checkpoint.
void save_mesh_fingerprint(CheckpointWriter& w, double fingerprint);
void check_mesh_fingerprint(const CheckpointReader& r, double fingerprint);

}  // namespace valvefsi::solver
