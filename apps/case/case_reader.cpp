// Reading, validating and writing case files (see cases/KEYS.md for every key).
#include "apps/case/case_config.hpp"
#include "apps/case/toml_scope.hpp"
#include "apps/case/valve_sections.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <set>
#include <sstream>
#include <utility>

namespace valvefsi::cases {
namespace {
using namespace detail;

// ---------------------------------------------------------------- overrides

void apply_override(toml::table& root, const std::string& text, const std::string& file,
                    std::set<std::string>& overridden) {
  auto malformed = [&]() -> CaseError {
    return CaseError(file, "", one_line("--set '" + text + "': expected key=value"));
  };
  auto eq = text.find('=');
  if (eq == std::string::npos) throw malformed();
  std::string key = trim(std::string_view(text).substr(0, eq));
  std::string value = trim(std::string_view(text).substr(eq + 1));
  std::vector<std::string> parts;
  for (std::size_t b = 0;;) {
    auto d = key.find('.', b);
    parts.push_back(trim(std::string_view(key).substr(b, d == std::string::npos ? d : d - b)));
    // A quoted TOML key part (boundary."2".type) names the same table as the bare one.
    auto& part = parts.back();
    if (part.size() >= 2 && (part.front() == '"' || part.front() == '\'') && part.back() == part.front())
      part = part.substr(1, part.size() - 2);
    if (parts.back().empty()) throw malformed();
    if (d == std::string::npos) break;
    b = d + 1;
  }

  // The value as TOML; a bare word that is not TOML is taken as a string.
  toml::table doc;
  try {
    doc = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    doc = toml::table{};
  }
  if (doc.size() != 1 || !doc.contains("v")) doc = toml::table{{"v", value}};

  toml::table* t = &root;
  std::string path;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    path += (path.empty() ? "" : ".") + parts[i];
    toml::node* n = t->get(parts[i]);
    if (!n) n = t->insert_or_assign(parts[i], toml::table{}).first->second.as_table();
    if (!n->is_table())
      throw CaseError(file, path,
                      one_line("--set '" + text + "': '" + path + "' is " + type_name(n->type()) +
                               ", not a table"));
    t = n->as_table();
  }
  t->insert_or_assign(parts.back(), std::move(*doc.get("v")));
  std::string dotted;
  for (const auto& part : parts) dotted += (dotted.empty() ? "" : ".") + part;
  overridden.insert(dotted);
}

// ---------------------------------------------------------------- sections

void read_mesh(const Scope& top, const std::filesystem::path& case_file, MeshConfig& m) {
  auto ms = top.sub("mesh");
  if (!ms) return;  // all defaults: the generated channel_cylinder mesh
  const Scope& s = *ms;
  s.only({"source", "file", "order", "size_scale"}, {"channel_cylinder", "valve_channel", "block_channel", "bileaflet_channel"});
  s.enumeration("source", m.source, kMeshSources);
  if (s.integer("order", m.order) && m.order != 1 && m.order != 2)
    s.fail("order", "must be 1 or 2, got " + std::to_string(m.order));
  positive(s, "size_scale", m.size_scale, "");
  if (m.source != MeshSource::ValveChannel && s.has("valve_channel"))
    s.fail("valve_channel", "only allowed when mesh.source = \"valve_channel\"");
  if (m.source != MeshSource::BlockChannel && s.has("block_channel"))
    s.fail("block_channel", "only allowed when mesh.source = \"block_channel\"");
  if (m.source != MeshSource::BileafletChannel && s.has("bileaflet_channel"))
    s.fail("bileaflet_channel", "only allowed when mesh.source = \"bileaflet_channel\"");
  if (m.source != MeshSource::ChannelCylinder && s.has("channel_cylinder"))
    s.fail("channel_cylinder", "only allowed when mesh.source = \"channel_cylinder\"");

  if (m.source == MeshSource::File) {
    if (s.has("size_scale")) s.fail("size_scale", "only allowed for a generated mesh, not mesh.source = \"file\"");
    std::string f;
    if (!s.string("file", f)) s.fail("file", "required when mesh.source = \"file\"");
    if (f.empty()) s.fail("file", "must not be empty");
    std::filesystem::path p(f);
    if (p.is_relative()) p = case_file.parent_path() / p;
    p = std::filesystem::absolute(p).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
      s.fail("file", "mesh file not found: " + p.string() + " (relative paths are taken from the "
                     "case file's folder)");
    m.file = p;
    return;
  }

  if (s.has("file")) s.fail("file", "only allowed when mesh.source = \"file\"");
  if (m.source == MeshSource::ValveChannel) {
    if (auto vs = s.sub("valve_channel")) read_valve_channel(*vs, m.valve_channel);
    return;
  }
  if (m.source == MeshSource::BlockChannel) {
    if (auto bs = s.sub("block_channel")) read_block_channel(*bs, m.block_channel);
    return;
  }
  if (m.source == MeshSource::BileafletChannel) {
    if (auto bs = s.sub("bileaflet_channel")) read_bileaflet_channel(*bs, m.bileaflet_channel);
    return;
  }
  auto cs = s.sub("channel_cylinder");
  if (!cs) return;
  const Scope& c = *cs;
  ChannelCylinderParams& g = m.channel_cylinder;
  c.only({"length", "height", "center", "radius", "h_far", "h_cylinder", "h_wake", "wake_length",
          "refine_distance"});
  positive(c, "length", g.length, "m");
  positive(c, "height", g.height, "m");
  c.point("center", g.center, "m");
  positive(c, "radius", g.radius, "m");
  positive(c, "h_far", g.h_far, "m");
  positive(c, "h_cylinder", g.h_cylinder, "m");
  positive(c, "h_wake", g.h_wake, "m");
  positive(c, "wake_length", g.wake_length, "m");
  positive(c, "refine_distance", g.refine_distance, "m");
  // Geometry that cannot be meshed (checked on the resolved values, defaults included).
  const auto [x, y] = g.center;
  if (!(x > 0 && x < g.length && y > 0 && y < g.height))
    c.fail("center", "must lie inside the channel (0 < x < length = " + fmt(g.length) +
                         ", 0 < y < height = " + fmt(g.height) + "), got " + fmt_point(g.center));
  if (!(x - g.radius > 0 && x + g.radius < g.length && y - g.radius > 0 &&
        y + g.radius < g.height))
    c.fail("radius", "the cylinder (radius " + fmt(g.radius) + " at " + fmt_point(g.center) +
                         ") leaves the channel (length " + fmt(g.length) + ", height " +
                         fmt(g.height) + ")");
  if (g.h_cylinder > g.radius)
    c.fail("h_cylinder", "must be <= radius (" + fmt(g.radius) + "), got " + fmt(g.h_cylinder));
}

void read_fluid(const Scope& top, FluidConfig& f) {
  auto fs = top.sub("fluid");
  if (!fs) top.fail("fluid", "required table [fluid] is missing (it needs density and viscosity)");
  const Scope& s = *fs;
  s.only({"density", "viscosity", "stabilisation"});
  if (!s.number("density", f.density, "kg/m^3")) s.fail("density", "required key is missing");
  require_positive(s, "density", f.density);
  if (!s.number("viscosity", f.viscosity, "Pa s")) s.fail("viscosity", "required key is missing");
  require_positive(s, "viscosity", f.viscosity);
  if (std::string st; s.string("stabilisation", st)) {
    if (st != "none" && st != "supg") s.fail("stabilisation", "must be \"none\" or \"supg\", got " + quote(st));
    f.supg = st == "supg";
  }
}

// [boundary.NAME.closed_phase]: the phase must start once the velocity waveform is zero for
// the rest of the period, so that switching the inlet to a pressure boundary changes nothing
// at that instant.
void read_closed_phase(const Scope& s, BoundaryConfig& bc) {
  s.only({"start", "back_pressure", "ramp"});
  ClosedPhaseConfig& c = bc.closed_phase;
  c.present = true;
  const bool systolic = bc.time_function == TimeFunction::SystolicPulse;
  if (!systolic && bc.time_function != TimeFunction::MitralPulse)
    s.fail("start", "a closed phase needs a periodic waveform: time_function = \"systolic_pulse\" or \"mitral_pulse\"");
  if (!s.number("start", c.start, "s")) s.fail("start", "required key is missing (s into each period)");
  const double flow_ends =
      systolic ? bc.systole_duration + bc.backflow_duration : bc.a_start + bc.a_duration + bc.backflow_duration;
  if (c.start < flow_ends - 1e-12)
    s.fail("start", "must be >= " + fmt(flow_ends) + " s, where the velocity waveform has ended, got " + fmt(c.start));
  if (!s.number("back_pressure", c.back_pressure, "Pa")) s.fail("back_pressure", "required key is missing [Pa]");
  positive(s, "ramp", c.ramp, "s");
  if (c.start + 2 * c.ramp > bc.period)
    s.fail("ramp", "start + 2 ramp must not exceed the period " + fmt(bc.period) + " (the pressure rises and falls back)");
}

void read_boundaries(const Scope& top, const MeshConfig& mesh, std::vector<BoundaryConfig>& out) {
  auto bs = top.sub("boundary");
  const std::string need = "at least one [boundary.NAME] table is required";
  if (!bs) top.fail("boundary", need);
  const Scope& s = *bs;
  if (s.table().empty()) top.fail("boundary", need);
  const bool generated = mesh.source != MeshSource::File;
  const bool valve = mesh.source == MeshSource::ValveChannel || mesh.source == MeshSource::BlockChannel ||
                     mesh.source == MeshSource::BileafletChannel;
  std::vector<std::string_view> names(kChannelCylinderBoundaries.begin(), kChannelCylinderBoundaries.end());
  if (valve) names.assign(kValveChannelBoundaries.begin(), kValveChannelBoundaries.end());
  const std::string mesh_name(name_of(mesh.source, kMeshSources));
  std::string listed;
  for (auto n : names) listed += (listed.empty() ? "" : ", ") + std::string(n);
  out.clear();
  for (auto&& [k, node] : s.table()) {
    std::string name(k.str());
    if (valve && (name == "leaflet" || name == "block" || name == "leaflet_upper" || name == "leaflet_lower"))
      s.fail(name, "is the body's surface ([body]): its velocity is the body's, it takes no [boundary] table");
    if (generated && std::find(names.begin(), names.end(), name) == names.end())
      s.fail(name, "unknown boundary: the " + mesh_name + " mesh has " + listed + did_you_mean(name, names));
    if (!node.is_table())
      s.fail(name, "expected a table [boundary." + name + "], got " + type_name(node.type()));
    Scope b = *s.sub(name);
    BoundaryConfig bc;
    bc.name = name;
    // Validate the spelling of keys before requiring `type`.
    b.only({"type", "profile", "peak_velocity", "direction", "profile_from", "profile_to",
            "time_function", "time_scale", "pulse_mean", "pulse_amplitude", "period", "start_time",
            "systole_duration", "backflow_duration", "backflow_fraction", "backflow_stabilisation", "pressure",
            "e_duration", "a_start", "a_duration", "a_fraction"},
           {"closed_phase"});
    if (!b.enumeration("type", bc.type, kBoundaryTypes))
      b.fail("type", "required key is missing (one of \"no_slip\", \"velocity\", \"do_nothing\", \"pressure\")");
    const bool pressure = bc.type == BoundaryType::Pressure;
    if (bc.type == BoundaryType::DoNothing || pressure) {
      if (b.number("backflow_stabilisation", bc.backflow_stabilisation, "") &&
          !(bc.backflow_stabilisation >= 0 && bc.backflow_stabilisation <= 1))
        b.fail("backflow_stabilisation", "must be in [0, 1] (1 cancels the kinetic energy backflow brings in), got " +
                                             fmt(bc.backflow_stabilisation));
    } else if (b.has("backflow_stabilisation")) {
      b.fail("backflow_stabilisation", "only allowed on a do_nothing or pressure boundary");
    }
    if (pressure) {
      const std::string why = "not used on a pressure boundary (its traction is -p(t) n)";
      b.only({"type", "pressure", "time_function", "time_scale", "period", "systole_duration", "backflow_duration",
              "backflow_fraction", "backflow_stabilisation", "e_duration", "a_start", "a_duration", "a_fraction"},
             {},
             {{"profile", why}, {"peak_velocity", why}, {"direction", why}, {"profile_from", why},
              {"profile_to", why}, {"pulse_mean", why}, {"pulse_amplitude", why}, {"start_time", why}});
      if (!b.number("pressure", bc.pressure, "Pa")) b.fail("pressure", "required key is missing on a pressure boundary");
    } else if (b.has("pressure")) {
      b.fail("pressure", "only allowed on a pressure boundary (type = \"pressure\")");
    }
    if (b.has("closed_phase") && bc.type != BoundaryType::Velocity)
      b.fail("closed_phase", "only allowed on a velocity boundary (the inlet turns into a pressure boundary from its start)");
    if (bc.type != BoundaryType::Velocity && !pressure) {
      const std::string why = "only allowed on a velocity boundary (type = \"velocity\"), this one "
                              "is " + quote(name_of(bc.type, kBoundaryTypes));
      b.only({"type", "backflow_stabilisation"}, {},
             {{"profile", why}, {"peak_velocity", why}, {"direction", why}, {"profile_from", why},
              {"profile_to", why}, {"time_function", why}, {"time_scale", why}, {"pulse_mean", why},
              {"pulse_amplitude", why}, {"period", why}, {"start_time", why}, {"systole_duration", why},
              {"backflow_duration", why}, {"backflow_fraction", why}, {"e_duration", why}, {"a_start", why},
              {"a_duration", why}, {"a_fraction", why}});
      out.push_back(bc);
      continue;
    }
    b.enumeration("profile", bc.profile, kProfiles);
    b.enumeration("time_function", bc.time_function, kTimeFunctions);
    const bool pulse = bc.time_function == TimeFunction::AorticPulse;
    if (pulse && pressure)
      b.fail("time_function", "\"aortic_pulse\" is a velocity waveform (eq. VIII.12); a pressure takes \"constant\", "
                              "\"sine\", \"ramp\" or \"systolic_pulse\"");
    if (pulse) {
      const std::string why = "not used with time_function = \"aortic_pulse\" (the pulse gives the velocity "
                              "itself: pulse_mean, pulse_amplitude, period, start_time)";
      if (b.has("peak_velocity")) b.fail("peak_velocity", why);
      if (b.has("time_scale")) b.fail("time_scale", why);
      if (!b.number("pulse_mean", bc.pulse_mean, "m/s")) b.fail("pulse_mean", "required key is missing with time_function = \"aortic_pulse\"");
      if (!b.number("pulse_amplitude", bc.pulse_amplitude, "m/s"))
        b.fail("pulse_amplitude", "required key is missing with time_function = \"aortic_pulse\"");
      if (!b.number("period", bc.period, "s")) b.fail("period", "required key is missing with time_function = \"aortic_pulse\"");
      require_positive(b, "period", bc.period);
      b.number("start_time", bc.start_time, "s");
      bc.peak_velocity = 1.0;
    } else {
      const bool systolic = bc.time_function == TimeFunction::SystolicPulse;
      const bool mitral = bc.time_function == TimeFunction::MitralPulse;
      for (std::string_view k : {"pulse_mean", "pulse_amplitude", "start_time"})
        if (b.has(k)) b.fail(k, "only allowed with time_function = \"aortic_pulse\"");
      if (!systolic && !mitral && b.has("period"))
        b.fail("period", "only allowed with time_function = \"aortic_pulse\", \"systolic_pulse\" or \"mitral_pulse\"");
      for (std::string_view k : {"e_duration", "a_start", "a_duration", "a_fraction"})
        if (!mitral && b.has(k)) b.fail(k, "only allowed with time_function = \"mitral_pulse\"");
      if (mitral) {
        if (b.has("time_scale")) b.fail("time_scale", "not used with time_function = \"mitral_pulse\" (period and durations)");
        if (!b.number("period", bc.period, "s")) b.fail("period", "required key is missing with time_function = \"mitral_pulse\"");
        require_positive(b, "period", bc.period);
        positive(b, "e_duration", bc.e_duration, "s");
        positive(b, "a_duration", bc.a_duration, "s");
        if (b.number("a_start", bc.a_start, "s") && bc.a_start < 0) b.fail("a_start", "must be >= 0, got " + fmt(bc.a_start));
        if (b.number("a_fraction", bc.a_fraction, "") && bc.a_fraction < 0)
          b.fail("a_fraction", "must be >= 0, got " + fmt(bc.a_fraction));
        if (bc.a_start < bc.e_duration)
          b.fail("a_start", "the A wave must start after the E wave ends (e_duration = " + fmt(bc.e_duration) + " s), got " +
                                fmt(bc.a_start));
        if (bc.a_start + bc.a_duration > bc.period)
          b.fail("a_duration", "a_start + a_duration must not exceed the period " + fmt(bc.period));
        // An optional closing backflow after the A wave (none by default).
        bc.backflow_duration = bc.backflow_fraction = 0;
        if (b.number("backflow_duration", bc.backflow_duration, "s") && bc.backflow_duration < 0)
          b.fail("backflow_duration", "must be >= 0, got " + fmt(bc.backflow_duration));
        if (b.number("backflow_fraction", bc.backflow_fraction, "") && bc.backflow_fraction < 0)
          b.fail("backflow_fraction", "must be >= 0, got " + fmt(bc.backflow_fraction));
        if (bc.a_start + bc.a_duration + bc.backflow_duration > bc.period)
          b.fail("backflow_duration", "a_start + a_duration + backflow_duration must not exceed the period " + fmt(bc.period));
      }
      if (!systolic && !mitral)
        for (std::string_view k : {"backflow_duration", "backflow_fraction"})
          if (b.has(k)) b.fail(k, "only allowed with time_function = \"systolic_pulse\" or \"mitral_pulse\"");
      if (!systolic && b.has("systole_duration"))
        b.fail("systole_duration", "only allowed with time_function = \"systolic_pulse\"");
      if (systolic) {
        if (b.has("time_scale")) b.fail("time_scale", "not used with time_function = \"systolic_pulse\" (period and durations)");
        if (!b.number("period", bc.period, "s")) b.fail("period", "required key is missing with time_function = \"systolic_pulse\"");
        require_positive(b, "period", bc.period);
        positive(b, "systole_duration", bc.systole_duration, "s");
        if (b.number("backflow_duration", bc.backflow_duration, "s") && bc.backflow_duration < 0)
          b.fail("backflow_duration", "must be >= 0, got " + fmt(bc.backflow_duration));
        if (b.number("backflow_fraction", bc.backflow_fraction, "") && bc.backflow_fraction < 0)
          b.fail("backflow_fraction", "must be >= 0, got " + fmt(bc.backflow_fraction));
        if (bc.systole_duration + bc.backflow_duration > bc.period)
          b.fail("backflow_duration", "systole_duration + backflow_duration must not exceed the period " + fmt(bc.period));
      }
      if (!pressure && !b.number("peak_velocity", bc.peak_velocity, "m/s"))
        b.fail("peak_velocity", "required key is missing on a velocity boundary");
    }
    if (b.point("direction", bc.direction, "")) {
      double n = std::hypot(bc.direction[0], bc.direction[1]);
      if (!(n > 0)) b.fail("direction", "must be a nonzero vector, got " + fmt_point(bc.direction));
      if (std::abs(n - 1.0) > 1e-14) bc.direction = {bc.direction[0] / n, bc.direction[1] / n};
    }
    b.point("profile_from", bc.profile_from, "m");
    b.point("profile_to", bc.profile_to, "m");
    if (bc.profile == Profile::Parabolic && bc.profile_from == bc.profile_to)
      b.fail("profile_to", "must differ from profile_from (the parabola vanishes at both), got " +
                               fmt_point(bc.profile_to));
    positive(b, "time_scale", bc.time_scale, "s");
    if (auto cp = b.sub("closed_phase")) read_closed_phase(*cp, bc);
    out.push_back(bc);
  }
  if (generated)
    for (std::string_view g : names)
      if (!s.has(g))
        s.fail(g, "missing: the " + mesh_name + " mesh has " + listed + " and each needs a [boundary.NAME] table");
}

void read_time(const Scope& top, TimeConfig& t) {
  auto ts = top.sub("time");
  if (!ts) top.fail("time", "required table [time] is missing (it needs scheme)");
  const Scope& s = *ts;
  s.only({"scheme", "dt", "end", "max_step_cuts"});
  if (!s.enumeration("scheme", t.scheme, kTimeSchemes))
    s.fail("scheme", "required key is missing (one of \"steady\", \"backward_euler\", \"bdf2\")");
  positive(s, "dt", t.dt, "s");
  positive(s, "end", t.end, "s");
  if (t.end < t.dt)
    s.fail("end", "must be >= time.dt (" + fmt(t.dt) + "), got " + fmt(t.end));
  if (s.integer("max_step_cuts", t.max_step_cuts) && t.max_step_cuts < 0)
    s.fail("max_step_cuts", "must be >= 0, got " + std::to_string(t.max_step_cuts));
}

void read_newton(const Scope& top, NewtonConfig& n) {
  auto ns = top.sub("newton");
  if (!ns) return;
  const Scope& s = *ns;
  s.only({"rtol", "atol", "max_iterations", "reuse_factorization", "reuse_contraction", "max_backtracks"});
  positive(s, "rtol", n.rtol, "");
  if (n.rtol >= 1) s.fail("rtol", "must be < 1, got " + fmt(n.rtol));
  positive(s, "atol", n.atol, "");
  if (s.integer("max_iterations", n.max_iterations) && n.max_iterations < 1)
    s.fail("max_iterations", "must be >= 1, got " + std::to_string(n.max_iterations));
  s.boolean("reuse_factorization", n.reuse_factorization);
  if (s.number("reuse_contraction", n.reuse_contraction, "") &&
      !(n.reuse_contraction > 0 && n.reuse_contraction < 1))
    s.fail("reuse_contraction", "must be in (0, 1), got " + fmt(n.reuse_contraction));
  if (s.integer("max_backtracks", n.max_backtracks) && !(n.max_backtracks >= 0 && n.max_backtracks <= 20))
    s.fail("max_backtracks", "must be in [0, 20], got " + std::to_string(n.max_backtracks));
}

void read_forces(const Scope& top, const CaseConfig& c, ForcesConfig& f) {
  auto fs = top.sub("forces");
  if (!fs) return;
  const Scope& s = *fs;
  s.only({"boundary", "reference_velocity", "reference_length", "pressure_points"});
  if (s.string("boundary", f.boundary) && !f.boundary.empty()) {
    std::vector<std::string> names;
    for (const auto& b : c.boundaries) names.push_back(b.name);
    if (std::find(names.begin(), names.end(), f.boundary) == names.end())
      s.fail("boundary", "names no declared boundary: there is no [boundary." + f.boundary + "]" +
                             did_you_mean(f.boundary, names));
  }
  positive(s, "reference_velocity", f.reference_velocity, "m/s");
  positive(s, "reference_length", f.reference_length, "m");
  s.points("pressure_points", f.pressure_points, "m");
  if (c.mesh.source == MeshSource::ChannelCylinder) {
    const ChannelCylinderParams& g = c.mesh.channel_cylinder;
    for (std::size_t i = 0; i < f.pressure_points.size(); ++i) {
      const auto& p = f.pressure_points[i];
      bool in_channel = p[0] >= 0 && p[0] <= g.length && p[1] >= 0 && p[1] <= g.height;
      double r = std::hypot(p[0] - g.center[0], p[1] - g.center[1]);
      if (!in_channel || r < g.radius * (1 - 1e-9))
        s.fail("pressure_points", "point " + std::to_string(i) + " " + fmt_point(p) +
                                      " is outside the fluid (in the cylinder or out of the "
                                      "channel)");
    }
  }
}

void read_indices(const Scope& top, CaseConfig& c) {
  auto is = top.sub("indices");
  if (!is) return;
  const Scope& s = *is;
  s.only({"depth", "orifice_point", "geometric_orifice", "period"});
  if (!c.body.present || (c.mesh.source != MeshSource::ValveChannel && c.mesh.source != MeshSource::BileafletChannel))
    s.fail("depth", "[indices] need a valve: a [body] on a valve_channel or bileaflet_channel mesh");
  IndicesConfig& k = c.indices;
  k.present = true;
  if (!s.number("depth", k.depth, "m")) s.fail("depth", "required key is missing (the 2D model's depth, m)");
  require_positive(s, "depth", k.depth);
  if (!s.point("orifice_point", k.orifice_point, "m"))
    s.fail("orifice_point", "required key is missing (where the Doppler velocity is taken, [x, y] m)");
  if (s.number("geometric_orifice", k.geometric_orifice, "m")) require_positive(s, "geometric_orifice", k.geometric_orifice);
  if (s.number("period", k.period, "s")) require_positive(s, "period", k.period);
  if (c.forces.pressure_points.size() < 2)
    s.fail("depth", "[indices] need two forces.pressure_points, upstream then downstream (their difference is the "
                    "valve's pressure drop)");
  const auto in = std::find_if(c.boundaries.begin(), c.boundaries.end(), [](const auto& b) { return b.name == "inlet"; });
  const bool periodic = in != c.boundaries.end() && (in->time_function == TimeFunction::AorticPulse ||
                                                     in->time_function == TimeFunction::SystolicPulse ||
                                                     in->time_function == TimeFunction::MitralPulse);
  if (k.period == 0 && !periodic)
    s.fail("period", "required key is missing: the inlet's time function has no period");
  if (k.period == 0) k.period = in->period;
}

void read_output(const Scope& top, OutputConfig& o) {
  auto os = top.sub("output");
  if (!os) return;
  const Scope& s = *os;
  s.only({"fields_every", "progress_every", "checkpoint_every", "wss_profile_times"});
  if (s.numbers("wss_profile_times", o.wss_profile_times, "s")) {
    for (std::size_t i = 0; i < o.wss_profile_times.size(); ++i)
      if (o.wss_profile_times[i] < 0 || (i > 0 && o.wss_profile_times[i] <= o.wss_profile_times[i - 1]))
        s.fail("wss_profile_times", "must be >= 0 and increasing, got entry " + std::to_string(i) + " = " +
                                        fmt(o.wss_profile_times[i]));
  }
  if (s.integer("fields_every", o.fields_every) && o.fields_every < 0)
    s.fail("fields_every", "must be >= 0, got " + std::to_string(o.fields_every));
  if (s.integer("progress_every", o.progress_every) && o.progress_every < 1)
    s.fail("progress_every", "must be >= 1, got " + std::to_string(o.progress_every));
  if (s.integer("checkpoint_every", o.checkpoint_every) && o.checkpoint_every < 1)
    s.fail("checkpoint_every", "must be >= 1, got " + std::to_string(o.checkpoint_every));
}

}  // namespace

