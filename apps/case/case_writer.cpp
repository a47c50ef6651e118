// The resolved case: every table the case has, each with the keys that apply to it, written
// from the key declarations (*_keys.cpp). read_case reads it back equal (tests/test_case.cpp).
#include "apps/case/case_config.hpp"
#include "apps/case/case_keys.hpp"
#include "apps/case/key_table.hpp"

#include <sstream>

namespace valvefsi::cases {
namespace {
using namespace detail;

// Where the resolved case goes: TOML text (to_toml), or a list of settings (case_settings).
struct CaseSink {
  std::ostringstream* text = nullptr;
  std::vector<CaseSetting>* settings = nullptr;
  template <class S>
  void table(const std::string& header, const Table<S>& t, const S& in, const CaseConfig& c) {
    if (text) *text << "\n[" << header << "]\n", write_table(*text, t, in, c);
    if (settings)
      for_each_written(t, in, c, [&](const Key<S>& k, const std::string& value) {
        settings->push_back({header + "." + std::string(k.name), value, k.restart});
      });
  }
  void comment(const std::string& line) {
    if (text) *text << line;
  }
};

// The generated mesh's table; what [body] fills in is a comment, as it is not a key.
void write_generated_mesh(CaseSink& o, const CaseConfig& c) {
  const MeshConfig& m = c.mesh;
  const std::string header = "mesh." + std::string(name_of(m.source, kMeshSources));
  if (m.source == MeshSource::ChannelCylinder) o.table(header, kChannelCylinderTable, m.channel_cylinder, c);
  if (m.source == MeshSource::ChannelCylinder3d) o.table(header, kChannelCylinder3dTable, m.channel_cylinder_3d, c);
  if (m.source == MeshSource::ValveChannel) {
    const ValveChannelParams& g = m.valve_channel;
    o.table(header, kValveChannelTable, g, c);
    o.comment("# from [body]: leaflet_length = " + fmt(g.leaflet_length) + ", leaflet_thickness = " +
              fmt(g.leaflet_thickness) + ", hinge_x = " + fmt(g.hinge_x.value_or(g.inflow_length)) +
              ", hinge_offset = " + fmt(g.hinge_offset) + ", initial theta = " + fmt(g.theta) + "\n");
  }
  if (m.source == MeshSource::Geometry) {
    o.table(header, kGeometryTable, m.geometry, c);
    for (const auto& b : m.geometry.bodies)
      o.comment("# from [body]: " + b.group + " = " + (b.shape.empty() ? std::string("its URDF box") : b.shape.string()) +
                " at the joint (" + fmt(b.origin.x()) + ", " +
                fmt(b.origin.y()) + "), initial angle " + fmt(b.angle) + " rad\n");
  }
  if (m.source == MeshSource::BlockChannel) {
    const BlockChannelParams& g = m.block_channel;
    o.table(header, kBlockChannelTable, g, c);
    o.comment("# from [body]: block_length = " + fmt(g.block_length) + ", gap = " + fmt(g.gap) +
              ", block_x = " + fmt(g.block_x) + "\n");
  }
  if (m.source == MeshSource::BileafletChannel) {
    const BileafletChannelParams& g = m.bileaflet_channel;
    o.table(header, kBileafletChannelTable, g, c);
    o.comment("# from [body]: leaflet_chord = " + fmt(g.leaflet_chord) + ", leaflet_thickness = " +
              fmt(g.leaflet_thickness) + ", pivot_offset = " + fmt(g.pivot_offset) + ", pivot_y = " + fmt(g.pivot_y) +
              ", initial phi = " + fmt(g.phi_upper) + " / " + fmt(g.phi_lower) + " rad\n");
  }
}

void write_body_tables(CaseSink& o, const CaseConfig& c) {
  if (!c.body.present) return;
  o.table("body", kBodyTable, c.body, c);
  o.table("mesh_motion", kMeshMotionTable, c.mesh_motion, c);
  if (c.beam.present) o.table("beam", kBeamTable, c.beam, c);
  if (c.contact.present) o.table("contact", kContactTable, c.contact, c);
  o.table("coupling", kCouplingTable, c.coupling, c);
}

void write_case(CaseSink& o, const CaseConfig& c) {
  o.comment("# Resolved case (defaults filled, --set overrides applied). SI units; see cases/KEYS.md.\n");
  o.table("case", kCaseTable, c, c);
  o.table("mesh", kMeshTable, c.mesh, c);
  write_generated_mesh(o, c);
  o.table("fluid", kFluidTable, c.fluid, c);
  for (const BoundaryConfig& b : c.boundaries) {
    const std::string header = "boundary." + toml_key(b.name);
    o.table(header, kBoundaryTable, b, c);
    if (b.closed_phase.present) o.table(header + ".closed_phase", kClosedPhaseTable, b.closed_phase, c);
  }
  o.table("time", kTimeTable, c.time, c);
  o.table("newton", kNewtonTable, c.newton, c);
  // Left out at its default, so that the resolved case of a UMFPACK run reads as it always did.
  if (!(c.linear_solver == LinearSolverConfig{})) o.table("linear_solver", kLinearSolverTable, c.linear_solver, c);
  o.table("forces", kForcesTable, c.forces, c);
  o.table("output", kOutputTable, c.output, c);
  write_body_tables(o, c);
  if (c.indices.present) o.table("indices", kIndicesTable, c.indices, c);
}

}  // namespace

std::string to_toml(const CaseConfig& c) {
  std::ostringstream text;
  CaseSink sink{&text, nullptr};
  write_case(sink, c);
  return text.str();
}

std::vector<CaseSetting> case_settings(const CaseConfig& c) {
  std::vector<CaseSetting> settings;
  CaseSink sink{nullptr, &settings};
  write_case(sink, c);
  return settings;
}

}  // namespace valvefsi::cases
