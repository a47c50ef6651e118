// mesh.max_cells against a generated mesh's cell count, estimated from its sizes before Gmsh
// runs (mesh/cell_estimate.hpp): a case whose sizes ask for more is refused, naming the key
// that makes most of the cells (or size_scale, when the sizes as given would fit).
#include "apps/case/case_keys.hpp"
#include "apps/case/case_sections.hpp"
#include "apps/case/scaled_geometry.hpp"

#include "mesh/cell_estimate.hpp"

#include <cmath>
#include <cstdio>

namespace valvefsi::cases {

// A tetrahedron of edge h has volume h³/(6√2), so a size field h(x) makes about
// 6√2 ∫ dV / h(x)³ cells: the far field over the channel, plus the cylinder's band, where h
// grows linearly from h_cylinder to h_far over refine_distance (integrated by the midpoint rule
// over shells of area 2π(r + s) H), bounded by the whole channel at h_cylinder.
mesh::CellEstimate estimate_cells(const ChannelCylinder3dParams& g) {
  const double per_volume = 6 * std::sqrt(2.0), H = g.height;
  const double volume = g.length * H * H - M_PI * g.radius * g.radius * H;
  mesh::CellEstimate e;
  e.parts.push_back({{"h_far"}, per_volume * volume / std::pow(g.h_far, 3)});
  double band = 0;
  const int n = 200;
  for (int k = 0; k < n; ++k) {
    const double s = (k + 0.5) * g.refine_distance / n;
    const double h = std::min(g.h_far, g.h_cylinder + (g.h_far - g.h_cylinder) * s / g.refine_distance);
    band += 2 * M_PI * (g.radius + s) * H * (g.refine_distance / n) / std::pow(h, 3);
  }
  const double whole = volume / std::pow(g.h_cylinder, 3);
  e.parts.push_back({band < whole ? std::vector<std::string>{"h_cylinder", "refine_distance"}
                                  : std::vector<std::string>{"refine_distance", "h_cylinder"},
                     per_volume * std::min(band, whole)});
  e.cells = e.parts[0].cells + e.parts[1].cells;
  return e;
}

}  // namespace valvefsi::cases

namespace valvefsi::cases::detail {
namespace {
using cases::estimate_cells;
using mesh::estimate_cells;

// "about 2.9e+06", or "more than 1e+300" for sizes whose 1/h² overflows.
std::string cells_text(double n) {
  if (!std::isfinite(n) || n > 1e300) return "more than 1e+300";
  char buf[32];
  std::snprintf(buf, sizeof buf, "about %.3g", n);
  return buf;
}

// The key's value in the case as the messages write numbers ("100", not TOML's "100.0").
template <class G>
std::string value_of(const Table<G>& t, const G& g, const std::string& name) {
  for (const auto& group : t.groups)
    for (const auto& k : group.keys)
      if (k.name == name) {
        std::string text = k.field.toml(g);
        if (text.size() > 2 && text.ends_with(".0")) text.resize(text.size() - 2);
        return text;
      }
  return "?";
}

template <class G>
void check_estimate(const Scope& top, const CaseConfig& c, const Table<G>& table, const std::string& table_name,
                    const G& given, const G& scaled) {
  const double limit = c.mesh.max_cells;
  const mesh::CellEstimate e = estimate_cells(scaled);
  if (e.cells <= limit) return;
  const auto& part = e.largest();
  const std::string& first = part.parameters.front();
  std::string others;
  for (std::size_t i = 1; i < part.parameters.size(); ++i) others += (others.empty() ? " with " : " and ") + part.parameters[i];
  const bool scale = c.mesh.size_scale != 1 && estimate_cells(given).cells <= limit;
  const std::string why = cells_text(e.cells) + " cells (estimated from the element sizes; " +
                          cells_text(part.cells) + " from mesh." + table_name + "." + first + others +
                          (c.mesh.size_scale != 1 ? ", times size_scale" : "") + "), more than mesh.max_cells = " +
                          std::to_string(c.mesh.max_cells) + " (about 50 KB of memory each in a run)";
  if (scale) top.fail("mesh.size_scale", "asks for " + why + ", got " + fmt(c.mesh.size_scale));
  top.fail("mesh." + table_name + "." + first, "asks for " + why + ", got " + value_of(table, given, first));
}

}  // namespace

void check_cell_limit(const Scope& top, const CaseConfig& c) {
  const MeshConfig& m = c.mesh;
  switch (m.source) {
    case MeshSource::ChannelCylinder:
      return check_estimate(top, c, kChannelCylinderTable, "channel_cylinder", m.channel_cylinder,
                            scaled_channel_cylinder(m));
    case MeshSource::ValveChannel:
      return check_estimate(top, c, kValveChannelTable, "valve_channel", m.valve_channel, scaled_valve_channel(m));
    case MeshSource::BlockChannel:
      return check_estimate(top, c, kBlockChannelTable, "block_channel", m.block_channel, scaled_block_channel(m));
    case MeshSource::BileafletChannel:
      return check_estimate(top, c, kBileafletChannelTable, "bileaflet_channel", m.bileaflet_channel,
                            scaled_bileaflet_channel(m));
    case MeshSource::ChannelCylinder3d:
      return check_estimate(top, c, kChannelCylinder3dTable, "channel_cylinder_3d", m.channel_cylinder_3d,
                            scaled_channel_cylinder_3d(m));
    case MeshSource::File:
    case MeshSource::Geometry:
      return;  // counted when read or meshed (apps/case_mesh.cpp)
  }
}

}  // namespace valvefsi::cases::detail
