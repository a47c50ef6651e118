// The keys of [mesh_motion], [coupling] and [indices], with their sections of cases/KEYS.md.
// Rules between keys: valve_sections.cpp (mesh_motion, coupling), case_reader.cpp (indices).
#include "apps/case/case_keys.hpp"
#include "apps/case/key_fields.hpp"

namespace valvefsi::cases::detail {
namespace {

// ---------------------------------------------------------------- [mesh_motion]

using MM = MeshMotionConfig;
constexpr Key<MM> kMeshMotionKeys[] = {
    {.name = "model",
     .field = choice<&MM::model, kMotionModels>(),
     .doc = {.meaning = "Plane-strain pseudo-elasticity, or a component-wise Laplace extension (fails beyond about 1 "
                        "rad of rotation)."}},
    {.name = "stiffening",
     .field = number<&MM::stiffening>(),
     .range = interval(0, 10, "[]"),
     .doc = {.meaning = "χ: stiffness ∝ (\\|K\\|min / \\|K\\|)^χ, so small cells near the leaflet move rigidly.",
             .allowed = "1 is the usual choice, 0 none; beyond 10 the factors of cells 100 times the smallest fall "
                        "below 1e-20 (at 100 the TU/e case's mesh-motion matrix was singular)"}},
    {.name = "poisson_ratio",
     .field = number<&MM::poisson_ratio>(),
     .range = interval(0, 0.5, "[)"),
     .doc = {.meaning = "Elasticity only."}},
    {.name = "remesh_quality",
     .field = number<&MM::remesh_quality>(),
     .range = {.lo = 0, .hi = 1, .hi_open = true, .note = "(0: never remesh)"},
     .doc = {.meaning = "Remesh threshold (0: never)."}},
    {.name = "remesh_angle_step",
     .field = number<&MM::remesh_angle_step>(),
     .unit = "rad",
     .range = {.lo = 0, .note = "[rad] (0: at the current angle)"},
     .doc = {.meaning = "Greater than 0: a new mesh is made only at the initial angles plus multiples of this "
                        "step, and a remesh is due when the predicted angle is a step from the mesh's (the "
                        "quality trigger stays as a safety net), so every run of a time-step study makes the same "
                        "meshes (solver/remesh_lattice.hpp). 0: remesh on quality alone, at the current angle."}},
    {.name = "remesh_time_step",
     .field = number<&MM::remesh_time_step>(),
     .unit = "s",
     .range = {.lo = 0, .note = "[s] (0: at any step)"},
     .applies = [](const MM& m, const CaseConfig&) -> std::string {
       // Its rules on [time] (fixed steps, a multiple of dt): case_reader.cpp, after [time].
       return m.remesh_angle_step > 0 ? "" : "only with mesh_motion.remesh_angle_step > 0";
     },
     .omit_default = true,
     .doc = {.meaning = "Greater than 0: a lattice remesh (`remesh_angle_step`) is only made at multiples of this "
                        "time, due when the angle predicted this time ahead is a lattice step from the mesh's, so "
                        "that every level of a time-step study whose steps divide it remeshes at the same times "
                        "onto the same meshes (the quality trigger stays as a safety net, at any step). 0: a "
                        "lattice remesh at the first step it is due, which differs by up to a step between levels.",
             .allowed = "a multiple of `time.dt`, with `remesh_angle_step` > 0 and fixed steps"}},
    {.name = "remesh_grading",
     .field = number<&MM::remesh_grading>(),
     .unit = "s",
     .range = {.lo = 0, .note = "[s] (0: whole steps after a remesh)"},
     .applies = [](const MM& m, const CaseConfig&) -> std::string {
       // Its rule on [time] (fixed steps): case_reader.cpp, after [time].
       return m.remesh_quality > 0 ? "" : "only where the case remeshes (mesh_motion.remesh_quality > 0)";
     },
     .omit_default = true,
     .doc = {.meaning = "Greater than 0: the steps after a remesh are those of the graded grid s_k = k² Δt² / (4T), "
                        "s the time since the remesh and T this key (each Δt √(s / T) + Δt² / (4T)), until they "
                        "reach Δt, landing back on the time grid; every Δt refines that grid alike, its first "
                        "step Δt² / (4T) included. The levels carried over to the new mesh "
                        "are not a solution of its equations; the flow next to the body relaxes onto one in a few "
                        "viscous times of the cells there (ρh²/μ, milliseconds), which whole steps of each Δt "
                        "resolve differently: every remesh then left a first-order difference in θ̇ between the "
                        "levels of a time-step study. On the TU/e case T = 0.01 s gives back second order over "
                        "the closing (validation/README.md, issue 19), for about T/Δt more steps a remesh (fewer where the "
                        "next remesh comes sooner).",
             .allowed = "fixed steps"}},
    {.name = "transfer",
     .field = choice<&MM::transfer, kTransferMethods>(),
     .doc = {.meaning = "How the velocity (both BDF levels, each at its own pose) moves to a new mesh: "
                        "`\"interpolation\"` evaluates the old P2 field at the new nodes; `\"projection\"` is the "
                        "L2 projection over the two meshes' intersection (exact for a field the new mesh holds, "
                        "∫u kept; mesh/galerkin_transfer.hpp); `\"divergence_free_projection\"` follows it with "
                        "the nearest discretely divergence-free field, the velocity kept on every boundary but the "
                        "outlet (physics/divergence_free_projection.hpp; on the TU/e case it does not raise the "
                        "time-step order through remeshes: validation/README.md)."}},
};
constexpr Group<MM> kMeshMotionGroups[] = {{"", kMeshMotionKeys}};

// ---------------------------------------------------------------- [coupling]

using Mode = CouplingConfig::Mode;

std::string not_with_mode(const CouplingConfig& k) { return "not used with mode = " + quote(name_of(k.mode, kCouplingModes)); }
std::string only_relaxed(const CouplingConfig& k, const CaseConfig&) {
  return k.mode == Mode::Relaxed ? "" : not_with_mode(k);
}
std::string only_derivative(const CouplingConfig& k, const CaseConfig&) {
  return k.mode == Mode::Derivative ? "" : not_with_mode(k);
}
std::string only_subiterating(const CouplingConfig& k, const CaseConfig&) {
  return k.mode == Mode::Relaxed || k.mode == Mode::Derivative ? "" : not_with_mode(k);
}

constexpr Key<CouplingConfig> kCouplingKeys[] = {
    {.name = "mode",
     .field = choice<&CouplingConfig::mode, kCouplingModes>(),
     .check = [](const CouplingConfig& k, const CaseConfig& c) -> std::string {
       const bool bileaflet = contact_bodies(c);
       return bileaflet && k.mode != Mode::Monolithic ? "the bileaflet valve is solved monolithically only" : "";
     },
     .doc = {.meaning = "`\"explicit\"`: one fluid solve per step at the predictor θ̈ⁿ, then θ̈ⁿ⁺¹ = M/I (Tables "
                        "VII.1–VII.2, with `body.integrator = \"explicit\"` or `\"family\"` with α = 0). "
                        "`\"relaxed\"`: θ̈ₖ₊₁ = θ̈ₖ + ω (Mₖ/I − θ̈ₖ) (eq. VII.27; ω = 1 is the thesis's \"explicit "
                        "coupling in the subiterations\"). `\"derivative\"`: dM/dθ̈ from solves at θ̈ⁿ and θ̈ⁿ + δ, "
                        "then θ̈ₖ₊₁ = (Mₖ − dM/dθ̈ θ̈ₖ)/(I − dM/dθ̈) (eq. VII.40–41).",
             .allowed = "`\"monolithic\"` only for the bileaflet valve"}},
    {.name = "omega",
     .field = number<&CouplingConfig::omega>(),
     .range = interval(0, 1, "(]"),
     .applies = only_relaxed,
     .doc = {.meaning = "Relaxation factor. Converges iff ω < 2/(1 − (dM/dθ̈)/I), the thesis's 2/(1 + αK).",
             .allowed = "`\"relaxed\"` only"}},
    {.name = "delta",
     .field = number<&CouplingConfig::delta>(),
     .unit = "rad/s²",
     .range = {.lo = 0, .lo_open = true, .note = "[rad/s²]"},
     .applies = only_derivative,
     .doc = {.meaning = "Perturbation of θ̈ for dM/dθ̈ (thesis: 0.1).", .allowed = "`\"derivative\"` only"}},
    {.name = "relative_drop",
     .field = number<&CouplingConfig::relative_drop>(),
     .range = interval(0, 1, "()"),
     .applies = only_subiterating,
     .doc = {.meaning = "Converged when \\|M − I θ̈\\| has dropped by this factor from the step's first solve "
                        "(thesis: 3 decades).",
             .allowed = "`\"relaxed\"`, `\"derivative\"`"}},
    {.name = "absolute_tolerance",
     .field = number<&CouplingConfig::absolute_tolerance>(),
     .unit = "N m/m",
     .range = {.lo = 0, .note = "[N m/m]"},
     .applies = only_subiterating,
     .doc = {.meaning = "... or when it is below this.", .allowed = "`\"relaxed\"`, `\"derivative\"`"}},
    {.name = "max_subiterations",
     .field = integer<&CouplingConfig::max_subiterations>(),
     .range = at_least(2),
     .applies = only_subiterating,
     .doc = {.meaning = "Fluid solves per step before the step counts as failed (and is retried with Δt/2).",
             .allowed = "`\"relaxed\"`, `\"derivative\"`"}},
};
constexpr Group<CouplingConfig> kCouplingGroups[] = {
    {"", kCouplingKeys},
    {R"md(
Stops are handled in the partitioned modes by keeping θ̈ within the accelerations whose angles
lie between the stops. A subiterate clamped to a stop whose residual pushes further into it is
converged, and the stop then carries the moment −(M − I θ̈).
)md",
     {}},
};

// ---------------------------------------------------------------- [indices]

constexpr Key<IndicesConfig> kIndicesKeys[] = {
    {.name = "depth",
     .field = number<&IndicesConfig::depth>(),
     .unit = "m",
     .range = kLength,
     .missing = "required key is missing (the 2D model's depth, m)",
     .doc = {.meaning = "The depth the 2D section stands for.", .allowed = kLengthReason}},
    {.name = "orifice_point",
     .field = point<&IndicesConfig::orifice_point>(),
     .unit = "m",
     .missing = "required key is missing (where the Doppler velocity is taken, [x, y] m)",
     .doc = {.meaning = "Where the Doppler velocity is taken.", .allowed = "in the fluid: in a cell of the mesh at t = 0"}},
    {.name = "geometric_orifice",
     .field = number<&IndicesConfig::geometric_orifice>(),
     .unit = "m",
     .range = kLength,
     .omit_default = true,
     .doc = {.meaning = "GOA per metre of depth (the open channel height), for the performance index EOA/GOA.",
             .allowed = kLengthReason,
             .fallback = "none"}},
    {.name = "period",
     .field = number<&IndicesConfig::period>(),
     .unit = "s",
     .range = kPositive,
     .doc = {.meaning = "The cycle; required when the inlet's time function has none.",
             .fallback = "the inlet's `period`"}},
};
constexpr Group<IndicesConfig> kIndicesGroups[] = {{"", kIndicesKeys}};

}  // namespace