CaseConfig read_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw CaseError(name, "", "no such case file");
  if (!std::filesystem::is_regular_file(file, ec)) throw CaseError(name, "", "not a regular file");

  toml::table root;
  try {
    root = toml::parse_file(name);
  } catch (const toml::parse_error& e) {
    if (e.source().begin.line == 0)  // not a syntax error: the file could not be read
      throw CaseError(name, "", one_line("cannot read the case file: " + std::string(e.description())));
    throw CaseError(name, static_cast<long>(e.source().begin.line),
                    static_cast<long>(e.source().begin.column),
                    one_line("TOML syntax error: " + std::string(e.description())));
  }

  std::set<std::string> overridden;
  for (const std::string& o : overrides) apply_override(root, o, name, overridden);

  CaseConfig c;
  c.file = file;
  c.name = file.stem().string();
  const Scope top(name, overridden, root, "");
  top.only({}, {"case", "mesh", "fluid", "boundary", "time", "newton", "forces", "output", "body", "mesh_motion", "coupling", "beam", "contact", "indices"});
  for (auto&& [k, node] : root)  // every top-level entry is a table
    if (!node.is_table())
      top.fail(k.str(), "expected a table [" + std::string(k.str()) + "], got " +
                            type_name(node.type()));

  if (auto cs = top.sub("case")) {
    cs->only({"name"});
    if (cs->string("name", c.name)) {
      if (c.name.empty()) cs->fail("name", "must not be empty");
      if (c.name.find_first_of("/\\") != std::string::npos)
        cs->fail("name", "must not contain '/' or '\\' (it names output files), got " +
                             quote(c.name));
    }
  }
  read_mesh(top, file, c.mesh);
  read_body(top, file, c);
  read_mesh_motion(top, c);
  read_coupling(top, c);
  read_beam(top, c);
  read_contact(top, c);
  if (c.mesh.source == MeshSource::BileafletChannel && !c.contact.present)
    throw CaseError(name, "contact", "required: the bileaflet valve closes on contact (a [contact] table with min_gap)");
  read_fluid(top, c.fluid);
  read_boundaries(top, c.mesh, c.boundaries);
  if (c.body.present && !c.beam.present && c.mesh.source != MeshSource::BileafletChannel)
    for (const auto& b : c.boundaries)
      if (b.type == BoundaryType::Pressure)
        throw CaseError(name, "boundary." + b.name + ".type",
                        "a pressure boundary is for [beam] leaflets and the bileaflet valve so far; a rigid leaflet's "
                        "run takes a velocity inlet");
  for (const auto& b : c.boundaries)
    if (b.closed_phase.present && c.mesh.source != MeshSource::BileafletChannel)
      throw CaseError(name, "boundary." + b.name + ".closed_phase", "a closed phase is for the bileaflet valve's inlet so far");
  read_time(top, c.time);
  if (c.body.present && c.time.scheme == TimeScheme::Steady)
    throw CaseError(name, "time.scheme", "a case with a moving [body] needs \"backward_euler\" or \"bdf2\", not \"steady\"");
  if (c.body.integrator == BodyConfig::Integrator::Family && c.time.scheme != TimeScheme::BackwardEuler)
    throw CaseError(name, "body.integrator",
                    "the (alpha, beta, gamma) family runs with a backward-Euler fluid, as in the thesis: set time.scheme = "
                    "\"backward_euler\"");
  read_newton(top, c.newton);
  read_forces(top, c, c.forces);
  read_indices(top, c);
  read_output(top, c.output);
  return c;
}

