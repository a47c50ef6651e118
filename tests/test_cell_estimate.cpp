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
