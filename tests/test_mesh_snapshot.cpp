// A restart continues on the very mesh it stopped on: the snapshot must read back bit-exactly,
// and a damaged file must be refused with its name.
#include "mesh/mesh_snapshot.hpp"
#include "tests/support/run_valvefsi.hpp"
#include "tests/support/square_mesh.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace valvefsi;
namespace fs = std::filesystem;

TEST(MeshSnapshot, ReadsBackBitExactly) {
  mesh::Mesh m = testsupport::rectangle_mesh(5, 4, 0, 0, 0.3, 0.1);
  for (auto& x : m.nodes) x += Eigen::Vector2d(1e-3 * std::sin(37 * x[1]), 1e-3 / 3 * x[0]);  // non-round numbers
  m.group_tags["leaflet surface"] = 17;
  const fs::path f = testsupport::scratch() / "mesh.bin";
  mesh::write_mesh_snapshot(f, m);
  const mesh::Mesh r = mesh::read_mesh_snapshot(f);
  ASSERT_EQ(r.num_nodes(), m.num_nodes());
  for (int i = 0; i < m.num_nodes(); ++i) EXPECT_TRUE(r.nodes[i] == m.nodes[i]) << i;  // bitwise
  EXPECT_EQ(r.cells, m.cells);
  EXPECT_EQ(r.facets, m.facets);
  EXPECT_EQ(r.facet_group, m.facet_group);
  EXPECT_EQ(r.group_tags, m.group_tags);
}

TEST(MeshSnapshot, RefusesTruncatedAndForeignFiles) {
  const fs::path dir = testsupport::scratch();
  mesh::write_mesh_snapshot(dir / "mesh.bin", testsupport::rectangle_mesh(3, 3));
  const auto size = fs::file_size(dir / "mesh.bin");
  fs::copy_file(dir / "mesh.bin", dir / "cut.bin");
  fs::resize_file(dir / "cut.bin", size / 2);
  std::ofstream(dir / "other.bin") << "not a mesh at all";
  for (const char* name : {"cut.bin", "other.bin", "missing.bin"}) {
    try {
      mesh::read_mesh_snapshot(dir / name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}