constexpr Table<MeshMotionConfig> kMeshMotionTable = {.heading = "## [mesh_motion]", .prose = R"md(
Only with a [body]. The fluid mesh follows the leaflet by an elliptic extension of its rigid
motion, factorized once per mesh; when the mesh quality (smallest radius ratio) at the
predicted next angle would fall below `remesh_quality`, a new mesh is generated with Gmsh at
the current angle and the solution is transferred (`remeshes.csv` logs each one).
)md",
                                                      .groups = kMeshMotionGroups};

constexpr Table<CouplingConfig> kCouplingTable = {.heading = "## [coupling]", .prose = R"md(
Only with a [body]. How the body and the fluid are coupled within a step. `"monolithic"` is
ValveFSI's own: one Newton system for fluid, hinge angle and mesh motion. The others are the
thesis's partitioned schemes (ch. VII.2.5, VII.3.2), kept for comparison: the same fluid solver
is called with the body's motion given (θ, θ̇ from the body integrator for a trial θ̈ⁿ⁺¹) and
the moment balance M = I θ̈ is iterated outside it. Each fluid call is a full Newton solve
to the `[newton]` tolerances. Partitioned runs write `coupling.csv`: one row per fluid solve,
including those of steps that failed and were retried. The columns are step, time, dt,
converged, subiteration, θ̈, θ, M, residual M − I θ̈, dM/dθ̈ and the fluid's Newton
iterations. `summary.json` gets `fluid_solves`.
)md",
                                                  .groups = kCouplingGroups};

