// Reading and validating case files: --set overrides, the tables in dependency order, and
// the rules between keys of the flow's tables (the keys themselves: *_keys.cpp, documented in
// cases/KEYS.md).
#include "apps/case/case_config.hpp"
#include "apps/case/case_keys.hpp"
#include "apps/case/case_sections.hpp"
#include "apps/case/key_table.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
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

void read_mesh(const Scope& top, CaseConfig& c) {
  auto ms = top.sub("mesh");
  if (!ms) return;  // all defaults: the generated channel_cylinder mesh
  const Scope& s = *ms;
  MeshConfig& m = c.mesh;
  read_table(s, kMeshTable, m, c);
  // A generated mesh's table is named after its source.
  for (const auto& [table, source] : kMeshSources)
    if (source != MeshSource::File && source != m.source && s.has(table))
      s.fail(table, "only allowed when mesh.source = " + quote(table));
  if (m.source == MeshSource::File) return;
  auto g = s.sub(name_of(m.source, kMeshSources));
  if (m.source == MeshSource::Geometry && !g)
    s.fail("geometry", "required table [mesh.geometry] is missing (it names the conduit file)");
  if (g) {
    if (m.source == MeshSource::ValveChannel) read_table(*g, kValveChannelTable, m.valve_channel, c);
    if (m.source == MeshSource::BlockChannel) read_table(*g, kBlockChannelTable, m.block_channel, c);
    if (m.source == MeshSource::BileafletChannel) read_table(*g, kBileafletChannelTable, m.bileaflet_channel, c);
    if (m.source == MeshSource::ChannelCylinder) read_table(*g, kChannelCylinderTable, m.channel_cylinder, c);
    if (m.source == MeshSource::Geometry) read_table(*g, kGeometryTable, m.geometry, c);
    if (m.source == MeshSource::ChannelCylinder3d) read_table(*g, kChannelCylinder3dTable, m.channel_cylinder_3d, c);
  }
  check_generated_geometry(s, g ? &*g : nullptr, c);
}

void read_fluid(const Scope& top, CaseConfig& c) {
  auto fs = top.sub("fluid");
  if (!fs) top.fail("fluid", "required table [fluid] is missing (it needs density and viscosity)");
  read_table(*fs, kFluidTable, c.fluid, c);
}

void read_time(const Scope& top, CaseConfig& c) {
  auto ts = top.sub("time");
  if (!ts) top.fail("time", "required table [time] is missing (it needs scheme)");
  TimeConfig& t = c.time;
  read_table(*ts, kTimeTable, t, c);
  if (t.end < t.dt) ts->fail("end", "must be >= time.dt (" + fmt(t.dt) + "), got " + fmt(t.end));
  if (t.adaptive) {
    if (t.dt_min > t.dt) ts->fail("dt_min", "must be <= time.dt (" + fmt(t.dt) + " s), got " + fmt(t.dt_min) + " s");
    if (t.dt_max > 0 && t.dt_max < t.dt)
      ts->fail("dt_max", "must be >= time.dt (" + fmt(t.dt) + " s), got " + fmt(t.dt_max) + " s");
  }
  // A run of more steps than max_steps would not end in any useful time (dt = 1e-300). The key
  // blamed is the one --set changed, if only one of the two was.
  if (t.scheme != TimeScheme::Steady && t.end / t.dt > t.max_steps) {
    const bool end = ts->overridden("end") && !ts->overridden("dt");
    char steps[32];
    std::snprintf(steps, sizeof steps, "%.3g", t.end / t.dt);
    ts->fail(end ? "end" : "dt", "time.end / time.dt = " + fmt(t.end) + " s / " + fmt(t.dt) + " s = " + steps +
                                     " steps, more than time.max_steps = " + std::to_string(t.max_steps));
  }
}

