// The resolved case: every table the case has, each with the keys that apply to it, written
// from the key declarations (*_keys.cpp). read_case reads it back equal (tests/test_case.cpp).
#include "apps/case/case_config.hpp"
#include "apps/case/case_keys.hpp"
#include "apps/case/key_table.hpp"

#include <sstream>

namespace valvefsi::cases {
namespace {
using namespace detail;

template <class S>
void write(std::ostream& o, const std::string& header, const Table<S>& t, const S& in, const CaseConfig& c) {
  o << "\n[" << header << "]\n";
  write_table(o, t, in, c);
}

// The generated mesh's table; what [body] fills in is a comment, as it is not a key.
void write_generated_mesh(std::ostream& o, const CaseConfig& c) {
  const MeshConfig& m = c.mesh;
  const std::string header = "mesh." + std::string(name_of(m.source, kMeshSources));
  if (m.source == MeshSource::ChannelCylinder) write(o, header, kChannelCylinderTable, m.channel_cylinder, c);
  if (m.source == MeshSource::ValveChannel) {
    const ValveChannelParams& g = m.valve_channel;
    write(o, header, kValveChannelTable, g, c);
    o << "# from [body]: leaflet_length = " << fmt(g.leaflet_length) << ", leaflet_thickness = "
      << fmt(g.leaflet_thickness) << ", hinge_x = " << fmt(g.hinge_x.value_or(g.inflow_length))
      << ", hinge_offset = " << fmt(g.hinge_offset) << ", initial theta = " << fmt(g.theta) << "\n";
  }
  if (m.source == MeshSource::BlockChannel) {
    const BlockChannelParams& g = m.block_channel;
    write(o, header, kBlockChannelTable, g, c);
    o << "# from [body]: block_length = " << fmt(g.block_length) << ", gap = " << fmt(g.gap)
      << ", block_x = " << fmt(g.block_x) << "\n";
  }
  if (m.source == MeshSource::BileafletChannel) {
    const BileafletChannelParams& g = m.bileaflet_channel;
    write(o, header, kBileafletChannelTable, g, c);
    o << "# from [body]: leaflet_chord = " << fmt(g.leaflet_chord) << ", leaflet_thickness = " << fmt(g.leaflet_thickness)
      << ", pivot_offset = " << fmt(g.pivot_offset) << ", pivot_y = " << fmt(g.pivot_y)
      << ", initial phi = " << fmt(g.phi_upper) << " / " << fmt(g.phi_lower) << " rad\n";
  }
}

void write_body_tables(std::ostream& o, const CaseConfig& c) {
  if (!c.body.present) return;
  write(o, "body", kBodyTable, c.body, c);
  write(o, "mesh_motion", kMeshMotionTable, c.mesh_motion, c);
  if (c.beam.present) write(o, "beam", kBeamTable, c.beam, c);
  if (c.contact.present) write(o, "contact", kContactTable, c.contact, c);
  write(o, "coupling", kCouplingTable, c.coupling, c);
}

}  // namespace

std::string to_toml(const CaseConfig& c) {
  std::ostringstream o;
  o << "# Resolved case (defaults filled, --set overrides applied). SI units; see cases/KEYS.md.\n";
  write(o, "case", kCaseTable, c, c);
  write(o, "mesh", kMeshTable, c.mesh, c);
  write_generated_mesh(o, c);
  write(o, "fluid", kFluidTable, c.fluid, c);
  for (const BoundaryConfig& b : c.boundaries) {
    const std::string header = "boundary." + toml_key(b.name);
    write(o, header, kBoundaryTable, b, c);
    if (b.closed_phase.present) write(o, header + ".closed_phase", kClosedPhaseTable, b.closed_phase, c);
  }
  write(o, "time", kTimeTable, c.time, c);
  write(o, "newton", kNewtonTable, c.newton, c);
  write(o, "forces", kForcesTable, c.forces, c);
  write(o, "output", kOutputTable, c.output, c);
  write_body_tables(o, c);
  if (c.indices.present) write(o, "indices", kIndicesTable, c.indices, c);
  return o.str();
}

}  // namespace valvefsi::cases
