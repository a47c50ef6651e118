// Harness 3: a .msh file (mesh::read_msh, through Gmsh). Asserts that any input gives a Mesh or a
// std::runtime_error (msh_reader.hpp: "no such mesh file", "cannot read mesh (...)", or
// another one-line reason naming the file) and nothing else; a mesh that is returned has
// every cell and facet index in range.
//
// Input: the file's bytes (MSH 2.2 or 4.x, ASCII or binary), written as mesh.msh: Gmsh picks
// its reader by the extension. Boundary tag 2 is named "inlet" by the caller, as a case does.

#include "mesh/msh_reader.hpp"
#include "tests/fuzz/fuzz_support.hpp"

#include <cstdint>
#include <stdexcept>

using namespace valvefsi;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::write_file("mesh.msh", fuzz::as_text(data, size));
  fuzz::expect_only<std::runtime_error>("fuzz_msh", [&] {
    const mesh::Mesh m = mesh::read_msh(file, {{2, "inlet"}});
    const int n = m.num_nodes();
    for (const auto& c : m.cells)
      for (int k : c)
        if (k < 0 || k >= n) fuzz::fail("fuzz_msh", "a cell's node index is out of range");
    for (const auto& f : m.facets)
      for (int k : f)
        if (k < 0 || k >= n) fuzz::fail("fuzz_msh", "a facet's node index is out of range");
    if (m.facet_group.size() != m.facets.size()) fuzz::fail("fuzz_msh", "facets and facet groups differ in number");
  });
  return 0;
}