void read_newton(const Scope& top, CaseConfig& c) {
  if (auto ns = top.sub("newton")) read_table(*ns, kNewtonTable, c.newton, c);
  if (auto ls = top.sub("linear_solver")) read_table(*ls, kLinearSolverTable, c.linear_solver, c);
}

void read_forces(const Scope& top, CaseConfig& c) {
  auto fs = top.sub("forces");
  if (!fs) return;
  const Scope& s = *fs;
  ForcesConfig& f = c.forces;
  read_table(s, kForcesTable, f, c);
  if (!f.boundary.empty()) {
    std::vector<std::string> names;
    for (const auto& b : c.boundaries) names.push_back(b.name);
    if (std::find(names.begin(), names.end(), f.boundary) == names.end())
      s.fail("boundary", "names no declared boundary: there is no [boundary." + f.boundary + "]" +
                             did_you_mean(f.boundary, names));
  }
  if (c.mesh.source != MeshSource::ChannelCylinder) return;
  const ChannelCylinderParams& g = c.mesh.channel_cylinder;
  for (std::size_t i = 0; i < f.pressure_points.size(); ++i) {
    const auto& p = f.pressure_points[i];
    bool in_channel = p[0] >= 0 && p[0] <= g.length && p[1] >= 0 && p[1] <= g.height;
    double r = std::hypot(p[0] - g.center[0], p[1] - g.center[1]);
    if (!in_channel || r < g.radius * (1 - 1e-9))
      s.fail("pressure_points", "point " + std::to_string(i) + " " + fmt_point(p) +
                                    " is outside the fluid (in the cylinder or out of the channel)");
  }
}

// A 3D case is a flow on a fixed mesh so far (solver/flow_problem_3d.hpp): no bodies, and the
// 3D kernel has no SUPG yet.
void check_tables_3d(const Scope& top) {
  for (const char* t : {"body", "beam", "contact", "indices", "mesh_motion", "coupling"})
    if (top.has(t)) top.fail(t, "not yet in a 3D case: a 3D case is a flow on a fixed mesh, without bodies");
}
void check_flow_3d(const Scope& top, const CaseConfig& c) {
  if (c.fluid.supg) top.fail("fluid.stabilisation", "\"supg\" is not yet in a 3D case");
}

void read_indices(const Scope& top, CaseConfig& c) {
  auto is = top.sub("indices");
  if (!is) return;
  const Scope& s = *is;
  reject_unknown(s, kIndicesTable);
  if (!c.body.present || (c.mesh.source != MeshSource::ValveChannel && c.mesh.source != MeshSource::BileafletChannel &&
                          c.mesh.source != MeshSource::Geometry))
    s.fail("depth", "[indices] need a valve: a [body] on a valve_channel, bileaflet_channel or geometry mesh");
  IndicesConfig& k = c.indices;
  k.present = true;
  read_keys(s, kIndicesTable, k, c);
  if (c.forces.pressure_points.size() < 2)
    s.fail("depth", "[indices] need two forces.pressure_points, upstream then downstream (their difference is the "
                    "valve's pressure drop)");
  const auto in = std::find_if(c.boundaries.begin(), c.boundaries.end(), [](const auto& b) { return b.name == "inlet"; });
  const bool periodic = in != c.boundaries.end() && (in->time_function == TimeFunction::AorticPulse ||
                                                     in->time_function == TimeFunction::SystolicPulse ||
                                                     in->time_function == TimeFunction::MitralPulse);
  if (k.period == 0 && !periodic) s.fail("period", "required key is missing: the inlet's time function has no period");
  if (k.period == 0) k.period = in->period;
}

