// cases/KEYS.md from the key declarations: a section per table, in the order a reader meets
// them, each key one row of its group's table; the page's own text around them.
#include "apps/case/keys_doc.hpp"

#include "apps/case/case_keys.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace valvefsi::cases {
namespace {
using namespace detail;

constexpr std::string_view kIntro = R"md(
# Case file keys

This page is generated from the key declarations in `apps/case/*_keys.cpp`, where every key is
declared once: its name, type, unit, default, allowed values, meaning and where `CaseConfig`
stores it. The reader, the resolved `case.toml` a run writes and this page all follow from
them. Do not edit it by hand: change the declaration, then regenerate it with

    cmake --build build --target valvefsi_keys && build/apps/case/valvefsi_keys > cases/KEYS.md

The test `KeysMd.IsWhatTheDeclarationsGenerate` (`ctest -L case`) fails while this file and the
declarations differ.

**In an editor.** The same declarations generate `cases/valvefsi-case.schema.json` (JSON Schema
draft-07: each key's type, unit, default, range and choices; `valvefsi_keys --schema`). The
repository's `.taplo.toml` hands it to Taplo and to editors built on it (Even Better TOML in VS
Code), which then complete keys and flag unknown ones, wrong types, out-of-range numbers and
misspelt choices as a case is typed. A case elsewhere names it in its first line:
`#:schema /path/to/valvefsi/cases/valvefsi-case.schema.json`. Rules between keys (a table that
only one mesh source takes, a time step below the end time) and what needs the mesh, the URDF or
the file system are the program's: `valvefsi check CASE.toml` runs them without running the case.

A case is one TOML file. Every value is in **SI units** (m, s, kg, Pa); values carry no unit
suffix (`viscosity = 0.001`, not `"1e-3 Pa s"`). Integers are accepted wherever a number is
expected. This page lists every key; anything else is rejected with its dotted name (and a
"did you mean" when a known key is close). Reader: `apps/case/case_reader.cpp`, with the rules
between keys in it and in `apps/case/*_sections.cpp`; typed result: `apps/case/case_config.hpp`.

Errors are one line: `FILE: key 'TABLE.KEY': REASON`, or `FILE:LINE:COLUMN: TOML syntax error: ...`.

**Overrides.** `valvefsi ... --set a.b.c=VALUE` (repeatable; later wins) replaces or adds a key
before validation. `VALUE` is parsed as a TOML value (`time.dt=0.005`, `time.scheme="bdf2"`,
`forces.pressure_points=[[0.15,0.2]]`); a bare word that is not TOML is taken as a string
(`time.scheme=bdf2`). Overridden keys are validated like file keys.

Legend: **req** = required; "—" = no constraint beyond the type.
)md";

constexpr std::string_view kValveOutput = R"md(
## Output of a valve case

Besides `history.csv` (θ, θ̇, θ̈, fluid and stop moments, probe pressures, remesh flag and node
count per step; for a leaflet, the last four columns are the wall shear stress on its ventricular and aortic
faces, mean and maximum), `fields.pvd` (VTU of the moving mesh), `checkpoint.bin` (with the mesh in
use) and `remeshes.csv` (step, time, angle, quality before/after, nodes before/after) and
`newton.csv` (the residual norm of every Newton iteration of every step), `summary.json` has:
`theta_max_deg`, `t_theta_max` (time from the start of the
last full inflow period, i.e. shifted time in the third of three cycles), `theta_min_deg`,
`cycle_difference_deg` (max |θ(t) − θ(t − T)| over the last period), `cycle_N_theta_max_deg`,
`pressure_difference_max`/`_min` (last period, from the two `forces.pressure_points`),
`run_theta_max_deg`, `remeshes`, `min_mesh_quality`, `dofs`, `steps`, `step_cuts`,
`newton_iterations`, `worst_newton_iterations`, `newton_backtracks`, `newton_fresh_retries`,
`factorizations`, `stop_active_steps`,
`impacts`, `wss_ventricular_avg_max`, `wss_aortic_avg_max` (leaflets), `coupling` (the mode), `fluid_solves` (Newton solves: one per monolithic step, one
per subiteration partitioned), `wall_seconds`.
)md";