constexpr Table<IndicesConfig> kIndicesTable = {.heading = "## [indices]", .prose = R"md(
Only with a [body] leaflet (rigid or [beam]) on a valve_channel mesh, or the bileaflet valve. The clinical haemodynamic indices of REFERENCE.md §6
(`physics/haemodynamic_indices.hpp`) over the run's last full cycle, [t_end − period, t_end]
(the whole run when shorter). The inputs are:

- Q: the flow into the inlet;
- Δp: the pressure at `forces.pressure_points[0]` minus `[1]` (both are required);
- v: the axial velocity u_x at `orifice_point`;
- closure: the first step after the forward flow with a contact active ([beam]), or with the
  leaflet on its lower (closed) stop (rigid).

The indices are:

- Δp mean in forward flow and Δp max;
- the Doppler gradient 4v², max and forward mean;
- VTI and the stroke volume;
- EOA by continuity and by Gorlin, and the performance index (with `geometric_orifice`);
- the closing volume (the volume that flows back from the end of forward flow until
  closure), the leakage volume (the backflow after it) and the regurgitation in %. The end
  of forward flow is the instant of the largest volume passed (∫ Q dt from the cycle's
  start), so a flicker of Q about zero does not move it; closure is the first closed step
  after it.

They go into `summary.json` (`eoa_continuity_cm2`, `eoa_gorlin_cm2`, `dp_mean_forward_mmHg`,
`dp_max_mmHg`, `doppler_max_mmHg`, `doppler_mean_forward_mmHg`, `vti_cm`, `stroke_volume_ml`,
`closing_volume_ml`, `leakage_volume_ml`, `regurgitation_percent`, `performance_index`,
`end_forward_flow_s`, `closure_time_s`, `indices_depth_m`, `indices_window_s`) and into
`indices.md`, all of the run's last cycle; `indices_cycles.csv` has the same indices for every
full cycle [cT, (c + 1)T] of the run (the end of forward flow and the closure counted from
the cycle's start), for their cycle-to-cycle spread. A 2D model is
per metre of depth, and `depth` turns its flows into volumes and its lengths into areas.
)md",
                                                .groups = kIndicesGroups};

}  // namespace valvefsi::cases::detail
