// The keys of [mesh] and of its generated meshes' tables, with their sections of
// cases/KEYS.md. Rules between keys: case_reader.cpp (read_mesh) and the *_sections.cpp files.
#include "apps/case/case_keys.hpp"
#include "apps/case/key_fields.hpp"

namespace valvefsi::cases::detail {
namespace {

// ---------------------------------------------------------------- [mesh]

std::string only_mesh_file(const MeshConfig& m, const CaseConfig&) {
  return m.source == MeshSource::File ? "" : "only allowed when mesh.source = \"file\"";
}
std::string only_generated(const MeshConfig& m, const CaseConfig&) {
  return m.source != MeshSource::File ? "" : "only allowed for a generated mesh, not mesh.source = \"file\"";
}

constexpr Key<MeshConfig> kMeshKeys[] = {
    {.name = "source",
     .field = choice<&MeshConfig::source, kMeshSources>(),
     .doc = {.meaning = "Generate the benchmark mesh, read one, generate the 2D aortic-valve channel with a hinged "
                        "leaflet (needs a [body]), the channel with a sliding block of the finite-element gap test "
                        "(needs a [body]), the bileaflet mechanical valve in its conduit (needs a [body] with two "
                        "joints and [contact]), or mesh a conduit from a geometry file minus the [body]'s shape from its "
                        "URDF ([mesh.geometry])."}},
    {.name = "file",
     .field = path<&MeshConfig::file>("mesh file"),
     .missing = "required when mesh.source = \"file\"",
     .applies = only_mesh_file,
     .doc = {.meaning = "Mesh file, relative to the case file's folder (or absolute). Stored resolved and absolute.",
             .allowed = "only with `source = \"file\"`, required then; the file must exist"}},
    {.name = "dimension",
     .field = integer<&MeshConfig::dimension>(),
     .range = {.lo = 2, .hi = 3, .phrase = "2 or 3"},
     .applies = only_mesh_file,
     .omit_default = true,
     .doc = {.meaning = "What the mesh file holds: 2 (6-node triangles, every other kind of case) or 3 (10-node "
                        "tetrahedra: a 3D flow, solver/flow_problem_3d.hpp).",
             .allowed = "only with `source = \"file\"`"}},
    {.name = "order",
     .field = integer<&MeshConfig::order>(),
     .range = {.lo = 1, .hi = 2, .phrase = "1 or 2"},
     .doc = {.meaning = "Geometric order of the elements (2: curved boundaries)."}},
    {.name = "size_scale",
     .field = number<&MeshConfig::size_scale>(),
     .range = kPositive,
     .applies = only_generated,
     .doc = {.meaning = "Multiplies every element size `h_*` of the generated mesh (one knob for mesh studies: h ∝ "
                        "size_scale).",
             .allowed = "generated meshes only"}},
    {.name = "max_cells",
     .field = integer<&MeshConfig::max_cells>(),
     .unit = "cells",
     .range = at_least(1),
     .doc = {.meaning = "The largest mesh a case may ask for, refused when the case is read: a generated mesh's cell "
                        "count estimated from its sizes before Gmsh runs (`mesh/cell_estimate.hpp`: an over-estimate, "
                        "1.2 to 4 times Gmsh's count for the shipped cases), a file's counted. The default is sized "
                        "for 24 GiB: a rigid-leaflet run took 50 KB per cell (tue_validation at size_scale 0.25: "
                        "43 600 cells, 2.2 GB peak), so 300 000 cells need about 15 GB, with room for the "
                        "factorization's growth with n log n. Raise it on a larger machine.",
             .allowed = "a generated mesh's estimate or a file's cells <= max_cells"},
     .restart = RestartRule::Free},
};
constexpr Group<MeshConfig> kMeshGroups[] = {{"", kMeshKeys}};
constexpr std::string_view kMeshTables[] = {"channel_cylinder", "valve_channel", "block_channel",
                                            "bileaflet_channel", "geometry", "channel_cylinder_3d"};

// Every length of a generated mesh: OpenCASCADE, Gmsh's geometry kernel, resolves 1e-7 m, and
// no channel here is near 100 m; coordinates near 1e300 make Gmsh abort the process ([mesh]'s
// prose in KEYS.md says so).
constexpr Range kGeometryLength = interval(1e-6, 100, "[]");

// A length [m] of a generated mesh; `allowed`: its rule against the other keys.
template <auto M>
constexpr Key<ObjectOf<M>> length(std::string_view name, std::string_view meaning, std::string_view allowed = "") {
  return {.name = name,
          .field = number<M>(),
          .unit = "m",
          .range = kGeometryLength,
          .doc = {.meaning = meaning, .allowed = allowed}};
}

// ---------------------------------------------------------------- [mesh.channel_cylinder]

using CC = ChannelCylinderParams;
constexpr Key<CC> kChannelCylinderKeys[] = {
    length<&CC::length>("length", "Channel length."),
    length<&CC::height>("height", "Channel height."),
    {.name = "center",
     .field = point<&CC::center>(),
     .unit = "m",
     .doc = {.meaning = "Cylinder centre.", .allowed = "strictly inside the channel"}},
    {.name = "radius",
     .field = number<&CC::radius>(),
     .unit = "m",
     .range = kGeometryLength,
     .doc = {.meaning = "Cylinder radius.", .allowed = "the cylinder must lie strictly inside the channel"}},
    length<&CC::h_far>("h_far", "Element size far from the cylinder."),
    {.name = "h_cylinder",
     .field = number<&CC::h_cylinder>(),
     .unit = "m",
     .range = kGeometryLength,
     .doc = {.meaning = "Element size on the cylinder.", .allowed = "<= `radius`"}},
    length<&CC::h_wake>("h_wake", "Element size in the wake box."),
    length<&CC::wake_length>("wake_length", "Length of the wake box behind the cylinder."),
    length<&CC::refine_distance>("refine_distance", "Distance over which h grows from `h_cylinder` to `h_far`."),
};
constexpr Group<CC> kChannelCylinderGroups[] = {{"", kChannelCylinderKeys}};

// ---------------------------------------------------------------- [mesh.channel_cylinder_3d]

using CC3 = ChannelCylinder3dParams;
constexpr Key<CC3> kChannelCylinder3dKeys[] = {
    length<&CC3::length>("length", "Channel length (along x)."),
    length<&CC3::height>("height", "Channel height and width (y and z)."),
    {.name = "center",
     .field = point<&CC3::center>(),
     .unit = "m",
     .doc = {.meaning = "The cylinder's axis (along z) passes through (x, y).", .allowed = "the cylinder strictly inside the channel"}},
    {.name = "radius",
     .field = number<&CC3::radius>(),
     .unit = "m",
     .range = kGeometryLength,
     .doc = {.meaning = "Cylinder radius.", .allowed = "the cylinder strictly inside the channel"}},
    length<&CC3::h_far>("h_far", "Element size far from the cylinder."),
    {.name = "h_cylinder",
     .field = number<&CC3::h_cylinder>(),
     .unit = "m",
     .range = kGeometryLength,
     .doc = {.meaning = "Element size on the cylinder.", .allowed = "<= `radius`"}},
    length<&CC3::refine_distance>("refine_distance", "Distance over which h grows from `h_cylinder` to `h_far`."),
};
constexpr Group<CC3> kChannelCylinder3dGroups[] = {{"", kChannelCylinder3dKeys}};

// ---------------------------------------------------------------- [mesh.valve_channel]

using VC = ValveChannelParams;
constexpr Key<VC> kValveChannelKeys[] = {
    length<&VC::channel_height>("channel_height", "h."),
    length<&VC::inflow_length>("inflow_length", "l1, inlet to the upstream sinus edge."),
    length<&VC::outflow_length>("outflow_length", "l2, downstream sinus edge to the outlet."),
    length<&VC::sinus_radius>("sinus_radius", "r1."),
    length<&VC::transition_radius>("transition_radius", "r2, rounding of the downstream sinus edge (7 mm in ch. VII).",
                                   "ends before the outlet: sqrt(r1² + 2 r1 r2) − r1 < `outflow_length`"),
    length<&VC::min_gap>("min_gap", "Smallest fluid gap leaflet–wall the mesher accepts; a leaflet closer to a wall "
                                    "at its initial or closed angle is rejected when the case is read."),
    length<&VC::h_far>("h_far", "Element size far from the leaflet."),
    length<&VC::h_leaflet>("h_leaflet", "Element size on the leaflet."),
    length<&VC::h_gap>("h_gap", "Element size at the tip and in the tip gap."),
    length<&VC::h_sinus>("h_sinus", "Element size on the sinus and fillet arcs."),
    length<&VC::refine_distance>("refine_distance", "Distance over which sizes grow to `h_far`."),
};
constexpr Group<VC> kValveChannelGroups[] = {{"", kValveChannelKeys}};
constexpr std::string_view kFromLeafletUrdf =
    "comes from the [body] URDF (its collision box, joint origin and valvefsi_initial), not from [mesh.valve_channel]";
constexpr Refusal kValveChannelRefused[] = {
    {"leaflet_length", "comes from the [body] URDF (its collision box, joint origin and valvefsi_initial), not from "
                       "[mesh.valve_channel] (set body.geometric_length to mesh another length)"},
    {"leaflet_thickness", kFromLeafletUrdf},
    {"hinge_x", kFromLeafletUrdf},
    {"hinge_offset", kFromLeafletUrdf},
    {"theta", kFromLeafletUrdf},
};

// ---------------------------------------------------------------- [mesh.block_channel]

using BC = BlockChannelParams;
constexpr Key<BC> kBlockChannelKeys[] = {
    length<&BC::length>("length", "Channel length."),
    length<&BC::height>("height", "Channel height H; the gap fraction is a = 2 gap / H."),
    length<&BC::h_far>("h_far", "Element size away from the block."),
    length<&BC::h_gap>("h_gap", "Element size on the block and in the gaps (at most gap/3)."),
};
constexpr Group<BC> kBlockChannelGroups[] = {{"", kBlockChannelKeys}};
constexpr std::string_view kFromBlockUrdf =
    "comes from the [body] URDF (the block's collision box and joint origin), not from [mesh.block_channel]";
constexpr Refusal kBlockChannelRefused[] = {
    {"block_length", kFromBlockUrdf}, {"gap", kFromBlockUrdf}, {"block_x", kFromBlockUrdf}};

// ---------------------------------------------------------------- [mesh.bileaflet_channel]

using BL = BileafletChannelParams;
constexpr Key<BL> kBileafletChannelKeys[] = {
    length<&BL::inlet_diameter>("inlet_diameter", "D_in, the conduit up to the housing."),
    {.name = "outlet_diameter",
     .field = number<&BL::outlet_diameter>(),
     .unit = "m",
     .range = kGeometryLength,
     .doc = {.meaning = "D_out downstream: equal for a straight conduit, 0.040 for the thesis's expanding one.",
             .allowed = ">= `inlet_diameter`"}},
    length<&BL::upstream_length>("upstream_length", "Inlet to the valve plane (where the pivots must lie)."),
    length<&BL::downstream_length>("downstream_length", "The valve plane to the outlet.",
                                   "> `housing_length` / 2 (+ `expansion_length` when expanding)"),
    length<&BL::expansion_length>("expansion_length",
                                  "Length of the expansion ramp (two tangent arcs) from the housing's downstream face.",
                                  "> (`outlet_diameter` − `inlet_diameter`) / 2 when expanding"),
    length<&BL::orifice_diameter>("orifice_diameter", "The housing ring's inner diameter.", "< `inlet_diameter`"),
    length<&BL::housing_length>("housing_length", "The ring's axial length (centred on the valve plane).",
                                "< 2 `upstream_length`"),
    {.name = "housing_chamfer",
     .field = number<&BL::housing_chamfer>(),
     .unit = "m",
     .range = interval(0, 100, "[]"),
     .doc = {.meaning = "The axial length of each of the ring's 45° chamfers (0: a step).",
             .allowed = "< `housing_length` / 2"}},
    length<&BL::min_gap>("min_gap",
                         "The smallest fluid gap a mesh may have (`contact.min_gap` must be at least this)."),
    length<&BL::h_far>("h_far", "Element size far from the valve."),
    length<&BL::h_leaflet>("h_leaflet", "Element size on the leaflets."),
    length<&BL::h_gap>("h_gap", "Element size at the leaflets' edges; every gap gets ≥ 2 cells across."),
    length<&BL::h_housing>("h_housing", "Element size on the housing."),
    length<&BL::refine_distance>("refine_distance", "Leaflet and housing sizes grow to `h_far` over this distance."),
};
constexpr Group<BL> kBileafletChannelGroups[] = {{"", kBileafletChannelKeys}};
constexpr std::string_view kFromLeafletsUrdf = "comes from the [body] joints' URDF (collision boxes, joint origins, "
                                               "valvefsi_initial), not from [mesh.bileaflet_channel]";
constexpr Refusal kBileafletChannelRefused[] = {
    {"leaflet_chord", kFromLeafletsUrdf}, {"leaflet_thickness", kFromLeafletsUrdf}, {"pivot_offset", kFromLeafletsUrdf},
    {"pivot_y", kFromLeafletsUrdf},       {"phi_upper", kFromLeafletsUrdf},         {"phi_lower", kFromLeafletsUrdf}};

// ---------------------------------------------------------------- [mesh.geometry]

using GP = GeometryParams;
constexpr Range kArcAngle = interval(1e-3, 1, "(]");
constexpr Key<GP> kGeometryKeys[] = {
    {.name = "conduit",
     .field = path<&GP::conduit>("conduit file"),
     .missing = "required key is missing (the conduit's geometry file, a .geo on the OpenCASCADE kernel)",
     .doc = {.meaning = "The conduit: a Gmsh `.geo` script with `SetFactory(\"OpenCASCADE\")` (it may `Merge` a `.brep` or "
                        "`.step`), relative to the case file's folder (or absolute). Its named physical curve groups "
                        "(`Physical Curve(\"inlet\") = {...}`) are the boundaries the [boundary] tables name; every "
                        "boundary curve must be in one.",
             .allowed = "an existing file"}},
    length<&GP::h_far>("h_far", "Element size away from the bodies."),
    length<&GP::h_body>("h_body", "Element size on the bodies' outlines, growing to `h_far` over `refine_distance`."),
    length<&GP::h_gap>("h_gap", "Element size at the bodies' sharp corners and across each body's narrowest gap "
                                "(there at most gap / 3)."),
    length<&GP::refine_distance>("refine_distance", "Distance over which sizes grow to `h_far`."),
    length<&GP::min_gap>("min_gap", "The narrowest gap a body may leave to the walls or another body; a pose with a "
                                    "narrower one is refused when it is meshed."),
    {.name = "wall_arc_angle",
     .field = number<&GP::wall_arc_angle>(),
     .unit = "rad",
     .range = kArcAngle,
     .doc = {.meaning = "Angle per edge on the conduit's curved curves (size = angle × radius, growing to `h_far` over "
                        "`refine_distance`), so the curved edges follow them."}},
    {.name = "body_arc_angle",
     .field = number<&GP::body_arc_angle>(),
     .unit = "rad",
     .range = kArcAngle,
     .doc = {.meaning = "Angle per edge on the bodies' curved curves (a rounded root or edge), growing with slope 0.3."}},
};
constexpr Group<GP> kGeometryGroups[] = {{"", kGeometryKeys}};

}  // namespace

constexpr Table<MeshConfig> kMeshTable = {
    .heading = "## [mesh]",
    .prose = R"md(
Optional table; the default is the generated channel_cylinder mesh.

The generated meshes' keys are checked against each other when the case is read, before Gmsh
sees them (on some, such as a radius of 1e300, Gmsh aborts the process): every length is in
[1e-06, 100] m (OpenCASCADE, Gmsh's geometry kernel, resolves 1e-7 m; no channel here is near
100 m), the rules of each table below hold, and every element size `h_*`, times `size_scale`,
is at most the channel's width (`height`, `channel_height` or `orifice_diameter`: one cell
across it at least). A failure names the key, or `size_scale` when only the scaled size fails.
)md",
    .groups = kMeshGroups,
    .tables = kMeshTables};

