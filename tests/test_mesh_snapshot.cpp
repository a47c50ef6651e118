// A restart continues on the very mesh it stopped on: the snapshot must read back bit-exactly,
// and a damaged file must be refused with its name.
#include "mesh/mesh_snapshot.hpp"
#include "tests/support/run_valvefsi.hpp"
#include "tests/support/square_mesh.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdint>
#include <fstream>
#include <iterator>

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

// Found by tests/fuzz: a damaged array length (2^26 cells, 1.6 GB once zero-filled) is refused
// before the resize, and a boundary facet naming a node the mesh does not have is corrupt too
// (cells were checked, facets were not).
TEST(MeshSnapshot, ADamagedLengthOrFacetIsRefusedWithoutAllocating) {
  const fs::path dir = testsupport::scratch();
  const mesh::Mesh m = testsupport::rectangle_mesh(3, 3);
  mesh::write_mesh_snapshot(dir / "mesh.bin", m);
  std::string b;
  {
    std::ifstream i(dir / "mesh.bin", std::ios::binary);
    b.assign(std::istreambuf_iterator<char>(i), std::istreambuf_iterator<char>());
  }
  const std::int64_t cells = std::int64_t(1) << 26;  // the cells' length follows magic, nodes' length, nodes
  b.replace(16 + 16 * m.nodes.size(), 8, reinterpret_cast<const char*>(&cells), 8);
  std::ofstream(dir / "long.bin", std::ios::binary) << b;
  mesh::Mesh bad = m;
  bad.facets.at(0)[1] = m.num_nodes();
  mesh::write_mesh_snapshot(dir / "facet.bin", bad);

  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const long rss_before = u.ru_maxrss;
  for (const char* name : {"long.bin", "facet.bin"}) {
    try {
      mesh::read_mesh_snapshot(dir / name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), (dir / name).string() + ": mesh snapshot is corrupt");
    }
  }
  getrusage(RUSAGE_SELF, &u);
  std::printf("[ measured ] peak memory grew by %ld kB\n", u.ru_maxrss - rss_before);
  EXPECT_LT(u.ru_maxrss - rss_before, 64 * 1024);
}
