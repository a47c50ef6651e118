// The keys of [case], [fluid], [time], [newton], [linear_solver], [forces] and [output], with their sections
// of cases/KEYS.md. Rules between keys: case_reader.cpp.
#include "apps/case/case_keys.hpp"
#include "apps/case/key_fields.hpp"

namespace valvefsi::cases::detail {
namespace {

// ---------------------------------------------------------------- [case]

constexpr Key<CaseConfig> kCaseKeys[] = {
    {.name = "name",
     .field = string<&CaseConfig::name>(),
     .check = [](const CaseConfig& c, const CaseConfig&) -> std::string {
       if (c.name.empty()) return "must not be empty";
       if (c.name.find_first_of("/\\") != std::string::npos)
         return "must not contain '/' or '\\' (it names output files), got " + quote(c.name);
       return "";
     },
     .doc = {.meaning = "Case name (names output files).",
             .allowed = "non-empty, no `/` or `\\`",
             .fallback = "file name without `.toml`"},
     .restart = RestartRule::Free},
};
constexpr Group<CaseConfig> kCaseGroups[] = {{"", kCaseKeys}};

// ---------------------------------------------------------------- [fluid]

constexpr Names<bool, 2> kStabilisations = {{{"none", false}, {"supg", true}}};

constexpr Key<FluidConfig> kFluidKeys[] = {
    {.name = "density",
     .field = number<&FluidConfig::density>(),
     .unit = "kg/m^3",
     .range = interval(0.1, 1e5, "[]"),
     .missing = "required key is missing",
     .doc = {.meaning = "rho.",
             .allowed = "from gases (air 1.2) past mercury (1.35e4); the benchmarks take 1, blood 1050"}},
    {.name = "viscosity",
     .field = number<&FluidConfig::viscosity>(),
     .unit = "Pa s",
     .range = interval(1e-7, 10, "[]"),
     .missing = "required key is missing",
     .doc = {.meaning = "Dynamic viscosity mu (kinematic nu = mu / rho).",
             .allowed = "from below any gas (hydrogen 9e-6) to honey (10); water 1e-3, blood 3.5e-3"}},
    {.name = "stabilisation",
     .field = either<&FluidConfig::supg, kStabilisations>(),
     .omit_default = true,
     .doc = {.meaning = "`\"supg\"` adds streamline-upwind/Petrov–Galerkin weighting of the strong momentum residual "
                        "(Δu included, so consistent; τ and the streamline velocity from the previous time level, "
                        "so the Jacobian stays exact) in transient runs, for jets the mesh does not resolve, such as "
                        "a closed valve's leak. Steady solves ignore it. See physics/navier_stokes.hpp."}},
};
constexpr Group<FluidConfig> kFluidGroups[] = {{"", kFluidKeys}};

// ---------------------------------------------------------------- [time]

// The adaptive steps' own keys.
std::string only_adaptive(const TimeConfig& t, const CaseConfig&) {
  return t.adaptive ? "" : "only with time.adaptive = true";
}

constexpr Key<TimeConfig> kTimeKeys[] = {
    {.name = "scheme",
     .field = choice<&TimeConfig::scheme, kTimeSchemes>(),
     .missing = "required key is missing",
     .doc = {.meaning = "Steady solve, or time stepping (start t = 0)."}},
    {.name = "dt",
     .field = number<&TimeConfig::dt>(),
     .unit = "s",
     .range = kPositive,
     .doc = {.meaning = "Time step (unused when steady)."},
     .restart = RestartRule::Forced},
    {.name = "end",
     .field = number<&TimeConfig::end>(),
     .unit = "s",
     .range = kPositive,
     .doc = {.meaning = "End time (unused when steady).", .allowed = ">= `dt`"},
     .restart = RestartRule::Free},
    {.name = "max_step_cuts",
     .field = integer<&TimeConfig::max_step_cuts>(),
     .range = at_least(0),
     .doc = {.meaning = "Halvings of dt after a failed step before the run gives up. After a cut, dt doubles back "
                        "once 8 steps succeed at its size (16, 32, ... up to 256 when the doubled step fails again; "
                        "`solver/step_control.hpp`)."},
     .restart = RestartRule::Forced},
    {.name = "max_steps",
     .field = integer<&TimeConfig::max_steps>(),
     .unit = "steps",
     .range = at_least(1),
     .doc = {.meaning = "A run whose `end / dt` exceeds this is refused when the case is read (`time.dt = 1e-300` "
                        "or `end = 1e300` would never end). The shipped cases take at most 3 000 steps, a "
                        "convergence study's finest dt 4 times as many; a million steps at a second each are 12 days.",
             .allowed = "`end / dt` <= max_steps (time stepping only)"},
     .restart = RestartRule::Free},
    {.name = "land_on_kinks",
     .field = boolean<&TimeConfig::land_on_kinks>(),
     .omit_default = true,
     .doc = {.meaning = "A step that would cross a kink of a boundary's time function (a jump of its time "
                        "derivative: the joints of the aortic pulse's arcs at t' = 0.40 and 1.31 s of each period, "
                        "the starts and ends of the systolic and mitral arcs) ends on it; BDF starts again from the "
                        "kink with a backward Euler step of 1e-5 s, the steps double from it (or follow "
                        "`event_grading`'s grid from its own first step) and return to the time grid. Where a kink falls inside a step differs "
                        "between the levels of a time-step study, and the wall layers' response to the jump of "
                        "the inflow's acceleration is not smooth: on the TU/e case the order of θ(t) over "
                        "[0.3, 0.6] s, across the kink at t' = 0.40 s, is 1.67 without this key and 2.29 with it "
                        "(validation/tue/study_graded.toml; validation/README.md, issue 19). The ramp and the sine are smooth enough and have "
                        "none.",
             .allowed = "velocity or pressure boundaries with a time function; a kink within 1e-3 Δt of a "
                        "step's start is taken at that start"}},
    {.name = "locate_impacts",
     .field = boolean<&TimeConfig::locate_impacts>(),
     .applies = [](const TimeConfig&, const CaseConfig& c) -> std::string {
       return c.body.present && !c.beam.present ? "" : "only for rigid bodies on stops";
     },
     .omit_default = true,
     .doc = {.meaning = "A step in which a rigid body arrives on a stop is taken again, shortened so that it ends "
                        "at the arrival (found to 1e-10 rad, in about three extra solves); a step in which a body "
                        "leaves a stop it pressed on is taken again with the body held there, shortened so that "
                        "it ends where the stop's reaction falls to zero (to 1e-8 of its value at the step's "
                        "start). The next step returns to the time grid: the events' times are then second order "
                        "in Δt instead of first (`solver/stop_event_locator.hpp`). After an impact, the flow next "
                        "to the body brought to rest is stopped in a step of 1e-5 s (the same at every Δt), and "
                        "the steps after it double up to Δt (`solver/step_control.hpp`; with `event_grading` "
                        "the steps of its graded grid instead). Not with a partitioned "
                        "coupling."}},
    {.name = "adaptive",
     .field = boolean<&TimeConfig::adaptive>(),
     .applies = [](const TimeConfig& t, const CaseConfig&) -> std::string {
       return t.scheme != TimeScheme::Steady ? "" : "only for time stepping";
     },
     .omit_default = true,
     .doc = {.meaning = "Error-controlled steps: after each step, its local error is estimated by comparing the "
                        "solution with the extrapolation of the last levels (Milne's device, "
                        "`solver/bdf_error_estimate.hpp`), on the velocity (the root mean square of its nodal values, relative to that of the velocity) and on each "
                        "body coordinate relative to its range between the stops (a beam's angles in rad); a step "
                        "whose error exceeds `tolerance` is taken again smaller, and the next step is sized to meet "
                        "it, Δt · clamp(0.9 (tol/err)^(1/3), 0.2, 2) within [`dt_min`, `dt_max`], kept unless that "
                        "grows it 1.5 times (`solver/step_control.hpp`). `dt` is the first step. history.csv gains the column "
                        "`error_estimate` (error over tolerance). With `locate_impacts`, the step after an impact "
                        "is its impulse step (1e-5 s) and the steps double from it until the estimate returns."},
     .restart = RestartRule::Forced},
    {.name = "tolerance",
     .field = number<&TimeConfig::tolerance>(),
     .range = interval(1e-8, 0.5, "[]"),
     .applies = only_adaptive,
     .omit_default = true,
     .doc = {.meaning = "Adaptive steps: the bound of a step's relative local error estimate."},
     .restart = RestartRule::Forced},
    {.name = "dt_min",
     .field = number<&TimeConfig::dt_min>(),
     .unit = "s",
     .range = {.lo = 0, .note = "[s] (0: dt / 1000)"},
     .applies = only_adaptive,
     .omit_default = true,
     .doc = {.meaning = "Adaptive steps: the smallest step the error control takes; a step at it is accepted above "
                        "the tolerance (`summary.json`: `error_floor_steps`). Newton's failures still halve below it.",
             .allowed = "<= `dt`",
             .fallback = "`dt` / 1000"},
     .restart = RestartRule::Forced},
    {.name = "dt_max",
     .field = number<&TimeConfig::dt_max>(),
     .unit = "s",
     .range = {.lo = 0, .note = "[s] (0: 10 dt)"},
     .applies = only_adaptive,
     .omit_default = true,
     .doc = {.meaning = "Adaptive steps: the largest step.", .allowed = ">= `dt`", .fallback = "10 `dt`"},
     .restart = RestartRule::Forced},
    {.name = "event_grading",
     .field = number<&TimeConfig::event_grading>(),
     .unit = "s",
     .range = {.lo = 0, .note = "[s] (0: the steps only double)"},
     .applies = [](const TimeConfig& t, const CaseConfig&) -> std::string {
       if (t.adaptive) return "only with fixed steps (with time.adaptive the error controller sizes them)";
       return t.locate_impacts || t.land_on_kinks ? "" : "only with time.locate_impacts or time.land_on_kinks";
     },
     .omit_default = true,
     .doc = {.meaning = "Greater than 0: after a located impact or a kink, the steps are those of the graded grid "
                        "s_k = k² Δt² / (4T), s the time since the event and T this key (each Δt √(s / T) + "
                        "Δt² / (4T); the impact's impulse step is the first, Δt² / (4T)), until they reach Δt. The "
                        "wall layers answer an impulsive stop or a jump of the inflow's acceleration like 1/√s or "
                        "√s (Stokes' first problem); steps that only double reach Δt a time Δt after the event, "
                        "where each level of a time-step study leaves an error of lower order, while every Δt "
                        "refines the graded grid alike. A first step of a fixed size (1e-5 s) with a floor of "
                        "Δt/25 under the steps kept the TU/e arrival on the open stop at an order of 1.5. About "
                        "T/Δt steps more per event (validation/README.md, issue 19: the TU/e case with T = 0.05 s).",
             .allowed = "with `locate_impacts` or `land_on_kinks`, fixed steps"}},
    {.name = "until_periodic",
     .field = number<&TimeConfig::until_periodic>(),
     .unit = "deg",
     .range = {.lo = 0, .note = "[deg] (0: run to `end`)"},
     .applies = [](const TimeConfig&, const CaseConfig& c) -> std::string {
       const bool rigid_valve = c.body.present && !c.beam.present &&
                                (c.mesh.source == MeshSource::ValveChannel || c.mesh.source == MeshSource::Geometry);
       bool pulse = false;
       for (const auto& b : c.boundaries) pulse |= b.name == "inlet" && b.time_function == TimeFunction::AorticPulse;
       return rigid_valve && pulse ? "" : "only for a rigid-leaflet valve_channel case with an aortic_pulse inlet";
     },
     .omit_default = true,
     .doc = {.meaning = "Greater than 0: the run ends at the first full inflow period (from the second on) whose "
                        "cycle difference max \\|θ(t) − θ(t − T)\\| falls below this; `end` caps the number of "
                        "periods (`summary.json`: `stopped_early` says why, `cycle_difference_deg` is the last period's).",
             .allowed = "a rigid-leaflet `valve_channel` case with an `aortic_pulse` inlet"}},
};
constexpr Group<TimeConfig> kTimeGroups[] = {{"", kTimeKeys}};

// ---------------------------------------------------------------- [newton]

// ---------------------------------------------------------------- [linear_solver]

constexpr Names<LinearSolverType, 2> kLinearSolvers = {{{"umfpack", LinearSolverType::Umfpack},
                                                         {"petsc", LinearSolverType::Petsc}}};

constexpr Key<LinearSolverConfig> kLinearSolverKeys[] = {
    {.name = "type",
     .field = choice<&LinearSolverConfig::type, kLinearSolvers>(),
     .check = [](const LinearSolverConfig& l, const CaseConfig&) -> std::string {
#ifndef VALVEFSI_HAVE_PETSC
       if (l.type == LinearSolverType::Petsc) return "this build has no PETSc (install libpetsc-real-dev, then cmake again)";
#endif
       (void)l;
       return "";
     },
     .omit_default = true,
     .doc = {.meaning = "UMFPACK's sparse LU (`fem/umfpack_lu`), or PETSc (`fem/petsc_solver`: any KSP/PC, "
                        "`petsc_options`). The solution is the same to the Newton tolerance.",
             .allowed = "petsc: a build that found PETSc"},
     .restart = RestartRule::Forced},
    {.name = "petsc_options",
     .field = string<&LinearSolverConfig::petsc_options>(),
     .applies = [](const LinearSolverConfig& l, const CaseConfig&) -> std::string {
       return l.type == LinearSolverType::Petsc ? "" : "only with type = \"petsc\"";
     },
     .omit_default = true,
     .doc = {.meaning = "PETSc's options, as PETSc users write them: `\"-ksp_type preonly -pc_type lu "
                        "-pc_factor_mat_solver_type mumps\"` (the default when empty: MUMPS), or a Krylov "
                        "method and preconditioner (`fem/petsc_solver.hpp` has a field-split example).",
             .fallback = "MUMPS"},
     .restart = RestartRule::Forced},
};
constexpr Group<LinearSolverConfig> kLinearSolverGroups[] = {{"", kLinearSolverKeys}};

constexpr Key<NewtonConfig> kNewtonKeys[] = {
    {.name = "rtol",
     .field = number<&NewtonConfig::rtol>(),
     .range = interval(0, 1e-3, "(]"),
     .doc = {.meaning = "Converged when `‖F‖ <= rtol ‖F_0‖` ...",
             .allowed = "a solve reduces the residual 1000 times at least (the cases: 1e-10); near 1 it would "
                        "accept the initial guess"},
     .restart = RestartRule::Forced},
    {.name = "atol",
     .field = number<&NewtonConfig::atol>(),
     .range = interval(0, 1e-6, "(]"),
     .doc = {.meaning = "... or when `‖F‖ <= atol` (atol in the residual's units).",
             .allowed = "a step's first residual was 2e-5 to 3e-2 in the cylinder and TU/e runs (newton.csv): an "
                        "atol near it accepts the step unsolved, with 0 iterations"},
     .restart = RestartRule::Forced},
    {.name = "max_iterations",
     .field = integer<&NewtonConfig::max_iterations>(),
     .range = at_least(1),
     .doc = {.meaning = "Iterations per solve. A solve still above its tolerance after them is converged if "
                        "`‖F‖` has come below its own round-off, ε ‖(\\|J\\| \\|x\\|)‖ (it grows as 1/Δt: the "
                        "1e-5 s steps after an impact), where iterating on cannot lower it; the progress says "
                        "so. Otherwise the step is cut (`time.max_step_cuts`)."},
     .restart = RestartRule::Forced},
    {.name = "reuse_factorization",
     .field = boolean<&NewtonConfig::reuse_factorization>(),
     .doc = {.meaning = "Keep the LU factorization of the Jacobian across Newton iterations and time steps (a "
                        "modified Newton method); a fresh Jacobian is assembled and factorized whenever an iteration "
                        "reduces the residual by less than `reuse_contraction`, and after every change of time "
                        "step. The convergence test is unchanged, so the converged solution is the same; only the "
                        "cost changes."},
     .restart = RestartRule::Forced},
    {.name = "reuse_contraction",
     .field = number<&NewtonConfig::reuse_contraction>(),
     .range = interval(0, 1, "()"),
     .doc = {.meaning = "With `reuse_factorization`: the residual ratio \\|F_k+1\\| / \\|F_k\\| above which the "
                        "factorization is refreshed."},
     .restart = RestartRule::Forced},
    {.name = "anderson_depth",
     .field = integer<&NewtonConfig::anderson_depth>(),
     .range = interval(0, 10, "[]"),
     .doc = {.meaning = "With `reuse_factorization`: Anderson acceleration of the iterations on a held "
                        "factorization, mixing the last `anderson_depth` steps (on a linear problem it is GMRES "
                        "preconditioned by the held LU); a step that would move a stop or contact the wrong way "
                        "is taken plain. `0` takes the plain modified-Newton step. The convergence test is "
                        "unchanged, so the converged solution is the same to the tolerance."},
     .restart = RestartRule::Forced},
    {.name = "refactorization_cost",
     .field = number<&NewtonConfig::refactorization_cost>(),
     .range = interval(0, 100, "[]"),
     .doc = {.meaning = "With `reuse_factorization`: the price of a fresh Jacobian and its factorization, in "
                        "iterations on the held one. An iteration that contracts by less than `reuse_contraction` "
                        "then keeps the factorization while the iterations its measured contraction still needs "
                        "to reach the tolerance are fewer. `0` refreshes at once. The converged solution is the "
                        "same to the tolerance.",
             .allowed = "a factorization of the TU/e Jacobian cost about as much as 8 iterations on it (43 ms "
                        "against 5 ms, 2026-12-18)"},
     .restart = RestartRule::Forced},
    {.name = "max_backtracks",
     .field = integer<&NewtonConfig::max_backtracks>(),
     .range = interval(0, 20, "[]"),
     .doc = {.meaning = "A step on a fresh Jacobian that does not reduce \\|F\\| is halved (contact reactions with "
                        "it) up to this many times, and the best point tried is kept. `0` takes full Newton steps. "
                        "The converged solution is the same. Helps where the full steps diverge with an exact "
                        "Jacobian, as in the bileaflet closed phases (`validation/README.md`: with SUPG, 11 step "
                        "cuts instead of 61 over the last 0.11 s of the expanding case's third cycle)."},
     .restart = RestartRule::Forced},
};
constexpr Group<NewtonConfig> kNewtonGroups[] = {{"", kNewtonKeys}};

// ---------------------------------------------------------------- [forces]

std::string only_2d(const ForcesConfig&, const CaseConfig& c) {
  return three_dimensional(c) ? "not in a 3D case (it takes reference_area and pressure_points_3d)" : "";
}
std::string only_3d(const ForcesConfig&, const CaseConfig& c) {
  return three_dimensional(c) ? "" : "only in a 3D case (mesh.source = \"channel_cylinder_3d\", or a file with "
                                     "mesh.dimension = 3)";
}

constexpr Key<ForcesConfig> kForcesKeys[] = {
    {.name = "boundary",
     .field = string<&ForcesConfig::boundary>(),
     .doc = {.meaning = "Boundary whose force is reported as c = 2 F / (rho U^2 L); `\"\"`: none.",
             .allowed = "`\"\"` or a declared `[boundary.NAME]`"}},
    {.name = "reference_velocity",
     .field = number<&ForcesConfig::reference_velocity>(),
     .unit = "m/s",
     .range = interval(0, 100, "(]"),
     .doc = {.meaning = "U in the coefficients (Schäfer–Turek: the mean inflow).",
             .allowed = "as the inflow velocities (boundary.NAME.peak_velocity)"}},
    {.name = "reference_length",
     .field = number<&ForcesConfig::reference_length>(),
     .unit = "m",
     .range = kLength,
     .applies = only_2d,
     .doc = {.meaning = "L in the coefficients (the cylinder diameter).", .allowed = kLengthReason}},
    {.name = "pressure_points",
     .field = points<&ForcesConfig::pressure_points>(),
     .unit = "m",
     .applies = only_2d,
     .doc = {.meaning = "Pressure probes; with two, dp = p(first) - p(second).",
             .allowed = "in the fluid: in a cell of the mesh at t = 0, its boundary included (channel_cylinder "
                        "mesh: in the channel, not inside the cylinder, checked on reading)"}},
    {.name = "reference_area",
     .field = number<&ForcesConfig::reference_area>(),
     .unit = "m^2",
     .range = kPositive,
     .applies = only_3d,
     .doc = {.meaning = "A in a 3D case's coefficients c = 2 F / (rho U^2 A) (Schäfer–Turek 3D: D H, the "
                        "cylinder's projected area).",
             .allowed = "3D cases only"}},
    {.name = "pressure_points_3d",
     .field = points3<&ForcesConfig::pressure_points_3d>(),
     .unit = "m",
     .applies = only_3d,
     .doc = {.meaning = "A 3D case's pressure probes; with two, dp = p(first) - p(second).",
             .allowed = "3D cases only; in a cell of the mesh"}},
};
constexpr Group<ForcesConfig> kForcesGroups[] = {{"", kForcesKeys}};

// ---------------------------------------------------------------- [output]

constexpr Key<OutputConfig> kOutputKeys[] = {
    {.name = "fields_every",
     .field = integer<&OutputConfig::fields_every>(),
     .unit = "steps",
     .range = at_least(0),
     .doc = {.meaning = "Write fields (VTU) every N steps; 0: first and last only."},
     .restart = RestartRule::Free},
    {.name = "progress_every",
     .field = integer<&OutputConfig::progress_every>(),
     .unit = "steps",
     .range = at_least(1),
     .doc = {.meaning = "Print a progress line every N steps."},
     .restart = RestartRule::Free},
    {.name = "checkpoint_every",
     .field = integer<&OutputConfig::checkpoint_every>(),
     .unit = "steps",
     .range = at_least(1),
     .doc = {.meaning = "Write the restart checkpoint (`checkpoint.bin`) every N steps; `valvefsi run --restart` "
                        "continues from it."},
     .restart = RestartRule::Free},
    {.name = "wss_profile_times",
     .field = numbers<&OutputConfig::wss_profile_times>(),
     .unit = "s",
     .omit_default = true,
     .doc = {.meaning = "Valve cases (rigid or [beam] leaflets): the wall shear stress along both leaflet faces at "
                        "the first step at or after each time, in `wss_profiles.csv` (step, time, face −1 "
                        "ventricular / 1 aortic, s from the hinge, wss).",
             .allowed = ">= 0, increasing",
             .type = "[t, ...]"}},
    {.name = "figures",
     .field = boolean<&OutputConfig::figures>(),
     .omit_default = true,
     .doc = {.meaning = "At the end of the run, the standard figures of its kind in `OUT/figures/` with an index "
                        "(`README.md`): what `valvefsi report OUT` writes at any time (valves: angles with the "
                        "stops, Δp and Q, contact force, wall shear stress, cycles overlaid; cylinders: c_D, c_L)."},
     .restart = RestartRule::Free},
};
constexpr Group<OutputConfig> kOutputGroups[] = {{"", kOutputKeys}};

}  // namespace

constexpr Table<CaseConfig> kCaseTable = {.heading = "## [case]", .prose = "", .groups = kCaseGroups};
constexpr Table<FluidConfig> kFluidTable = {.heading = "## [fluid] (req)", .prose = "", .groups = kFluidGroups};
constexpr Table<TimeConfig> kTimeTable = {.heading = "## [time] (req)", .prose = "", .groups = kTimeGroups};
constexpr Table<NewtonConfig> kNewtonTable = {.heading = "## [newton]", .prose = "", .groups = kNewtonGroups};
constexpr Table<LinearSolverConfig> kLinearSolverTable = {.heading = "## [linear_solver]", .prose = "",
                                                          .groups = kLinearSolverGroups};
constexpr Table<ForcesConfig> kForcesTable = {.heading = "## [forces]", .prose = "", .groups = kForcesGroups};
constexpr Table<OutputConfig> kOutputTable = {.heading = "## [output]", .prose = "", .groups = kOutputGroups};

}  // namespace valvefsi::cases::detail