constexpr Table<ChannelCylinderParams> kChannelCylinderTable = {.heading = "### [mesh.channel_cylinder]",
                                                                .prose = R"md(
Only allowed when `mesh.source = "channel_cylinder"`. Schäfer–Turek geometry: a channel
`[0, length] x [0, height]` with a circular hole. Its boundaries (physical groups) are
`inlet` (x = 0), `outlet` (x = length), `walls` (y = 0 and y = height), `cylinder`.
)md",
                                                                .groups = kChannelCylinderGroups};

constexpr Table<ChannelCylinder3dParams> kChannelCylinder3dTable = {.heading = "### [mesh.channel_cylinder_3d]",
                                                                    .prose = R"md(
Only allowed when `mesh.source = "channel_cylinder_3d"`: the Schäfer–Turek 3D channel
`[0, length] x [0, height] x [0, height]` minus a cylinder along z, meshed by Gmsh in 10-node
tetrahedra, curved on the cylinder (`mesh/tet_mesh_gmsh.hpp`). Its boundaries are `inlet`
(x = 0), `outlet` (x = length), `walls` (the four side faces) and `cylinder`. A 3D case is a
flow on a fixed mesh (no [body]): no-slip, velocity, pressure and do-nothing boundaries (the
open ones backflow-stabilised if asked), steady or BDF steps, the forces by `reference_area` and probes by
`pressure_points_3d`.
)md",
                                                                    .groups = kChannelCylinder3dGroups};

