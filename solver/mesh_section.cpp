#include "solver/mesh_section.hpp"

#include "mesh/mesh_snapshot.hpp"

#include <stdexcept>

namespace valvefsi::solver {

void save_mesh_section(CheckpointWriter& w, const mesh::Mesh& reference) {
  mesh::write_mesh(w.section("mesh", 1).stream(), reference);
}

mesh::Mesh load_mesh_section(const CheckpointReader& r) {
  auto m = r.section("mesh", 1);
  mesh::Mesh mesh;
  try {
    mesh = mesh::read_mesh(m.stream(), r.file().string() + ": checkpoint section 'mesh'");
  } catch (const std::runtime_error& e) {
    throw CheckpointError(e.what());
  }
  m.finish();
  return mesh;
}

}  // namespace valvefsi::solver
