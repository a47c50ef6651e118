// Meshes are checked by what they measure: areas and lengths integrated with the P2 map,
// node positions against the exact geometry, counts against the source file.

#include "mesh/channel_cylinder.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/msh_reader.hpp"
#include "mesh/measure.hpp"
#include "mesh/mesh_validation.hpp"
#include "mesh/quality.hpp"

#include "tests/support/message_of.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <string>

namespace fs = std::filesystem;
using namespace valvefsi::mesh;
using valvefsi::testsupport::message_of;
using Eigen::Vector2d;

namespace {

constexpr double kPi = std::numbers::pi;
const ChannelCylinderGeometry kGeom{};  // Schäfer–Turek defaults
const double kExactArea = 2.2 * 0.41 - kPi * 0.05 * 0.05;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double vertex_area(const Mesh& m) {
  double a = 0;
  for (const auto& c : m.cells)
    a += 0.5 * cross(m.nodes[c[1]] - m.nodes[c[0]], m.nodes[c[2]] - m.nodes[c[0]]);
  return a;
}

double dist_to_center(const Mesh& m, int node) {
  return (m.nodes[node] - Vector2d(kGeom.center[0], kGeom.center[1])).norm();
}

// Generated once: meshing is the slow part of this suite.
struct Generated {
  Mesh mesh;
  double seconds;
};
Generated generate(const ChannelCylinderGeometry& g) {
  const auto t0 = std::chrono::steady_clock::now();
  Mesh m = mesh_channel_cylinder(g);
  const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
  return {std::move(m), dt.count()};
}
const Generated& base() {
  static const Generated g = generate(kGeom);
  return g;
}

fs::path peer_mesh() {
  const char* dir = std::getenv("VALVEFSI_PEER_MESHES");
  // shared/ sits beside the checkout (as in CI).
  return fs::path(dir ? dir : VALVEFSI_SOURCE_DIR "/../shared/data/peer-meshes") / "cyl_h0.029.msh";
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("valvefsi_test_mesh_" + name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(GmshSession, SequentialAndNestedSessions) {
  for (int i = 0; i < 3; ++i) {
    GmshSession outer;
    GmshSession inner;  // nested: must neither re-initialize nor finalize
  }
  GmshSession again;  // Gmsh can be initialized again after a finalize
}

TEST(Quality, JacobianMatchesFiniteDifferencesOfTheP2Map) {
  // A curved cell: edge 1-2 bulges out. The map is written out independently here.
  const std::array<Vector2d, 6> x = {Vector2d(0, 0),      Vector2d(1, 0.1),   Vector2d(0.2, 1),
                                     Vector2d(0.5, -0.05), Vector2d(0.75, 0.7), Vector2d(0.05, 0.5)};
  auto map = [&](double xi, double eta) {
    const double l0 = 1 - xi - eta, l1 = xi, l2 = eta;
    const double n[6] = {l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1),
                         4 * l0 * l1,        4 * l1 * l2,        4 * l2 * l0};
    Vector2d p = Vector2d::Zero();
    for (int k = 0; k < 6; ++k) p += n[k] * x[k];
    return p;
  };
  const double h = 1e-6;
  for (auto [xi, eta] : {std::pair{0.2, 0.3}, {0.0, 0.0}, {0.6, 0.1}, {0.1, 0.8}}) {
    const Vector2d a = (map(xi + h, eta) - map(xi - h, eta)) / (2 * h);
    const Vector2d b = (map(xi, eta + h) - map(xi, eta - h)) / (2 * h);
    EXPECT_NEAR(p2_jacobian_det(x, xi, eta), cross(a, b), 1e-8) << xi << "," << eta;
  }
}

TEST(ChannelCylinder, AreaIsExactForTheCurvedP2Geometry) {
  const Mesh& m = base().mesh;
  const int cyl = m.tag("cylinder");
  const double r = kGeom.radius;
  // The P2 boundary through 3 circle points is a parabola; the hole it cuts is smaller than
  // the disc by sum(circular segment - parabolic segment) (Archimedes: parabolic segment =
  // 4/3 of the triangle v0, mid, v1). So the exact area of the P2 domain is known.
  double defect = 0;
  int n_cyl = 0;
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    if (m.facet_group[f] != cyl) continue;
    ++n_cyl;
    const Vector2d &v0 = m.nodes[m.facets[f][0]], &v1 = m.nodes[m.facets[f][1]],
                   &mid = m.nodes[m.facets[f][2]];
    const double theta = 2 * std::asin((v1 - v0).norm() / (2 * r));
    const double circular = 0.5 * r * r * (theta - std::sin(theta));
    const double parabolic = 4.0 / 3 * 0.5 * std::abs(cross(v1 - v0, mid - v0));
    defect += circular - parabolic;
  }
  const double a_p2 = p2_area(m), a_lin = vertex_area(m);
  const double a = kPi / n_cyl;  // half the angle per edge
  std::printf("[ measure  ] cells %d nodes %d cylinder edges %d; rel. area error P2 %.3e "
              "(theory pi r^2 a^4/30 / A = %.3e), straight %.3e; generated in %.3f s\n",
              m.num_cells(), m.num_nodes(), n_cyl, (a_p2 - kExactArea) / kExactArea,
              kPi * r * r * std::pow(a, 4) / 30 / kExactArea, (a_lin - kExactArea) / kExactArea,
              base().seconds);
  EXPECT_NEAR(a_p2, kExactArea + defect, 1e-12 * kExactArea);
  // The P2 geometry error is O(h^4); 1e-10 is out of reach at h_cylinder = 0.004
  // (theory ~7e-10), so bound it by 2e-9 and show straight sides are far worse, O(h^2).
  EXPECT_LT(std::abs(a_p2 - kExactArea), 2e-9 * kExactArea);
  EXPECT_GT(std::abs(a_lin - kExactArea), 1e-8 * kExactArea);
  EXPECT_GT(std::abs(a_lin - kExactArea), 1000 * std::abs(a_p2 - kExactArea));
}

TEST(ChannelCylinder, CylinderLengthWithQuadraticEdges) {
  const Mesh& m = base().mesh;
  const double exact = 2 * kPi * kGeom.radius;
  const double len = p2_length(m, m.tag("cylinder"));
  std::printf("[ measure  ] rel. cylinder length error %.3e\n", (len - exact) / exact);
  EXPECT_NEAR(len, exact, 1e-7 * exact);
  EXPECT_NEAR(p2_length(m, m.tag("inlet")), kGeom.height, 1e-12);
  EXPECT_NEAR(p2_length(m, m.tag("outlet")), kGeom.height, 1e-12);
  EXPECT_NEAR(p2_length(m, m.tag("walls")), 2 * kGeom.length, 1e-12);
}

TEST(ChannelCylinder, CylinderMidNodesLieOnTheCircle) {
  const Mesh& m = base().mesh;
  const int cyl = m.tag("cylinder");
  int checked = 0;
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    if (m.facet_group[f] != cyl) continue;
    EXPECT_NEAR(dist_to_center(m, m.facets[f][2]), kGeom.radius, 1e-12);
    // ... and off the chord, else the elements would be straight after all.
    const Vector2d chord_mid = 0.5 * (m.nodes[m.facets[f][0]] + m.nodes[m.facets[f][1]]);
    EXPECT_GT((m.nodes[m.facets[f][2]] - chord_mid).norm(), 1e-6);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(ChannelCylinder, BoundaryGroupsAreNamedPlacedAndComplete) {
  const Mesh& m = base().mesh;
  std::set<std::string> names;
  for (const auto& [n, t] : m.group_tags) names.insert(n);
  EXPECT_EQ(names, (std::set<std::string>{"inlet", "outlet", "walls", "cylinder"}));
  for (int n : m.nodes_on(m.tag("cylinder")))
    EXPECT_NEAR(dist_to_center(m, n), kGeom.radius, 1e-12);
  for (int n : m.nodes_on(m.tag("inlet"))) EXPECT_EQ(m.nodes[n].x(), 0.0);
  for (int n : m.nodes_on(m.tag("outlet"))) EXPECT_NEAR(m.nodes[n].x(), kGeom.length, 1e-14);
  for (int n : m.nodes_on(m.tag("walls"))) {
    const double y = m.nodes[n].y();
    EXPECT_TRUE(std::abs(y) < 1e-14 || std::abs(y - kGeom.height) < 1e-14) << y;
  }
  // Every cell edge used by one cell only is exactly one facet (same mid node).
  std::map<std::pair<int, int>, std::pair<int, int>> edges;  // (lo,hi) -> (count, mid)
  const int e[3][3] = {{0, 1, 3}, {1, 2, 4}, {2, 0, 5}};
  for (const auto& c : m.cells)
    for (const auto& k : e) {
      auto& slot = edges[std::minmax(c[k[0]], c[k[1]])];
      ++slot.first;
      slot.second = c[k[2]];
    }
  std::map<std::pair<int, int>, int> boundary;
  for (const auto& [key, v] : edges)
    if (v.first == 1) boundary[key] = v.second;
  ASSERT_EQ(boundary.size(), m.facets.size());
  for (const auto& f : m.facets) {
    auto it = boundary.find(std::minmax(f[0], f[1]));
    ASSERT_NE(it, boundary.end());
    EXPECT_EQ(it->second, f[2]);
  }
}

TEST(ChannelCylinder, CellsAreValidAndCounterClockwise) {
  const Mesh& m = base().mesh;
  EXPECT_NO_THROW(check_cells(m, "channel_cylinder"));
  for (const auto& c : m.cells)
    ASSERT_GT(cross(m.nodes[c[1]] - m.nodes[c[0]], m.nodes[c[2]] - m.nodes[c[0]]), 0);
  const auto q = cell_quality(m);
  const double qmin = *std::min_element(q.begin(), q.end());
  const double sj = min_scaled_jacobian(m);
  std::printf("[ measure  ] min radius ratio %.3f, min scaled Jacobian %.6f\n", qmin, sj);
  EXPECT_GT(qmin, 0.3);
  EXPECT_GT(sj, 0.9);  // curved cells are only mildly distorted at this resolution
}

TEST(ChannelCylinder, HalvingSizesRoughlyQuadruplesCells) {
  ChannelCylinderGeometry fine = kGeom;
  fine.h_far /= 2;
  fine.h_cylinder /= 2;
  fine.h_wake /= 2;
  const Generated f = generate(fine);
  const double ratio = double(f.mesh.num_cells()) / base().mesh.num_cells();
  std::printf("[ measure  ] fine: %d cells in %.3f s; ratio %.3f\n", f.mesh.num_cells(),
              f.seconds, ratio);
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
  EXPECT_LT(base().seconds, 10.0);
}

TEST(ChannelCylinder, RejectsCylinderOutsideChannel) {
  ChannelCylinderGeometry g = kGeom;
  g.center = {0.2, 0.39};
  EXPECT_EQ(message_of([&] { mesh_channel_cylinder(g); }),
            "channel_cylinder: radius must keep the cylinder inside the channel: at [0.2, 0.39] it leaves the channel "
            "(length 2.2, height 0.41), got 0.05");
}

TEST(ReadMsh, PeerMeshLinearRaisedToStraightP2) {
  const fs::path file = peer_mesh();
  if (!fs::exists(file)) GTEST_SKIP() << "no peer mesh " << file;
  // Counts straight from the MSH 2.2 text: vertices, and triangles (element type 2).
  std::ifstream in(file);
  std::string line;
  int n_vertices = 0, n_triangles = 0, n_lines = 0;
  bool has_names = false;
  while (std::getline(in, line)) {
    if (line == "$PhysicalNames") has_names = true;
    if (line == "$Nodes") in >> n_vertices;
    if (line == "$Elements") {
      int n;
      in >> n;
      std::getline(in, line);
      for (int i = 0; i < n && std::getline(in, line); ++i) {
        int id, type;
        std::sscanf(line.c_str(), "%d %d", &id, &type);
        n_triangles += type == 2;
        n_lines += type == 1;
      }
    }
  }
  ASSERT_FALSE(has_names);  // these files name nothing: names come from the tag or the caller

  const Mesh m = read_msh(file);
  std::set<std::string> names;
  for (const auto& [n, t] : m.group_tags) names.insert(n);
  EXPECT_EQ(names, (std::set<std::string>{"2", "3", "4", "5"}));
  EXPECT_EQ(m.num_cells(), n_triangles);
  EXPECT_EQ(static_cast<int>(m.facets.size()), n_lines);
  // Annulus (Euler characteristic 0): edges = vertices + triangles, P2 nodes = V + E.
  EXPECT_EQ(m.num_nodes(), 2 * n_vertices + n_triangles);
  std::printf("[ measure  ] peer mesh: %d vertices, %d triangles -> %d P2 nodes; rel. area "
              "error %.3e\n", n_vertices, n_triangles, m.num_nodes(),
              (p2_area(m) - kExactArea) / kExactArea);
  EXPECT_NEAR(p2_area(m), kExactArea, 1e-4 * kExactArea);
  EXPECT_NEAR(p2_area(m), vertex_area(m), 1e-13);  // straight sides: P2 adds no area
  for (const auto& c : m.cells) {  // mid nodes at the edge midpoints, in Gmsh order
    EXPECT_LT((m.nodes[c[3]] - 0.5 * (m.nodes[c[0]] + m.nodes[c[1]])).norm(), 1e-14);
    EXPECT_LT((m.nodes[c[4]] - 0.5 * (m.nodes[c[1]] + m.nodes[c[2]])).norm(), 1e-14);
    EXPECT_LT((m.nodes[c[5]] - 0.5 * (m.nodes[c[2]] + m.nodes[c[0]])).norm(), 1e-14);
  }
  EXPECT_NO_THROW(check_cells(m, file.string()));

  const Mesh named = read_msh(file, {{2, "inlet"}, {3, "outlet"}, {4, "walls"}, {5, "cylinder"}});
  EXPECT_EQ(named.tag("inlet"), 2);
  EXPECT_EQ(named.tag("cylinder"), 5);
  for (std::size_t f = 0; f < named.facets.size(); ++f) {
    if (named.facet_group[f] != 5) continue;  // vertices on the circle, mid nodes on chords
    for (int k : {0, 1}) EXPECT_NEAR(dist_to_center(named, named.facets[f][k]), kGeom.radius, 1e-9);
    EXPECT_LT(dist_to_center(named, named.facets[f][2]), kGeom.radius - 1e-5);
  }
  for (int n : named.nodes_on(2)) EXPECT_EQ(named.nodes[n].x(), 0.0);
}

TEST(ReadMsh, ClockwiseTrianglesAreFlippedWithTheirMidNodes) {
  // Unit square split in two; triangle 2 is written clockwise. Names from $PhysicalNames.
  const fs::path file = write_file("cw.msh",
                                   "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
                                   "$PhysicalNames\n3\n1 7 \"bottom\"\n1 8 \"sides\"\n2 9 \"square\"\n"
                                   "$EndPhysicalNames\n"
                                   "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n"
                                   "$Elements\n6\n1 1 2 7 1 1 2\n2 2 2 9 1 1 2 3\n"
                                   "3 2 2 9 1 1 4 3\n4 1 2 8 2 2 3\n5 1 2 8 2 3 4\n6 1 2 8 2 4 1\n"
                                   "$EndElements\n");
  const Mesh m = read_msh(file, {});
  fs::remove(file);
  ASSERT_EQ(m.num_cells(), 2);
  ASSERT_EQ(m.num_nodes(), 9);
  EXPECT_EQ(m.tag("bottom"), 7);
  ASSERT_EQ(m.facets.size(), 4u);
  for (const auto& c : m.cells) {
    EXPECT_GT(cross(m.nodes[c[1]] - m.nodes[c[0]], m.nodes[c[2]] - m.nodes[c[0]]), 0);
    EXPECT_LT((m.nodes[c[3]] - 0.5 * (m.nodes[c[0]] + m.nodes[c[1]])).norm(), 1e-15);
    EXPECT_LT((m.nodes[c[4]] - 0.5 * (m.nodes[c[1]] + m.nodes[c[2]])).norm(), 1e-15);
    EXPECT_LT((m.nodes[c[5]] - 0.5 * (m.nodes[c[2]] + m.nodes[c[0]])).norm(), 1e-15);
  }
  EXPECT_NEAR(p2_area(m), 1.0, 1e-15);
  const auto& f = m.facets[0];
  EXPECT_EQ(m.nodes[f[2]], Vector2d(0.5, 0));
}

TEST(ReadMsh, ErrorsNameTheFileOnOneLineAndGmshStaysQuiet) {
  const std::string missing = "/nonexistent/dir/none.msh";
  EXPECT_EQ(message_of([&] { read_msh(missing); }), missing + ": no such mesh file");

  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  const fs::path garbage = write_file("garbage.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
                                                     "$Nodes\n3\n1 0 0 0\nxx yy\n");
  const std::string g = message_of([&] { read_msh(garbage); });
  const fs::path text = write_file("text.msh", "this is not a mesh\n");
  const std::string t = message_of([&] { read_msh(text); });
  const fs::path empty = write_file("empty.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  const std::string e = message_of([&] { read_msh(empty); });
  const std::string err = testing::internal::GetCapturedStderr();
  const std::string out = testing::internal::GetCapturedStdout();
  for (const auto& p : {garbage, text, empty}) fs::remove(p);
  std::printf("[ message  ] %s\n[ message  ] %s\n[ message  ] %s\n", g.c_str(), t.c_str(),
              e.c_str());

  EXPECT_EQ(g.rfind(garbage.string() + ": cannot read mesh (", 0), 0u) << g;
  EXPECT_EQ(t.rfind(text.string() + ": cannot read mesh (", 0), 0u) << t;
  EXPECT_EQ(e, empty.string() + ": mesh has no triangles");
  for (const auto& msg : {g, t, e}) EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_EQ(err, "");  // General.Terminal = 0: Gmsh prints nothing
  EXPECT_EQ(out, "");
}

TEST(ReadMsh, AGmshScriptIsRefusedNotRun) {
  // gmsh::merge runs a file that does not start as a mesh as a .geo script, SystemCall included
  // (found by tests/fuzz: tests/fuzz/corpus/msh/geo_script.msh).
  const fs::path marker = fs::temp_directory_path() / "valvefsi_test_mesh_script_ran";
  fs::remove(marker);
  const fs::path script = write_file("script.msh", "SystemCall \"touch '" + marker.string() + "'\";\n");
  const std::string m = message_of([&] { read_msh(script); });
  fs::remove(script);
  EXPECT_FALSE(fs::exists(marker));
  fs::remove(marker);
  EXPECT_EQ(m, script.string() + ": cannot read mesh (not a MSH file: it does not start with $MeshFormat)");
}

// Gmsh sizes its arrays from the counts a file declares, before it reads what they count (found
// by tests/fuzz: a 4.1 file of 100 bytes declaring 2e8 nodes took 4.7 GB and 29 s, 2e9 nodes
// more memory than there is). read_msh compares every such count with what is left of the file
// first, in ASCII and binary, MSH 2 and 4, and the dimension of a physical name and the node
// tags of elements, which Gmsh uses as indices unchecked; sections it has no use for are refused.
TEST(ReadMsh, CountsTheFileCannotHoldAreRefusedBeforeGmshAllocatesThem) {
  auto bin = [](auto v) { return std::string(reinterpret_cast<const char*>(&v), sizeof v); };
  const std::string v41 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const std::string v41b = "$MeshFormat\n4.1 1 8\n" + bin(std::int32_t(1)) + "\n$EndMeshFormat\n";
  const std::string v22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  const std::string v22b = "$MeshFormat\n2.2 1 8\n" + bin(std::int32_t(1)) + "\n$EndMeshFormat\n";
  const std::string node = "$Nodes\n1 1 1 1\n2 1 0 1\n1\n0 0 0\n$EndNodes\n";
  struct Case {
    std::string name, text, reason;
  };
  const std::vector<Case> cases = {
      {"total.msh", v41 + "$Nodes\n1 200000000 1 200000000\n2 1 0 200000000\n$EndNodes\n",
       "$Nodes declares 200000000 nodes in 27 bytes"},
      {"elements.msh", v41 + node + "$Elements\n1 1 1 1\n2 1 2 200000000\n1 1 1 1\n$EndElements\n",
       "$Elements: its blocks hold more elements than the 1 it declares"},
      {"binary_block.msh",  // 50 nodes fit as a count, not as 50 tags of 8 bytes
       v41b + "$Nodes\n" + bin(std::uint64_t(1)) + bin(std::uint64_t(50)) + bin(std::uint64_t(1)) +
           bin(std::uint64_t(50)) + bin(std::int32_t(2)) + bin(std::int32_t(1)) + bin(std::int32_t(0)) +
           bin(std::uint64_t(50)) + "\n$EndNodes\n" + std::string(40, '\n'),
       "$Nodes declares 50 nodes in a block in 51 bytes"},
      {"binary_tags.msh",
       v22b + "$Nodes\n1\n" + bin(std::int32_t(1)) + bin(0.0) + bin(0.0) + bin(0.0) + "\n$EndNodes\n$Elements\n1\n" +
           bin(std::int32_t(2)) + bin(std::int32_t(1)) + bin(std::int32_t(1) << 30) + "\n$EndElements\n",
       "$Elements declares 1073741824 tags of an element in 14 bytes"},
      // Gmsh's MSH 2 reader looks for the next section at the next line starting with '$':
      // a broken "$EndMeshFormat" does not hide the elements from it.
      {"broken_end.msh",
       "$MeshFormat\n2.2 1 8\n" + bin(std::int32_t(1)) + "\n$EndMeshFoXrmat\n$Elements\n1\n" + bin(std::int32_t(2)) +
           bin(std::int32_t(1)) + bin(std::int32_t(1) << 30) + "\n$EndElements\n",
       "$Elements declares 1073741824 tags of an element in 14 bytes"},
      // Gmsh does not check this count and goes on with an uninitialised one.
      {"no_count.msh", v22 + "$Elements\nx\n$EndElements\n", "$Elements does not start with its count"},
      {"periodic.msh", v41 + node + "$Periodic\n0\n$EndPeriodic\n",
       "section $Periodic is not supported: ValveFSI reads a plain mesh"},
      {"version3.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n",
       "MSH format version '3.0 0 8' is not supported (2.x and 4.x are)"},
      // Gmsh fills an array of the declared total from the blocks: it wrote past its end, and
      // the program crashed later (SIGSEGV).
      {"blocks.msh", v41 + "$Nodes\n1 1 1 1\n0 2 0 2\n1\n2\n0 0 0\n0 0 0\n$EndNodes\n",
       "$Nodes: its blocks hold more nodes than the 1 it declares"},
      // Gmsh's MSH 2 reader bounds a node array of tags 1..3 at 4: node 4 was read past its end.
      {"node_beyond.msh",
       v22 + "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n$Elements\n1\n1 2 2 9 1 1 2 4\n$EndElements\n",
       "$Elements names node 4, which $Nodes does not have"},
      // Gmsh looks nodes up by an int: this one read out of bounds (SIGSEGV).
      {"node_tag.msh", v41 + node + "$Elements\n1 1 1 1\n0 1 15 1\n1 4294967295\n$EndElements\n",
       "$Elements names node 4294967295, beyond the tags Gmsh can look up (2147483647)"},
      // A section named to a NUL byte ends where Gmsh sees it end: the walk goes on from there.
      {"nul_name.msh", v41 + "$En" + std::string(1, '\0') + "tities\n$EndEntities\n" +
                           "$Nodes\n1 200000000 1 200000000\n$EndNodes\n",
       "$Nodes declares 200000000 nodes in 11 bytes"},
      // Gmsh indexes an array of four dimensions with it: the program crashed (SIGSEGV).
      {"dimension.msh", v41 + "$PhysicalNames\n1\n9 3 \"walls\"\n$EndPhysicalNames\n" + node,
       "$PhysicalNames gives physical group 3 the dimension 9"},
  };
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const long rss_before = u.ru_maxrss;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& c : cases) {
    const fs::path f = write_file(c.name, c.text);
    EXPECT_EQ(message_of([&] { read_msh(f); }), f.string() + ": cannot read mesh (" + c.reason + ")");
    fs::remove(f);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  getrusage(RUSAGE_SELF, &u);
  std::printf("[ measured ] %zu files refused in %.2f s, peak memory grew by %ld kB\n", cases.size(), seconds,
              u.ru_maxrss - rss_before);
  EXPECT_LT(u.ru_maxrss - rss_before, 64 * 1024);
  EXPECT_LT(seconds, 5.0);
}

// Gmsh 4.8 kept its error count from one session to the next, and setOrder(2) did nothing while
// it was nonzero: after a file Gmsh failed to read, a good linear mesh read later in the same
// process came back "mesh has no triangles" (found by the fuzzing's coverage report).
TEST(ReadMsh, AFileGmshFailsOnDoesNotSpoilTheNextRead) {
  testing::internal::CaptureStderr();
  const fs::path bad = write_file("fails.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\nxx yy\n");
  const fs::path good = write_file("linear.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n"
                                                 "3 0 1 0\n$EndNodes\n$Elements\n4\n1 2 2 9 1 1 2 3\n"
                                                 "2 1 2 7 1 1 2\n3 1 2 7 1 2 3\n4 1 2 7 1 3 1\n$EndElements\n");
  EXPECT_EQ(message_of([&] { read_msh(bad); }).rfind(bad.string() + ": cannot read mesh (", 0), 0u);
  std::string m;
  Mesh mesh;
  try {
    mesh = read_msh(good);
  } catch (const std::exception& e) {
    m = e.what();
  }
  testing::internal::GetCapturedStderr();
  fs::remove(bad), fs::remove(good);
  EXPECT_EQ(m, "");
  EXPECT_EQ(mesh.num_nodes(), 6);  // raised to order 2
  EXPECT_EQ(mesh.cells.size(), 1u);
}

TEST(Quality, CheckCellsThrowsOnInvertedCells) {
  Mesh m;
  m.nodes = {Vector2d(0, 0), Vector2d(1, 0),   Vector2d(0, 1),
             Vector2d(0.5, 0), Vector2d(0.5, 0.5), Vector2d(0, 0.5)};
  m.cells = {{0, 1, 2, 3, 4, 5}};
  EXPECT_NO_THROW(check_cells(m, "hand"));
  EXPECT_NEAR(min_scaled_jacobian(m), 1.0, 1e-15);
  EXPECT_NEAR(cell_quality(m)[0], 2 * (std::sqrt(2.0) - 1), 1e-14);  // right isoceles

  m.cells = {{0, 2, 1, 5, 4, 3}};  // clockwise
  EXPECT_EQ(message_of([&] { check_cells(m, "hand"); }).rfind("hand: cell 0 is inverted (det J = -1", 0),
            0u);
  // Counter-clockwise vertices, but the mid node of edge 0-1 dragged far across: the map
  // folds over near vertex 0 although the vertex triangle is fine.
  m.cells = {{0, 1, 2, 3, 4, 5}};
  m.nodes[3] = Vector2d(0.5, 0.6);
  const std::string msg = message_of([&] { check_cells(m, "hand"); });
  EXPECT_EQ(msg.rfind("hand: cell 0 is inverted (det J = ", 0), 0u) << msg;
  EXPECT_LE(min_scaled_jacobian(m), 0.0);
}

// ------------------------------------------------------------------ mesh validation on read

// The fixtures of tests/bad_meshes/ (make_meshes.py): a unit-square channel, and four ways a
// .msh file can be broken that Gmsh reads without complaint. Each ran to "completed" before.
TEST(ReadMsh, BrokenMeshesAreRefusedNamingTheFirstOffendingCell) {
  const fs::path dir = fs::path(VALVEFSI_SOURCE_DIR) / "tests" / "bad_meshes";
  EXPECT_EQ(read_msh(dir / "square.msh").num_cells(), 8);
  const std::pair<const char*, const char*> broken[] = {
      {"tangled.msh", ": cell 3 (0.5, 0) (1, 0.5) (5, 5) and cell 6 (5, 5) (1, 1) (1, 0.5) lie on the same side of "
                      "their common edge (1, 0.5)-(5, 5): the mesh is tangled or folded, its cells overlap"},
      {"hole.msh", ": boundary edge (0.666667, 0.333333)-(0.333333, 0.333333) of cell 3 (0.333333, 0) (0.666667, "
                   "0.333333) (0.333333, 0.333333) is in no physical group: a hole in the mesh"},
      {"duplicate_triangle.msh", ": cell 8 (0.5, 0) (1, 0) (1, 0.5) duplicates cell 2"},
      {"tetrahedron.msh", ": element 17 is a 3D Tetrahedron 4 (nodes (0, 0, 0) (0.5, 0, 0) (0, 0.5, 0) (0.5, 0.5, 1)); "
                          "a 2D case takes triangles (and their boundary lines) only"},
      // A fuzzer's finding (MSH 2.2 with a second header after $EndElements): Gmsh keeps the
      // tetrahedron and drops its nodes, and threw a std::string when asked for them.
      {"undefined_node_tetrahedron.msh", ": element 1 is a 3D Tetrahedron 4 (nodes 1 (not in the file) 2 (not in the "
                                         "file) 3 (not in the file) 4 (not in the file)); a 2D case takes"},
  };
  for (const auto& [name, reason] : broken) {
    SCOPED_TRACE(name);
    const fs::path file = dir / name;
    const std::string m = message_of([&] { read_msh(file); });
    EXPECT_EQ(m.rfind(file.string() + reason, 0), 0u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

namespace {
// Straight P2 cells on the vertices (mid nodes appended), every boundary edge named.
Mesh straight_mesh(const std::vector<Vector2d>& vertices, const std::vector<std::array<int, 3>>& triangles) {
  Mesh m;
  m.nodes = vertices;
  std::map<std::pair<int, int>, int> mid, uses;
  auto mid_of = [&](int a, int b) {
    const auto key = std::pair{std::min(a, b), std::max(a, b)};
    ++uses[key];
    if (!mid.count(key)) mid[key] = m.num_nodes(), m.nodes.push_back(0.5 * (vertices[a] + vertices[b]));
    return mid[key];
  };
  for (const auto& t : triangles)
    m.cells.push_back({t[0], t[1], t[2], mid_of(t[0], t[1]), mid_of(t[1], t[2]), mid_of(t[2], t[0])});
  for (const auto& [key, n] : uses)
    if (n == 1) m.facets.push_back({key.first, key.second, mid[key]}), m.facet_group.push_back(1);
  m.group_tags = {{"wall", 1}};
  return m;
}
}  // namespace

TEST(CheckMeshTopology, OverlapsWithoutACommonEdgeAndPinchesAreRefused) {
  const std::vector<Vector2d> v = {{0, 0}, {1, 0}, {0, 1}, {0.2, 0.2}, {1.2, 0.2}, {0.2, 1.2}};
  EXPECT_NO_THROW(check_mesh_topology(straight_mesh(v, {{0, 1, 2}}), "one"));
  // Two triangles lying across each other, all their edges named walls: the boundary crosses.
  EXPECT_EQ(message_of([&] { check_mesh_topology(straight_mesh(v, {{0, 1, 2}, {3, 4, 5}}), "two"); })
                .rfind("two: boundary edges ", 0),
            0u);
  EXPECT_NE(message_of([&] { check_mesh_topology(straight_mesh(v, {{0, 1, 2}, {3, 4, 5}}), "two"); })
                .find(" cross: the mesh overlaps itself"),
            std::string::npos);
  // Two triangles touching at one vertex.
  const std::vector<Vector2d> w = {{0, 0}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  EXPECT_EQ(message_of([&] { check_mesh_topology(straight_mesh(w, {{0, 1, 2}, {0, 3, 4}}), "pinch"); }),
            "pinch: the boundary touches itself at node (0, 0) (4 boundary edges meet there)");
  // A third triangle on an edge of two others.
  const std::vector<Vector2d> u = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.8, 0.2}};
  EXPECT_EQ(message_of([&] { check_mesh_topology(straight_mesh(u, {{0, 1, 2}, {0, 2, 3}, {0, 4, 2}}), "three"); })
                .rfind("three: edge (0, 0)-(1, 1) is shared by 3 cells (0, 1, 2): cells overlap", 0),
            0u);
}

TEST(CheckMeshTopology, TheGeneratedCylinderChannelPasses) {
  EXPECT_NO_THROW(check_mesh_topology(base().mesh, "channel_cylinder"));
}