constexpr Table<ValveChannelParams> kValveChannelTable = {.heading = "### [mesh.valve_channel]",
                                                          .prose = R"md(
Only allowed when `mesh.source = "valve_channel"`: the 2D aortic-valve channel of the thesis
(REFERENCE.md §3; `mesh/valve_channel.hpp` has the drawing and the geometric choices). A channel
`[0, l1 + 2 r1 + l2] x [0, h]`, a half-disc sinus of radius `r1` centred on the top wall, the
downstream sinus edge rounded with `r2`, the leaflet hinged on the top wall. Its boundaries are
`inlet` (x = 0), `outlet`, `wall` (all rigid walls) and `leaflet` (the body: no [boundary] table).
The leaflet's length, thickness, hinge point and initial angle are **not** keys here: they come
from the [body] URDF (giving them here is an error that says so).
)md",
                                                          .groups = kValveChannelGroups,
                                                          .refused = kValveChannelRefused};

constexpr Table<BlockChannelParams> kBlockChannelTable = {.heading = "### [mesh.block_channel]",
                                                          .prose = R"md(
Only allowed when `mesh.source = "block_channel"`: the thesis's generic 1D coupling test
(ch. VII.2, REFERENCE.md §2.1) in 2D (`mesh/block_channel.hpp`). A channel `[0, length] x
[0, height]` with a rectangular block on its centre line that leaves a gap above and below it
and slides along x on a prismatic joint. Boundaries: `inlet`, `outlet`, `wall` (y = 0 and
y = height) and `block` (the body). The block's size, its centre and so the gap come from the
[body] URDF: the collision box is "length-along-x height-along-y depth", centred on the joint
origin, which must lie on y = height/2. `cases/gap_block.toml` is the shipped example.
)md",
                                                          .groups = kBlockChannelGroups,
                                                          .refused = kBlockChannelRefused};