constexpr std::string_view kShippedCases = R"md(
## Shipped cases

`cylinder_2d1.toml`, `cylinder_2d2.toml`, `cylinder_2d3.toml`: the Schäfer–Turek (1996) 2D-1
(steady, Re 20), 2D-2 (periodic shedding, Re 100) and 2D-3 (sine inflow, 0 <= t <= 8)
benchmarks; each file's comments give the reference values. `cylinder_3d1z.toml`,
`cylinder_3d3z.toml`: the 3D-1Z (steady, Re 20) and 3D-3Z (sine inflow) benchmarks on
tetrahedra ([mesh.channel_cylinder_3d]).

`tue_validation.toml`: the TU/e rigid-leaflet experiment (REFERENCE.md §3), three cycles;
`tue_validation_long_leaflet.toml`: its alternative geometric reading;
`tue_validation_geometry.toml`: the same TU/e case from geometry files (`cases/geometry/`: the
channel as a `.geo`, the leaflet as a `.brep` its URDF names), the `[mesh.geometry]` path;
`aortic_rigid_ch7_blood.toml`, `aortic_rigid_ch7_water.toml`: the thesis's chapter VII model.
`flexible_leaflet_ch11.toml`: the thesis's chapter XI flexible leaflet (a [beam]), two cycles of an
analytic physiological pulse; its header lists the choices made where the thesis gives none.
`gap_block.toml`: the finite-element version of the thesis's 1D coupling test (a block in a
channel with 1 mm gaps, K = 4 by eq. VII.14).
`flexible_leaflet_closure.toml`: a preloaded 21 mm ch. XI leaflet against the opposite wall,
pressure-driven, with [contact] and [indices] (work in progress: it prolapses, see its header).
`flexible_leaflet_back_pressure.toml`: the same leaflet started shut and loaded by a slowly
ramped back pressure, for how much it holds (its header has the measured figures).
`bileaflet_2d_straight.toml`, `bileaflet_2d_expanding.toml`: the ATS Open Pivot 22 mm valve in
the straight (aortic waveform) and the expanding (mitral waveform) conduit, 60 bpm, 4 l/min,
with [contact] and [indices].
Their URDF files are in `urdf/`. Each file's header says which thesis choices it makes.
)md";

// A paragraph, set off by blank lines; raw-string prose starts and ends with a newline.
void paragraph(std::ostream& o, std::string_view text) {
  if (const std::string t = trim(text); !t.empty()) o << "\n" << t << "\n";
}

std::string cell(std::string text) { return text.empty() ? "—" : text; }

// A number of a TOML value as people write it (key.hpp: shortest_number).
std::string plain_number(std::string_view toml) { return shortest_number(std::strtod(std::string(toml).c_str(), nullptr)); }

// Every number in a TOML value ("[1.0, 0.0]") written plainly.
std::string plain_numbers(std::string_view toml) {
  std::string out;
  for (std::size_t i = 0; i < toml.size();) {
    const std::size_t end = toml.find_first_not_of("+-.0123456789eE", i);
    const std::size_t n = (end == std::string_view::npos ? toml.size() : end) - i;
    if (n == 0) {
      out += toml[i++];
      continue;
    }
    out += plain_number(toml.substr(i, n));
    i += n;
  }
  return out;
}

template <class S>
std::string default_text(const Key<S>& k) {
  if (!k.doc.fallback.empty()) return std::string(k.doc.fallback);
  if (!k.missing.empty()) return "**req**";
  const std::string value = k.field.toml(S{});  // the struct's own default
  const bool numeric = k.field.kind == Kind::Number || k.field.kind == Kind::Point;
  return "`" + (numeric ? plain_numbers(value) : value) + "`";
}

