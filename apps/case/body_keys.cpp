// The keys of [body], [beam] and [contact], with their sections of cases/KEYS.md. Rules
// between keys, and the URDF: valve_sections.cpp, block_sections.cpp, bileaflet_sections.cpp.
#include "apps/case/case_keys.hpp"
#include "apps/case/key_fields.hpp"

namespace valvefsi::cases::detail {
namespace {

// ---------------------------------------------------------------- [body] integrator

// The words of body.integrator: the fluid's scheme, a free member of the thesis's (α, β, γ)
// family of eq. VII.11, or one of its named members (REFERENCE.md §2, Table VII.3).
struct Integrator {
  bool family;
  bool preset;  // sets alpha, beta, gamma
  double alpha, beta, gamma;
};
constexpr Names<Integrator, 7> kIntegratorWords = {{
    {"time_scheme", {false, false, 1, 1, 0}},
    {"family", {true, false, 1, 1, 0}},
    {"backward_euler", {true, true, 1, 1, 0}},
    {"newmark_trapezoidal", {true, true, 0.25, 0.5, 0.25}},
    {"newmark_implicit", {true, true, 0.5, 1, 0}},
    {"newmark_damped", {true, true, 0.4, 0.6, 0.1}},
    {"explicit", {true, true, 0, 0, 0}},  // Table VII.1: partitioned only (see read_coupling)
}};

bool read_integrator(const Scope& s, const Key<BodyConfig>& k, BodyConfig& b) {
  Integrator i{};
  if (!s.enumeration(k.name, i, kIntegratorWords)) return false;
  b.integrator = i.family ? BodyConfig::Integrator::Family : BodyConfig::Integrator::TimeScheme;
  if (i.preset) b.alpha = i.alpha, b.beta = i.beta, b.gamma = i.gamma;
  return true;
}

// A preset is written as the "family" it resolves to, with its parameters.
constexpr Field<BodyConfig> kIntegratorField = {
    Kind::Choice, &read_integrator,
    [](const BodyConfig& b) {
      return quote(b.integrator == BodyConfig::Integrator::Family ? "family" : "time_scheme");
    },
    &choice_names<kIntegratorWords>};

// ---------------------------------------------------------------- [body]

bool bileaflet(const CaseConfig& c) { return c.mesh.source == MeshSource::BileafletChannel; }

std::string one_body(std::string_view why_not, const CaseConfig& c) {
  return bileaflet(c) ? std::string(why_not) : "";
}

std::string only_family(const BodyConfig& b, const CaseConfig&) {
  return b.integrator == BodyConfig::Integrator::Family ? "" : "only with integrator = \"family\"";
}

constexpr Key<BodyConfig> kBodyKeys[] = {
    {.name = "urdf",
     .field = path<&BodyConfig::urdf>("URDF file"),
     .missing = "required key is missing (the URDF file of the body's joint)",
     .doc = {.meaning = "URDF file, relative to the case file's folder (or absolute).", .allowed = "an existing file"}},
    {.name = "joints",
     .field = strings<&BodyConfig::joints>(),
     .applies = [](const BodyConfig&, const CaseConfig& c) -> std::string {
       return bileaflet(c) || c.mesh.source == MeshSource::Geometry
                  ? ""
                  : "only for a bileaflet_channel or geometry mesh (one body takes joint = \"NAME\")";
     },
     .check = [](const BodyConfig& b, const CaseConfig& c) -> std::string {
       if (!bileaflet(c)) return b.joints.empty() ? "needs at least one joint name" : "";
       return b.joints.size() == 2 ? ""
                                   : "required: the upper and the lower leaflet's joint names, joints = [\"upper\", "
                                     "\"lower\"]";
     },
     .doc = {.meaning = "The upper and the lower leaflet's pivots (bileaflet channel, required); on a geometry mesh, "
                        "the bodies that close on [contact], each cut out of the conduit as its link's shape file, "
                        "its outline the group named after its link.",
             .allowed = "two revolute joints of the file for a bileaflet channel; one or more for a geometry mesh",
             .type = "[string, ...]"}},
    {.name = "joint",
     .field = string<&BodyConfig::joint>(),
     .missing = "required key is missing (the name of the URDF joint)",
     .applies = [](const BodyConfig& b, const CaseConfig& c) -> std::string {
       if (c.mesh.source == MeshSource::Geometry && !b.joints.empty())
         return "not with joints (bodies that close on [contact] take joints; one hinged leaflet with stops, joint)";
       return one_body("a bileaflet valve has two: joints = [\"upper\", \"lower\"]", c);
     },
     .doc = {.meaning = "The leaflet's hinge, or the block's slide.",
             .allowed = "a revolute joint of the file (prismatic for a block channel); not for a bileaflet channel"}},
    {.name = "surface",
     .field = string<&BodyConfig::surface>(),
     .applies = [](const BodyConfig& b, const CaseConfig& c) -> std::string {
       if (c.mesh.source == MeshSource::Geometry && !b.joints.empty())
         return "not with joints: each body's outline is the group named after its URDF link";
       return one_body("the bileaflet_channel mesh's surfaces are \"leaflet_upper\" and \"leaflet_lower\"", c);
     },
     .doc = {.meaning = "Mesh boundary of the body.",
             .allowed = "the mesh's: `\"leaflet\"` or `\"block\"`",
             .fallback = "`\"leaflet\"` (`\"block\"` for a block channel)"}},
    {.name = "geometric_length",
     .field = number<&BodyConfig::geometric_length>(),
     .unit = "m",
     .range = kPositive,
     .applies = [](const BodyConfig&, const CaseConfig& c) -> std::string {
       return c.mesh.source == MeshSource::ValveChannel ? "" : "only for a valve_channel leaflet";
     },
     .omit_default = true,
     .doc = {.meaning = "Length of the leaflet as **meshed**, when a case reads the geometry differently from the "
                        "URDF box (the thesis's 22 mm leaflet at 22° does not fit in its 20 mm channel, REFERENCE.md "
                        "§3); the inertia stays the URDF's.",
             .allowed = "a valve_channel leaflet only",
             .fallback = "the box length"}},
    {.name = "integrator",
     .field = kIntegratorField,
     .applies = [](const BodyConfig&, const CaseConfig& c) {
       return one_body("the leaflets are integrated with the fluid's time scheme", c);
     },
     .doc = {.meaning = "Time integration of the body: with the fluid (`time.scheme`, BDF1/BDF2 for both), or a member "
                        "of the thesis's (α, β, γ) family of eq. VII.11 (REFERENCE.md §2), which needs `time.scheme = "
                        "\"backward_euler\"` (the thesis's fluid); the fluid then sees the wall velocity (xⁿ⁺¹ − "
                        "xⁿ)/Δt. Presets: (1, 1, 0), (1/4, 1/2, 1/4), (1/2, 1, 0), (0.4, 0.6, 0.1), (0, 0, 0). The "
                        "resolved case writes a preset as `\"family\"` with its parameters.",
             .allowed = "not for a bileaflet channel"}},
    {.name = "alpha",
     .field = number<&BodyConfig::alpha>(),
     .range = at_least(0),
     .applies = only_family,
     .doc = {.meaning = "α of the family. α = 0 (explicit: the position does not depend on θ̈ⁿ⁺¹) needs a "
                        "partitioned `[coupling]` mode.",
             .allowed = "only with `\"family\"`; a preset sets them",
             .fallback = "**req** with `\"family\"`"}},
    {.name = "beta",
     .field = number<&BodyConfig::beta>(),
     .applies = only_family,
     .doc = {.meaning = "β of the family.",
             .allowed = "only with `\"family\"`; a preset sets them",
             .fallback = "**req** with `\"family\"`"}},
    {.name = "gamma",
     .field = number<&BodyConfig::gamma>(),
     .applies = only_family,
     .doc = {.meaning = "γ of the family.",
             .allowed = "only with `\"family\"`; a preset sets them",
             .fallback = "**req** with `\"family\"`"}},
};
constexpr Group<BodyConfig> kBodyGroups[] = {{"", kBodyKeys}};

// ---------------------------------------------------------------- [beam]

constexpr Key<BeamConfig> kBeamKeys[] = {
    {.name = "segments",
     .field = integer<&BeamConfig::segments>(),
     .range = interval(1, 200, "[]"),
     .missing = "required key is missing (the number of segments N)",
     .doc = {.meaning = "N. The cantilever tests give order 2 in N: 1 % tip-deflection error at N = 10 and 0.25 % at "
                        "N = 20."}},
    {.name = "bending_stiffness",
     .field = number<&BeamConfig::bending_stiffness>(),
     .unit = "N m²",
     .range = interval(0, 1000, "(]"),
     .missing = "required key is missing (EI per metre of depth, N m^2)",
     .doc = {.meaning = "EI per metre of depth (ch. XI: 2.7e-5).",
             .allowed = "a 0.7 mm pyrolytic-carbon leaflet has 0.9; a stiffer one is rigid (a rigid [body]): at 1e6 "
                        "the ch. XI case's first 3 ms, its steps cut, did not end in 100 s; at 1e300 the Jacobian was "
                        "singular"}},
    {.name = "hinge_stiffness",
     .field = number<&BeamConfig::hinge_stiffness>(),
     .unit = "N m/rad",
     .range = kPositive,
     .missing = "required key is missing (k_s,hinge per metre of depth, N m/rad)",
     .doc = {.meaning = "k_s,hinge per metre of depth (ch. XI: 0.0075)."}},
    {.name = "rest_angle",
     .field = number<&BeamConfig::rest_angle>(),
     .unit = "rad",
     .range = {.lo = -3.2, .hi = 3.2, .phrase = "an angle in radians within [-3.2, 3.2]"},
     .doc = {.meaning = "Direction of the stress-free straight chain. Away from the initial angle, the leaflet starts "
                        "preloaded (e.g. shut against a wall).",
             .fallback = "the initial angle"}},
};
constexpr Group<BeamConfig> kBeamGroups[] = {{"", kBeamKeys}};

// ---------------------------------------------------------------- [contact]

constexpr Key<ContactConfig> kContactKeys[] = {
    {.name = "min_gap",
     .field = number<&ContactConfig::min_gap>(),
     .unit = "m",
     .range = kPositive,
     .missing = "required key is missing (the fluid gap kept open, m)",
     .doc = {.meaning = "g_min: the fluid gap kept open, so the mesh stays valid.",
             .allowed = ">= `mesh.valve_channel.min_gap` (`mesh.bileaflet_channel.min_gap` for the bileaflet valve)"}},
    {.name = "search_distance",
     .field = number<&ContactConfig::search_distance>(),
     .unit = "m",
     .range = kLength,
     .doc = {.meaning = "Pairs closer than this at a step's start are candidates.",
             .allowed = "> 2 `min_gap`; at most 100 m, as every length of the generated meshes"}},
    {.name = "restitution",
     .field = number<&ContactConfig::restitution>(),
     .range = {.lo = 0, .hi = 1, .note = "(0: inelastic impacts)"},
     .doc = {.meaning = "Coefficient of restitution e. After an impact, the next step must leave at e times the "
                        "approach speed (the gap rate of the step before), unless the loads drive it away faster. 0: "
                        "inelastic."}},
    {.name = "walls",
     .field = strings<&ContactConfig::walls>(),
     .check = [](const ContactConfig& k, const CaseConfig&) -> std::string {
       return k.walls.empty() ? "needs at least one boundary group" : "";
     },
     .doc = {.meaning = "The boundary groups the bodies touch besides each other (a conduit file may name a seat "
                        "ring or a housing apart from the wall).",
             .allowed = "groups with a `no_slip` [boundary] table",
             .type = "[string, ...]"}},
};
constexpr Group<ContactConfig> kContactGroups[] = {{"", kContactKeys}};

}  // namespace

constexpr Table<BodyConfig> kBodyTable = {.heading = "## [body]", .prose = R"md(
Required with `mesh.source = "valve_channel"`, `"block_channel"` or `"bileaflet_channel"`, not
allowed otherwise. For a
block channel the joint must be prismatic along x (the slide position s [m] is its
coordinate, the URDF `mass` its inertia, `surface = "block"`; history.csv then has `s [m]`,
`s [mm]`, `s_dot`, `s_ddot`, `fluid_force [N/m]`, `stop_force [N/m]` in place of the angle
columns, and summary.json `position_max_m`/`position_min_m` in place of the angle
statistics). For a valve channel: one rigid leaflet on a
revolute joint read from a URDF file (`physics/rigid_joint.hpp` documents the frames and the 2D
conventions: the model lies in the root link's x-y plane, θ is measured from the downward
vertical, positive downstream; mass and inertia are per metre of depth). From the joint: the
hinge point (joint origin), the stops (`limit lower/upper` [rad]), the initial angle
(attribute `valvefsi_initial`), the inertia about the hinge (the child link's `inertial`, moved
to the hinge by the parallel-axis theorem) and the leaflet's length and thickness (its
collision `box`, which must span from the hinge to the tip). URDF errors (missing file or
link, non-revolute joint, zero inertia, axis not along z) are one line naming the URDF.
For a bileaflet channel: `urdf` and `joints = ["upper", "lower"]`, two revolute joints whose
origins are the pivots on the valve plane (mirror images about y = 0). Their collision boxes
(the same for both) give chord, thickness and pivot offset (the box spans box_offset ± c/2
along the link's −y). The upper joint's `upper` limit and the lower joint's `lower` limit are
the opening stops; closing is on contact (`cases/urdf/ats22_bileaflet.urdf`).
)md",
                                          .groups = kBodyGroups};