constexpr Table<GeometryParams> kGeometryTable = {.heading = "### [mesh.geometry]",
                                                  .prose = R"md(
Only allowed when `mesh.source = "geometry"`: the fluid region from geometry files
(`mesh/conduit_with_bodies.hpp`). The conduit is the `conduit` file; each moving body is the
shape its URDF link names in `<collision><geometry><mesh filename="leaflet.brep"/>` (a `.brep`
or `.step` face in the plane z = 0 of the link frame, placed by the collision `<origin>`), or its
`<box>` primitive (a plate along the link's −y, as `physics/rigid_joint.hpp` reads it), at
its joint's angle, cut out of the conduit with OpenCASCADE booleans at every remesh. The
conduit's named curve groups are the boundaries. With `body.joint`: one hinged leaflet on its
stops (the `valve_channel` cases' physics), its outline the group `body.surface` (`"leaflet"` by
default). With `body.joints = [...]` and [contact]: bodies that close on contact (the bileaflet
valve's physics, `contact.walls` the groups they touch), each outline the group named after its
URDF link. A body may meet the walls only at its joint (within a tenth of its
extent: a leaflet hinged on the wall); a pose whose narrowest gap is below `min_gap` is
refused. `size_scale` multiplies `h_far`, `h_body`, `h_gap` and `wall_arc_angle` (not
`body_arc_angle`: a hinged root's fine edges keep a sliver near the open stop meshable, as in
the valve_channel generator). Hinged (revolute) bodies only so far. Shipped:
`cases/tue_validation_geometry.toml`, `cases/bileaflet_2d_straight_geometry.toml`,
`cases/tilting_disc_2d.toml` (`validation/geometry/README.md`).
)md",
                                                  .groups = kGeometryGroups};

constexpr Table<BileafletChannelParams> kBileafletChannelTable = {.heading = "### [mesh.bileaflet_channel]",
                                                                  .prose = R"md(
Only allowed when `mesh.source = "bileaflet_channel"`: a planar section of the ATS Open Pivot
22 mm bileaflet valve (REFERENCE.md §5) in a straight or expanding conduit
(`mesh/bileaflet_channel.hpp`: geometry, expansion shape, gap refinement). The leaflets'
chord, thickness, pivot offset, pivots and initial angles come from the two [body] joints;
naming them here is an error. Groups: `inlet`, `outlet`, `wall` (conduit and housing), and the
bodies' `leaflet_upper` and `leaflet_lower`. The valve closes on contact, so [contact] is
required. The run (`solver/rigid_bodies_problem.hpp`, two bodies) has no partitioned mode and
no [beam]; checkpoints and `--restart` work as for one leaflet. A leaflet that comes to rest on
the housing is held at its seat angle and let go when the wall would have to pull (the
contact's complementarity at the step; `physics/leaflet_seats.hpp` says why). `history.csv` has `q0 [rad]`, `q1 [rad]` (θ of each leaflet, `physics/rigid_joint.hpp`:
the upper leaflet's θ is φ, its angle from the valve plane; the lower one's is π − φ), their
degrees and rates, the contact columns of [contact], and `seated` (the leaflets on the
housing; the valve counts as closed for [indices] when both are), then the pressure probes
and `flow_in [m2/s]` (into the inlet) and `orifice_velocity [m/s]` (u_x at
`indices.orifice_point`), from which [indices] are computed. `summary.json` has
`phi_upper/lower_min/max_deg`, `contact_active_steps`, `stop_active_steps`,
`min_contact_gap_m` and the timing keys.
)md",
                                                                  .groups = kBileafletChannelGroups,
                                                                  .refused = kBileafletChannelRefused};

}  // namespace valvefsi::cases::detail