std::string to_toml(const CaseConfig& c) {
  std::ostringstream o;
  auto num = [&](std::string_view key, double v, std::string_view comment = "") {
    o << key << " = " << toml_float(v);
    if (!comment.empty()) o << "  # " << comment;
    o << "\n";
  };
  auto pt = [&](std::string_view key, const std::array<double, 2>& p) {
    o << key << " = [" << toml_float(p[0]) << ", " << toml_float(p[1]) << "]\n";
  };
  o << "# Resolved case (defaults filled, --set overrides applied). SI units; see cases/KEYS.md.\n";
  o << "\n[case]\nname = " << quote(c.name) << "\n";

  o << "\n[mesh]\nsource = " << quote(name_of(c.mesh.source, kMeshSources)) << "\n";
  if (c.mesh.source == MeshSource::File) o << "file = " << quote(c.mesh.file.string()) << "\n";
  o << "order = " << c.mesh.order << "\n";
  if (c.mesh.source != MeshSource::File) num("size_scale", c.mesh.size_scale);
  if (c.mesh.source == MeshSource::ValveChannel) write_valve_channel(o, c.mesh.valve_channel);
  if (c.mesh.source == MeshSource::BileafletChannel) write_bileaflet_channel(o, c.mesh.bileaflet_channel);
  if (c.mesh.source == MeshSource::BlockChannel) write_block_channel(o, c.mesh.block_channel);
  if (c.mesh.source == MeshSource::ChannelCylinder) {
    const ChannelCylinderParams& g = c.mesh.channel_cylinder;
    o << "\n[mesh.channel_cylinder]\n";
    num("length", g.length, "m");
    num("height", g.height, "m");
    pt("center", g.center);
    num("radius", g.radius, "m");
    num("h_far", g.h_far, "m");
    num("h_cylinder", g.h_cylinder, "m");
    num("h_wake", g.h_wake, "m");
    num("wake_length", g.wake_length, "m");
    num("refine_distance", g.refine_distance, "m");
  }

  o << "\n[fluid]\n";
  num("density", c.fluid.density, "kg/m^3");
  num("viscosity", c.fluid.viscosity, "Pa s");
  if (c.fluid.supg) o << "stabilisation = \"supg\"\n";

  for (const BoundaryConfig& b : c.boundaries) {
    o << "\n[boundary." << toml_key(b.name) << "]\n";
    o << "type = " << quote(name_of(b.type, kBoundaryTypes)) << "\n";
    const bool pressure = b.type == BoundaryType::Pressure;
    if (b.type == BoundaryType::DoNothing || pressure) num("backflow_stabilisation", b.backflow_stabilisation);
    if (b.type != BoundaryType::Velocity && !pressure) continue;
    if (pressure) {
      num("pressure", b.pressure, "Pa");
    } else {
      o << "profile = " << quote(name_of(b.profile, kProfiles)) << "\n";
      if (b.time_function != TimeFunction::AorticPulse) num("peak_velocity", b.peak_velocity, "m/s");
      pt("direction", b.direction);
      pt("profile_from", b.profile_from);
      pt("profile_to", b.profile_to);
    }
    o << "time_function = " << quote(name_of(b.time_function, kTimeFunctions)) << "\n";
    if (b.time_function == TimeFunction::AorticPulse) {
      o << "# peak_velocity and time_scale are not used by the pulse\n";
      num("pulse_mean", b.pulse_mean, "m/s");
      num("pulse_amplitude", b.pulse_amplitude, "m/s");
      num("period", b.period, "s");
      num("start_time", b.start_time, "s");
    } else if (b.time_function == TimeFunction::SystolicPulse) {
      num("period", b.period, "s");
      num("systole_duration", b.systole_duration, "s");
      num("backflow_duration", b.backflow_duration, "s");
      num("backflow_fraction", b.backflow_fraction);
    } else if (b.time_function == TimeFunction::MitralPulse) {
      num("period", b.period, "s");
      num("e_duration", b.e_duration, "s");
      num("a_start", b.a_start, "s");
      num("a_duration", b.a_duration, "s");
      num("a_fraction", b.a_fraction);
      num("backflow_duration", b.backflow_duration, "s");
      num("backflow_fraction", b.backflow_fraction);
    } else {
      num("time_scale", b.time_scale, "s");
    }
    if (const ClosedPhaseConfig& cp = b.closed_phase; cp.present) {
      o << "\n[boundary." << toml_key(b.name) << ".closed_phase]\n";
      num("start", cp.start, "s");
      num("back_pressure", cp.back_pressure, "Pa");
      num("ramp", cp.ramp, "s");
    }
  }

  o << "\n[time]\nscheme = " << quote(name_of(c.time.scheme, kTimeSchemes)) << "\n";
  num("dt", c.time.dt, "s");
  num("end", c.time.end, "s");
  o << "max_step_cuts = " << c.time.max_step_cuts << "\n";

  o << "\n[newton]\n";
  num("rtol", c.newton.rtol);
  num("atol", c.newton.atol);
  o << "max_iterations = " << c.newton.max_iterations << "\n";
  o << "reuse_factorization = " << (c.newton.reuse_factorization ? "true" : "false") << "\n";
  o << "reuse_contraction = " << fmt(c.newton.reuse_contraction) << "\n";
  o << "max_backtracks = " << c.newton.max_backtracks << "\n";

  o << "\n[forces]\nboundary = " << quote(c.forces.boundary) << "\n";
  num("reference_velocity", c.forces.reference_velocity, "m/s");
  num("reference_length", c.forces.reference_length, "m");
  o << "pressure_points = [";
  for (std::size_t i = 0; i < c.forces.pressure_points.size(); ++i)
    o << (i ? ", " : "") << "[" << toml_float(c.forces.pressure_points[i][0]) << ", "
      << toml_float(c.forces.pressure_points[i][1]) << "]";
  o << "]\n";

  o << "\n[output]\nfields_every = " << c.output.fields_every << "\n";
  o << "progress_every = " << c.output.progress_every << "\n";
  o << "checkpoint_every = " << c.output.checkpoint_every << "\n";
  if (!c.output.wss_profile_times.empty()) {
    o << "wss_profile_times = [";
    for (std::size_t i = 0; i < c.output.wss_profile_times.size(); ++i)
      o << (i ? ", " : "") << toml_float(c.output.wss_profile_times[i]);
    o << "]\n";
  }
  write_body_sections(o, c);
  if (c.indices.present) {
    const auto& k = c.indices;
    o << "\n[indices]\ndepth = " << toml_float(k.depth) << "  # m\n";
    o << "orifice_point = [" << toml_float(k.orifice_point[0]) << ", " << toml_float(k.orifice_point[1]) << "]\n";
    if (k.geometric_orifice > 0) o << "geometric_orifice = " << toml_float(k.geometric_orifice) << "  # m\n";
    o << "period = " << toml_float(k.period) << "  # s\n";
  }
  return o.str();
}

}  // namespace valvefsi::cases