constexpr Table<BeamConfig> kBeamTable = {.heading = "## [beam]", .prose = R"md(
Only with a [body] on a valve_channel mesh. It makes the leaflet flexible: the thesis's ch. XI
chain of N rigid segments joined by torsional springs EI/Δl, with the first joined to the wall
by k_s,hinge (`physics/beam_segment_leaflet.hpp`). The beam's N angles are solved in the same
Newton system as the fluid (`physics/flexible_leaflet_flow.hpp`).

The [body] URDF still gives the hinge, the initial angle, the length and thickness (its
collision box) and the mass per metre of depth (its inertial mass, spread uniformly). The
URDF's limits are not used. The stress-free shape is straight at `rest_angle` (default: the
initial angle). The beam
is integrated with `time.scheme`; `[coupling]` must be monolithic and `body.integrator`
`"time_scheme"`.

Output: `history.csv` has the tip position, the root and tip angles, the remesh flag and
probe pressures; `shape.csv` has every joint, hinge to tip, per step; `summary.json` has
`tip_x_max`, `tip_y_min`, `wss_ventricular_avg_max`, `wss_aortic_avg_max` (the largest
face-averaged wall shear stress of any step), `wss_ventricular_max`, `wss_aortic_max`, `segments`,
`remeshes`, `min_mesh_quality`, `dofs`, `steps`, `newton_iterations`, `worst_newton_iterations`,
`newton_backtracks` (step halvings, `newton.max_backtracks`), `newton_fresh_retries` (Newton
iterations redone on a fresh Jacobian without the contact curvature), `factorizations` and
`wall_seconds`. Wall shear stress (`physics/wall_shear_stress.hpp`) is the
tangential part of μ(∇u + ∇uᵀ)n on each face. The ventricular face is the one the forward flow
comes from; the aortic face looks into the sinus. `history.csv` has each face's mean and maximum
per step, and `output.wss_profile_times` writes `wss_profiles.csv`, the distribution along both
faces.
Checkpoints and `--restart` work as for rigid leaflets (the mesh in use is saved once per remesh).
)md",
                                          .groups = kBeamGroups};

