#include "solver/mesh_section.hpp"

#include "mesh/mesh_snapshot.hpp"

#include <cmath>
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

void save_mesh_fingerprint(CheckpointWriter& w, double fingerprint) { w.section("flow_mesh", 1).put(fingerprint); }

void check_mesh_fingerprint(const CheckpointReader& r, double now) {
  auto s = r.section("flow_mesh", 1);
  const double saved = s.real();
  s.finish();
  if (std::abs(saved - now) > 1e-9 * std::abs(now))
    throw CheckpointError(r.file().string() + ": checkpoint was written for another mesh or case");
}

}  // namespace valvefsi::solver
