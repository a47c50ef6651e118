// [boundary.NAME] and [boundary.NAME.closed_phase]: which boundaries a mesh takes, and the
// rules between a boundary's values (its keys: boundary_keys.cpp).
#include "apps/case/case_keys.hpp"
#include "apps/case/case_sections.hpp"
#include "apps/case/key_table.hpp"

#include <cmath>

namespace valvefsi::cases::detail {
namespace {

using TF = TimeFunction;

bool periodic(const BoundaryConfig& b) {
  const bool driven = b.type == BoundaryType::Velocity || b.type == BoundaryType::Pressure;
  return driven && (b.time_function == TF::AorticPulse || b.time_function == TF::SystolicPulse ||
                    b.time_function == TF::MitralPulse);
}

// The mitral pulse's waves in order and within the period; its closing backflow is none
// unless given (the systolic pulse's default backflow would close a mitral valve).
void check_mitral(const Scope& b, BoundaryConfig& bc) {
  if (bc.a_start < bc.e_duration)
    b.fail("a_start", "the A wave must start after the E wave ends (e_duration = " + fmt(bc.e_duration) + " s), got " +
                          fmt(bc.a_start));
  if (bc.a_start + bc.a_duration > bc.period)
    b.fail("a_duration", "a_start + a_duration must not exceed the period " + fmt(bc.period));
  if (!b.has("backflow_duration")) bc.backflow_duration = 0;
  if (!b.has("backflow_fraction")) bc.backflow_fraction = 0;
  if (bc.a_start + bc.a_duration + bc.backflow_duration > bc.period)
    b.fail("backflow_duration", "a_start + a_duration + backflow_duration must not exceed the period " + fmt(bc.period));
}

// The rules between a boundary's values, once its keys are read.
void check_waveform(const Scope& b, BoundaryConfig& bc) {
  if (periodic(bc) && !b.has("period"))
    b.fail("period", "required key is missing with time_function = " + quote(name_of(bc.time_function, kTimeFunctions)));
  if (bc.time_function == TF::AorticPulse) bc.peak_velocity = 1.0;  // the pulse is the velocity itself
  // A phase: start_time = 1e300 passed, and start_time + t rounded to start_time for every t.
  if (bc.time_function == TF::AorticPulse && !(bc.start_time >= 0 && bc.start_time < bc.period))
    b.fail("start_time", "must be in [0, period) = [0, " + fmt(bc.period) + ") s (a phase), got " + fmt(bc.start_time));
  if (bc.time_function == TF::MitralPulse) check_mitral(b, bc);
  if (bc.time_function == TF::SystolicPulse && bc.systole_duration + bc.backflow_duration > bc.period)
    b.fail("backflow_duration", "systole_duration + backflow_duration must not exceed the period " + fmt(bc.period));
  const double n = std::hypot(bc.direction[0], bc.direction[1]);
  if (std::abs(n - 1.0) > 1e-14) bc.direction = {bc.direction[0] / n, bc.direction[1] / n};
  if (bc.profile == Profile::Parabolic && bc.profile_from == bc.profile_to)
    b.fail("profile_to", "must differ from profile_from (the parabola vanishes at both), got " + fmt_point(bc.profile_to));
}

// [boundary.NAME.closed_phase]: the phase must start once the velocity waveform is zero for
// the rest of the period, so that switching the inlet to a pressure boundary changes nothing
// at that instant.
void read_closed_phase(const Scope& s, BoundaryConfig& bc, const CaseConfig& c) {
  reject_unknown(s, kClosedPhaseTable);
  const bool systolic = bc.time_function == TF::SystolicPulse;
  if (!systolic && bc.time_function != TF::MitralPulse)
    s.fail("start", "a closed phase needs a periodic waveform: time_function = \"systolic_pulse\" or \"mitral_pulse\"");
  ClosedPhaseConfig& cp = bc.closed_phase;
  cp.present = true;
  read_keys(s, kClosedPhaseTable, cp, c);
  const double flow_ends =
      systolic ? bc.systole_duration + bc.backflow_duration : bc.a_start + bc.a_duration + bc.backflow_duration;
  if (cp.start < flow_ends - 1e-12)
    s.fail("start", "must be >= " + fmt(flow_ends) + " s, where the velocity waveform has ended, got " + fmt(cp.start));
  if (cp.start + 2 * cp.ramp > bc.period)
    s.fail("ramp", "start + 2 ramp must not exceed the period " + fmt(bc.period) + " (the pressure rises and falls back)");
}

BoundaryConfig read_boundary(const Scope& b, const std::string& name, const CaseConfig& c) {
  BoundaryConfig bc;
  bc.name = name;
  read_table(b, kBoundaryTable, bc, c);
  check_waveform(b, bc);
  if (auto cp = b.sub("closed_phase")) {
    if (bc.type != BoundaryType::Velocity)
      b.fail("closed_phase", "only allowed on a velocity boundary (the inlet turns into a pressure boundary from its start)");
    read_closed_phase(*cp, bc, c);
  }
  return bc;
}

}  // namespace

void read_boundaries(const Scope& top, CaseConfig& c) {
  auto bs = top.sub("boundary");
  const std::string need = "at least one [boundary.NAME] table is required";
  if (!bs) top.fail("boundary", need);
  const Scope& s = *bs;
  if (s.table().empty()) top.fail("boundary", need);
  const MeshSource source = c.mesh.source;
  // A file's and a geometry's boundary names are the mesh's: checked when it is made (case_mesh.cpp).
  const bool generated = source != MeshSource::File && source != MeshSource::Geometry;
  const bool valve = source == MeshSource::ValveChannel || source == MeshSource::BlockChannel ||
                     source == MeshSource::BileafletChannel;
  std::vector<std::string_view> names(kChannelCylinderBoundaries.begin(), kChannelCylinderBoundaries.end());
  if (valve) names.assign(kValveChannelBoundaries.begin(), kValveChannelBoundaries.end());
  const std::string mesh_name(name_of(source, kMeshSources));
  std::string listed;
  for (auto n : names) listed += (listed.empty() ? "" : ", ") + std::string(n);
  c.boundaries.clear();
  for (auto&& [k, node] : s.table()) {
    std::string name(k.str());
    const bool body_surface = source == MeshSource::Geometry && c.body.present && name == c.body.surface;
    if (body_surface || (valve && (name == "leaflet" || name == "block" || name == "leaflet_upper" || name == "leaflet_lower")))
      s.fail(name, "is the body's surface ([body]): its velocity is the body's, it takes no [boundary] table");
    if (generated && std::find(names.begin(), names.end(), name) == names.end())
      s.fail(name, "unknown boundary: the " + mesh_name + " mesh has " + listed + did_you_mean(name, names));
    if (!node.is_table()) s.fail(name, "expected a table [boundary." + name + "], got " + type_name(node.type()));
    c.boundaries.push_back(read_boundary(*s.sub(name), name, c));
  }
  if (generated)
    for (std::string_view g : names)
      if (!s.has(g))
        s.fail(g, "missing: the " + mesh_name + " mesh has " + listed + " and each needs a [boundary.NAME] table");
}

}  // namespace valvefsi::cases::detail
