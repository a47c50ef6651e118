#include "mesh/block_channel.hpp"

#include "mesh/geometry_error.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/msh_reader.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace valvefsi::mesh {

namespace {
const std::string kWhat = "block_channel";
enum Tag : int { kFluidTag = 1, kInletTag = 2, kOutletTag = 3, kWallTag = 4, kBlockTag = 5 };

void require(bool ok, const std::string& reason) {
  if (!ok) throw std::runtime_error(kWhat + ": " + reason);
}

void validate(const BlockChannelGeometry& g) {
  check_block_channel(g);
  require(g.block_length > 0, "block_length must be positive");
  require(g.gap > 0 && 2 * g.gap < g.height, "gap must be in (0, height/2)");
  require(g.block_x - g.block_length / 2 > 0 && g.block_x + g.block_length / 2 < g.length,
          "the block (centre x " + std::to_string(g.block_x) + " m) must lie strictly between inlet and outlet");
}

}  // namespace

void check_block_channel(const BlockChannelGeometry& g) {
  for (const auto& [name, v] : {std::pair{"length", g.length}, std::pair{"height", g.height},
                                std::pair{"h_far", g.h_far}, std::pair{"h_gap", g.h_gap}})
    require_positive(kWhat, name, v);
  require_size_within(kWhat, "h_far", g.h_far, "height", g.height);
  require_size_within(kWhat, "h_gap", g.h_gap, "height", g.height);
}

namespace {

int classify_curve(const BlockChannelGeometry& g, int curve) {
  double x, y, z;
  gmsh::model::occ::getCenterOfMass(1, curve, x, y, z);
  const double tol = 1e-9 * g.length;
  if (std::abs(x) < tol) return kInletTag;
  if (std::abs(x - g.length) < tol) return kOutletTag;
  if (std::abs(y) < tol || std::abs(y - g.height) < tol) return kWallTag;
  return kBlockTag;
}
}  // namespace

Mesh mesh_block_channel(const BlockChannelGeometry& g) {
  validate(g);
  return mesh_with_gmsh(kWhat, [&] {
    namespace occ = gmsh::model::occ;
    const int channel = occ::addRectangle(0, 0, 0, g.length, g.height);
    const int block = occ::addRectangle(g.block_x - g.block_length / 2, g.gap, 0, g.block_length, g.height - 2 * g.gap);
    gmsh::vectorpair fluid;
    std::vector<gmsh::vectorpair> map;
    occ::cut({{2, channel}}, {{2, block}}, fluid, map);
    occ::synchronize();
    require(fluid.size() == 1, "the cut did not give one fluid surface");
    std::map<int, std::vector<int>> curves;
    gmsh::vectorpair all;
    gmsh::model::getEntities(all, 1);
    for (const auto& dt : all) curves[classify_curve(g, dt.second)].push_back(dt.second);
    const std::pair<int, const char*> groups[] = {
        {kInletTag, "inlet"}, {kOutletTag, "outlet"}, {kWallTag, "wall"}, {kBlockTag, "block"}};
    for (const auto& [tag, name] : groups) {
      require(!curves[tag].empty(), std::string("no curve for ") + name);
      gmsh::model::addPhysicalGroup(1, curves[tag], tag);
      gmsh::model::setPhysicalName(1, tag, name);
    }
    gmsh::model::addPhysicalGroup(2, {fluid[0].second}, kFluidTag);
    gmsh::model::setPhysicalName(2, kFluidTag, "fluid");

    // Small cells on the block and through the gaps (at least three across), growing to
    // h_far over a block length.
    namespace field = gmsh::model::mesh::field;
    const double h_gap = std::min(g.h_gap, g.gap / 3);
    const int dist = field::add("Distance");
    field::setNumbers(dist, "CurvesList", std::vector<double>(curves[kBlockTag].begin(), curves[kBlockTag].end()));
    field::setNumber(dist, "NumPointsPerCurve", std::ceil(2 * std::max(g.block_length, g.height) / h_gap) + 2);
    const int thr = field::add("Threshold");
    field::setNumber(thr, "InField", dist);
    field::setNumber(thr, "SizeMin", h_gap);
    field::setNumber(thr, "SizeMax", g.h_far);
    field::setNumber(thr, "DistMin", g.gap);
    field::setNumber(thr, "DistMax", g.gap + g.block_length);
    field::setAsBackgroundMesh(thr);
    generate_curved_triangles_from_fields();
  });
}

}  // namespace valvefsi::mesh
