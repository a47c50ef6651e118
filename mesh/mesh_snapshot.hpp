#pragma once
// A mesh saved bit-exactly (to a stream or a small binary file) and read back: a restarted run
// continues on the very mesh it stopped on. Regenerating it with Gmsh is not enough: its
// meshes jump with round-off changes of the geometry, so a remesh at an angle that differs in
// the last digit gives another node count.

#include "mesh/mesh.hpp"

#include <filesystem>
#include <istream>
#include <ostream>
#include <string>

namespace valvefsi::mesh {

// The mesh as bytes on a stream, and read back (`what` names the source in errors:
// std::runtime_error if it is truncated or not a mesh).
void write_mesh(std::ostream& out, const Mesh& mesh);
Mesh read_mesh(std::istream& in, const std::string& what);

// Written atomically (tmp + rename). Throws std::runtime_error naming the file on failure.
void write_mesh_snapshot(const std::filesystem::path& file, const Mesh& mesh);
// Throws std::runtime_error naming the file if it is missing, truncated or not a snapshot.
Mesh read_mesh_snapshot(const std::filesystem::path& file);

}  // namespace valvefsi::mesh
