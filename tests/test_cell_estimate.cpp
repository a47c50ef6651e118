// mesh/cell_estimate: the cell count estimated from the size keys against the count Gmsh
// makes, for the shipped cases' meshes at three mesh sizes: an over-estimate, and not by much
// more than the documented factor (so mesh.max_cells refuses what is too large, not what fits).
#include "apps/case/case_config.hpp"
#include "apps/case/scaled_geometry.hpp"
#include "apps/case_mesh.hpp"
#include "mesh/cell_estimate.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace valvefsi;

namespace {

const fs::path kCases = fs::path(VALVEFSI_SOURCE_DIR) / "cases";

mesh::CellEstimate estimate_of(const cases::CaseConfig& c) {
  using S = cases::MeshSource;
  switch (c.mesh.source) {
    case S::ChannelCylinder: return mesh::estimate_cells(cases::scaled_channel_cylinder(c.mesh));
    case S::ValveChannel: return mesh::estimate_cells(cases::scaled_valve_channel(c.mesh));
    case S::BlockChannel: return mesh::estimate_cells(cases::scaled_block_channel(c.mesh));
    case S::BileafletChannel: return mesh::estimate_cells(cases::scaled_bileaflet_channel(c.mesh));
    case S::ChannelCylinder3d: return cases::estimate_cells(cases::scaled_channel_cylinder_3d(c.mesh));
    case S::File:
    case S::Geometry: break;  // counted once meshed
  }
  return {};
}

void expect_over_estimate(const std::string& name, double size_scale) {
  const auto c = cases::read_case(kCases / (name + ".toml"), {"mesh.size_scale=" + std::to_string(size_scale)});
  const mesh::CellEstimate e = estimate_of(c);
  const double est = e.cells, cells = app::build_case_mesh(c).num_cells();
  for (const auto& p : e.parts) std::printf("    %.0f from %s\n", p.cells, p.parameters.front().c_str());
  std::printf("[ measured ] %s, size_scale %.2f: %.0f cells, estimate %.0f (%.2f times)\n", name.c_str(), size_scale,
              cells, est, est / cells);
  EXPECT_GE(est, cells);
  EXPECT_LE(est, 6 * cells);
}

}  // namespace

class CellEstimate : public testing::TestWithParam<std::string> {};

TEST_P(CellEstimate, OverEstimatesTheCellsGmshMakes) {
  for (double k : {2.0, 1.0, 0.5}) expect_over_estimate(GetParam(), k);
}

INSTANTIATE_TEST_SUITE_P(ShippedCases, CellEstimate,
                         testing::Values("cylinder_2d1", "tue_validation", "flexible_leaflet_ch11", "gap_block",
                                         "bileaflet_2d_straight", "bileaflet_2d_expanding"));

// The 3D channel's estimate (a tetrahedron per h³/(6√2) of the size field) against Gmsh's
// tetrahedra, at 1.6 and 2.4 times the shipped 3D-1Z sizes (4 000 to 13 000 cells; the shipped
// mesh itself takes a minute to make).
TEST(CellEstimate3d, OverEstimatesTheTetrahedraGmshMakes) {
  for (double k : {2.4, 1.6}) {
    const auto c = cases::read_case(kCases / "cylinder_3d1z.toml", {"mesh.size_scale=" + std::to_string(k)});
    const mesh::CellEstimate e = estimate_of(c);
    const double cells = app::build_case_tet_mesh(c).num_cells();
    std::printf("[ measured ] cylinder_3d1z, size_scale %.2f: %.0f cells, estimate %.0f (%.2f times)\n", k, cells,
                e.cells, e.cells / cells);
    EXPECT_GE(e.cells, cells);
    EXPECT_LE(e.cells, 6 * cells);
  }
}