// The choices or the range, then the rules the declaration states in words.
template <class S>
std::string allowed_text(const Key<S>& k) {
  std::string a;
  if (k.field.names)
    for (std::string_view n : k.field.names()) a += (a.empty() ? "`" : ", `") + quote(n) + "`";
  else
    a = range_text(k.range);
  if (!k.doc.allowed.empty()) a += (a.empty() ? "" : "; ") + std::string(k.doc.allowed);
  return a;
}

template <class S>
void write_row(std::ostream& o, const Key<S>& k) {
  const std::string_view type = k.doc.type.empty() ? kind_name(k.field.kind) : k.doc.type;
  o << "| `" << k.name << "` | " << type << " | " << cell(std::string(k.unit)) << " | " << default_text(k) << " | "
    << cell(allowed_text(k)) << " | " << k.doc.meaning << " |\n";
}

template <class S>
void write_section(std::ostream& o, const Table<S>& t) {
  o << "\n" << t.heading << "\n";
  paragraph(o, t.prose);
  for (const Group<S>& g : t.groups) {
    paragraph(o, g.prose);
    if (g.keys.empty()) continue;
    o << "\n| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    for (const Key<S>& k : g.keys) write_row(o, k);
  }
}

// The table's name in its heading ("time" of "## [time] (req)").
template <class S>
std::string table_name(const Table<S>& t) {
  const auto a = t.heading.find('['), b = t.heading.find(']');
  return std::string(t.heading.substr(a + 1, b - a - 1));
}

// The keys of a rule, as `table.key` list items.
template <class S>
void restart_keys(std::string& out, const Table<S>& t, RestartRule rule) {
  for (const auto& g : t.groups)
    for (const auto& k : g.keys)
      if (k.restart == rule) out += (out.empty() ? "`" : ", `") + table_name(t) + "." + std::string(k.name) + "`";
}

template <class... Tables>
void write_restarts(std::ostream& o, const Tables&... tables) {
  std::string free, forced;
  (restart_keys(free, tables, RestartRule::Free), ...);
  (restart_keys(forced, tables, RestartRule::Forced), ...);
  o << "\n## Restarts\n\n`valvefsi run CASE --out OUT --restart` continues the run in OUT from its "
       "`checkpoint.bin`, which records the program's version and every key of the resolved case. The restart "
       "compares them with CASE before it touches OUT. Free to change: "
    << free << ". With `--force` (numerical settings a stalled run may need, or another program version): " << forced
    << ". Any other key that differs refuses the restart with one line naming it and both values.\n";
}

}  // namespace

std::string keys_markdown() {
  std::ostringstream o;
  o << trim(kIntro) << "\n";
  write_section(o, kCaseTable);
  write_section(o, kMeshTable);
  write_section(o, kChannelCylinderTable);
  write_section(o, kValveChannelTable);
  write_section(o, kBlockChannelTable);
  write_section(o, kBileafletChannelTable);
  write_section(o, kGeometryTable);
  write_section(o, kChannelCylinder3dTable);
  write_section(o, kBodyTable);
  write_section(o, kBeamTable);
  write_section(o, kContactTable);
  write_section(o, kMeshMotionTable);
  write_section(o, kCouplingTable);
  write_section(o, kFluidTable);
  write_section(o, kIndicesTable);
  write_section(o, kBoundaryTable);
  write_section(o, kClosedPhaseTable);
  write_section(o, kTimeTable);
  write_section(o, kNewtonTable);
  write_section(o, kLinearSolverTable);
  write_section(o, kForcesTable);
  write_section(o, kOutputTable);
  write_restarts(o, kCaseTable, kMeshTable, kChannelCylinderTable, kValveChannelTable, kBlockChannelTable,
                 kBileafletChannelTable, kGeometryTable, kChannelCylinder3dTable, kBodyTable, kBeamTable, kContactTable, kMeshMotionTable, kCouplingTable,
                 kFluidTable, kIndicesTable, kBoundaryTable, kClosedPhaseTable, kTimeTable, kNewtonTable, kLinearSolverTable, kForcesTable,
                 kOutputTable);
  paragraph(o, kValveOutput);
  paragraph(o, kShippedCases);
  return o.str();
}

}  // namespace valvefsi::cases