constexpr Table<ContactConfig> kContactTable = {.heading = "## [contact]", .prose = R"md(
Only with a [beam] leaflet or a bileaflet channel (required there). Contact between the
leaflets and the walls of the mesh (the "wall" group: channel walls, sinus, fillet; the
conduit and housing), and between the two leaflets of a bileaflet valve, is a set of inequality constraints of every Newton
step (`physics/contact_set.hpp`, solved with Ipopt inside the step: `fem/newton.hpp`). The
contact points are every joint of the chain but the hinge, on both faces, including the tip's
corners; for a rigid bileaflet leaflet, six points on each face from edge to edge, corners
included, against the walls and the other leaflet's outline. The walls are the mesh's boundary facets (two chords per curved edge). Each point and
wall segment within `search_distance` at a step's start gives g = distance − min_gap ≥ 0, a force
λ ≥ 0 and λ g = 0. At convergence these hold exactly (to 1e-10 m), with the force balance. A step
that moves a point by more than (search_distance − min_gap)/2 is cut. The candidates are chosen
again after every remesh, and the restitution's memory of the last impact is lost there.
Impacts are inelastic unless `restitution` > 0. `history.csv` gets `contacts` (the number with
λ > 0), `contact_force [N/m]` (their sum) and `contact_gap_min [m]` (the smallest gap of any
candidate, `inf` when none is near); `summary.json` gets `contact_active_steps` and
`contact_force_max`.
)md",
                                                .groups = kContactGroups};

}  // namespace valvefsi::cases::detail