void read_output(const Scope& top, CaseConfig& c) {
  auto os = top.sub("output");
  if (!os) return;
  OutputConfig& o = c.output;
  read_table(*os, kOutputTable, o, c);
  for (std::size_t i = 0; i < o.wss_profile_times.size(); ++i)
    if (o.wss_profile_times[i] < 0 || (i > 0 && o.wss_profile_times[i] <= o.wss_profile_times[i - 1]))
      os->fail("wss_profile_times", "must be >= 0 and increasing, got entry " + std::to_string(i) + " = " +
                                        fmt(o.wss_profile_times[i]));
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
  top.only({}, {"case", "mesh", "fluid", "boundary", "time", "newton", "linear_solver", "forces", "output", "body", "mesh_motion", "coupling", "beam", "contact", "indices"});
  for (auto&& [k, node] : root)  // every top-level entry is a table
    if (!node.is_table())
      top.fail(k.str(), "expected a table [" + std::string(k.str()) + "], got " +
                            type_name(node.type()));

  if (auto cs = top.sub("case")) read_table(*cs, kCaseTable, c, c);
  read_mesh(top, c);
  if (three_dimensional(c)) check_tables_3d(top);
  read_body(top, c);
  read_mesh_motion(top, c);
  read_coupling(top, c);
  read_beam(top, c);
  read_contact(top, c);
  if (contact_bodies(c) && !c.contact.present)
    throw CaseError(name, "contact", c.mesh.source == MeshSource::BileafletChannel
                                         ? "required: the bileaflet valve closes on contact (a [contact] table with min_gap)"
                                         : "required: bodies given as joints = [...] close on contact (a [contact] "
                                           "table with min_gap)");
  read_fluid(top, c);
  read_boundaries(top, c);
  if (three_dimensional(c)) check_flow_3d(top, c);
  if (c.body.present && !c.beam.present && !contact_bodies(c))
    for (const auto& b : c.boundaries)
      if (b.type == BoundaryType::Pressure)
        throw CaseError(name, "boundary." + b.name + ".type",
                        "a pressure boundary is for [beam] leaflets and the bileaflet valve so far; a rigid leaflet's "
                        "run takes a velocity inlet");
  for (const auto& w : c.contact.present ? c.contact.walls : std::vector<std::string>{}) {
    const auto b = std::find_if(c.boundaries.begin(), c.boundaries.end(), [&](const auto& x) { return x.name == w; });
    if (b == c.boundaries.end() || b->type != BoundaryType::NoSlip)
      throw CaseError(name, "contact.walls", quote(w) + " is not a no_slip [boundary] of the case (the walls the bodies "
                                             "touch are no-slip boundary groups)");
  }
  for (const auto& b : c.boundaries)
    if (b.closed_phase.present && !contact_bodies(c))
      throw CaseError(name, "boundary." + b.name + ".closed_phase", "a closed phase is for the bileaflet valve's inlet so far");
  read_time(top, c);
  if (c.body.present && c.time.scheme == TimeScheme::Steady)
    throw CaseError(name, "time.scheme", "a case with a moving [body] needs \"backward_euler\" or \"bdf2\", not \"steady\"");
  if (c.body.integrator == BodyConfig::Integrator::Family && c.time.scheme != TimeScheme::BackwardEuler)
    throw CaseError(name, "body.integrator",
                    "the (alpha, beta, gamma) family runs with a backward-Euler fluid, as in the thesis: set time.scheme = "
                    "\"backward_euler\"");
  if (const double T = c.mesh_motion.remesh_time_step; T > 0) {
    const std::string key = "mesh_motion.remesh_time_step";
    if (c.time.adaptive) throw CaseError(name, key, "only with fixed steps (time.adaptive = false)");
    const double k = T / c.time.dt;
    if (std::abs(k - std::round(k)) > 1e-6 * k)
      throw CaseError(name, key, "must be a multiple of time.dt (" + fmt(c.time.dt) + " s), got " + fmt(T) + " s");
  }
  if (c.mesh_motion.remesh_grading > 0 && c.time.adaptive)
    throw CaseError(name, "mesh_motion.remesh_grading", "only with fixed steps (time.adaptive = false)");
  read_newton(top, c);
  read_forces(top, c);
  read_indices(top, c);
  read_output(top, c);
  check_cell_limit(top, c);
  return c;
}

}  // namespace valvefsi::cases
