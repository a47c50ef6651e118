#pragma once
// A case, as read from its TOML file: typed, validated, SI units. The defaults below are the
// keys' defaults: each key is declared once, with the member it fills, in apps/case/*_keys.cpp,
// and cases/KEYS.md is generated from those declarations.

#include "mesh/bileaflet_channel.hpp"
#include "mesh/block_channel.hpp"
#include "mesh/channel_cylinder.hpp"
#include "mesh/conduit_with_bodies.hpp"
#include "mesh/galerkin_transfer.hpp"
#include "mesh/mesh_motion.hpp"
#include "mesh/valve_channel.hpp"

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace valvefsi::cases {

// Bad input: names the file, the key (dotted path, e.g. "fluid.viscosity") and the reason.
// main() prints what() once, as one line, and exits non-zero.
class CaseError : public std::runtime_error {
 public:
  CaseError(const std::string& file, const std::string& key, const std::string& reason)
      : std::runtime_error(file + ": " + (key.empty() ? "" : "key '" + key + "': ") + reason),
        file_(file), key_(key) {}
  // A TOML syntax error: "FILE:LINE:COLUMN: reason".
  CaseError(const std::string& file, long line, long column, const std::string& reason)
      : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) +
                           ": " + reason),
        file_(file) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_, key_;
};

enum class MeshSource { ChannelCylinder, File, ValveChannel, BlockChannel, BileafletChannel, Geometry, ChannelCylinder3d };

// Physical groups (boundary names) of the generated channel_cylinder mesh: a case on that mesh
// must give a [boundary.NAME] for each, and no other.
inline constexpr std::array<std::string_view, 4> kChannelCylinderBoundaries = {
    "inlet", "outlet", "walls", "cylinder"};

// [mesh.channel_cylinder]: the Schäfer–Turek channel with a circular cylinder; the keys
// are the fields of the mesh generator's own parameter struct.
using ChannelCylinderParams = mesh::ChannelCylinderGeometry;

// [mesh.channel_cylinder_3d]: the Schäfer–Turek 3D channel [0, length] x [0, height]² minus
// a cylinder along z through `center` (mesh/tet_mesh_gmsh.hpp); groups as in 2D.
struct ChannelCylinder3dParams {
  double length = 2.5, height = 0.41;         // m
  std::array<double, 2> center = {0.5, 0.2};  // the cylinder's axis through (x, y) [m]
  double radius = 0.05;                       // m
  double h_far = 0.04, h_cylinder = 0.01;     // element sizes [m]
  double refine_distance = 0.2;               // h grows from h_cylinder to h_far over this [m]
  bool operator==(const ChannelCylinder3dParams&) const = default;
};

// [mesh.valve_channel]: the 2D aortic-valve channel with a hinged leaflet (REFERENCE.md §3).
// The channel keys are read from the table; the leaflet's length, thickness, hinge point and
// initial angle are not keys: they come from the [body] URDF (filled in by the reader).
using ValveChannelParams = mesh::ValveChannelGeometry;

// Physical groups of the generated valve_channel mesh that take a [boundary.NAME] table
// (the fourth, "leaflet", is the body's surface: its velocity is the body's).
inline constexpr std::array<std::string_view, 3> kValveChannelBoundaries = {"inlet", "outlet", "wall"};

// [mesh.block_channel]: the finite-element version of the thesis's 1D gap test (ch. VII.2):
// a block sliding along a channel. The channel keys are read from the table; the block's
// size (its URDF collision box), centre (joint origin) and so the gap come from [body].
using BlockChannelParams = mesh::BlockChannelGeometry;

// [mesh.bileaflet_channel]: the planar bileaflet valve (ATS Open Pivot 22 mm, REFERENCE.md §5)
// in a straight or expanding conduit. The conduit and housing keys are read from the table;
// the leaflets' chord, thickness, pivot offset, pivots and initial angles come from the two
// [body] joints. Surfaces "leaflet_upper" and "leaflet_lower" are the bodies'.
using BileafletChannelParams = mesh::BileafletChannelGeometry;

// [mesh.geometry]: the fluid region from geometry files, a conduit (.geo) minus the [body]'s
// shapes (its URDF <collision><mesh>) at their poses. The conduit file and the sizes are keys;
// the bodies are filled in from [body] by the reader.
using GeometryParams = mesh::ConduitWithBodies;

struct MeshConfig {
  MeshSource source = MeshSource::ChannelCylinder;
  std::filesystem::path file;  // MeshSource::File: absolute, normalised; the TOML value is
                               // relative to the case file's folder (or absolute)
  ChannelCylinderParams channel_cylinder;
  ValveChannelParams valve_channel;
  BlockChannelParams block_channel;
  BileafletChannelParams bileaflet_channel;
  GeometryParams geometry;
  ChannelCylinder3dParams channel_cylinder_3d;
  int dimension = 2;           // of a mesh file: 2 (triangles) or 3 (tetrahedra)
  int order = 2;               // geometric order of the elements (2 = curved)
  double size_scale = 1.0;     // multiplies every element size of a generated mesh
  int max_cells = 300000;      // refused above this (a generated mesh's estimate, a file's count)
  bool operator==(const MeshConfig&) const = default;
};

struct FluidConfig {
  double density = 1.0;      // kg/m^3
  double viscosity = 1e-3;   // dynamic viscosity [Pa s]
  bool supg = false;         // stabilisation = "supg" (physics/navier_stokes.hpp)
  bool operator==(const FluidConfig&) const = default;
};

enum class BoundaryType { NoSlip, Velocity, DoNothing, Pressure };
enum class Profile { Uniform, Parabolic };           // spatial shape of a velocity inlet
enum class TimeFunction { Constant, Sine, Ramp, AorticPulse, SystolicPulse, MitralPulse };  // temporal modulation of a velocity inlet

// [boundary.NAME.closed_phase] of a periodic velocity inlet: from `start` (s into each period)
// to the period's end the inlet is a pressure boundary instead, at p(t) = −back_pressure × r(t)
// relative to the outlet, r rising from 0 to 1 over `ramp` after start and falling back to 0
// over `ramp` before the period's end (raised cosines). The velocity waveform gives the
// valve's forward flow; a back pressure closes it and its leakage is a result.
struct ClosedPhaseConfig {
  bool present = false;
  double start = 0.0;          // s into each period
  double back_pressure = 0.0;  // Pa: the outlet's pressure above the inlet's
  double ramp = 0.02;          // s
  bool operator==(const ClosedPhaseConfig&) const = default;
};

// [boundary.NAME]: NAME is a physical group of the mesh.
struct BoundaryConfig {
  std::string name;
  BoundaryType type = BoundaryType::NoSlip;
  // Velocity inlets only. The velocity is peak_velocity * shape(x) * f(t) along direction.
  Profile profile = Profile::Parabolic;
  double peak_velocity = 0.0;                      // m/s
  std::array<double, 2> direction = {1.0, 0.0};    // unit vector (normalised on reading)
  // Parabolic profile: zero at the two ends of the segment [profile_from, profile_to],
  // peak at its middle (the shape is evaluated by projecting x onto the segment).
  std::array<double, 2> profile_from = {0.0, 0.0}; // m
  std::array<double, 2> profile_to = {0.0, 0.41};  // m
  // Pressure boundaries only: the traction −p(t) n with p(t) = pressure × f(t), f the time
  // function (constant, sine, ramp or systolic_pulse) [Pa].
  double pressure = 0.0;
  TimeFunction time_function = TimeFunction::Constant;
  // Constant: f = 1. Sine: f = sin(pi t / time_scale) (Schäfer–Turek 2D-3: time_scale = 8).
  // Ramp: f = (1 - cos(pi t / time_scale)) / 2 for t < time_scale, then 1.
  double time_scale = 1.0;                         // s
  // AorticPulse (eq. VIII.12 of the thesis, REFERENCE.md §3): the velocity itself [m/s],
  // u(t) = mean + amplitude sin(2π τ/0.74) for τ < 0.37, else mean + amplitude/2
  // sin(2π (τ + 0.26)/1.26), with τ = ((start_time + t) mod period) / period; peak_velocity
  // is then not used (velocity = shape(x) u(t) direction).
  double pulse_mean = 0.0;                         // m/s
  double pulse_amplitude = 0.0;                    // m/s
  double period = 1.0;                             // s
  double start_time = 0.0;                         // s: the pulse's phase at the run's t = 0
  // SystolicPulse (a documented analytic physiological aortic inflow, for ch. XI): with
  // τ = t mod period, f = sin(π τ / systole) during systole, then a short backflow
  // f = −backflow_fraction sin(π (τ − systole) / backflow_duration), then 0 (diastole).
  double systole_duration = 0.3;                   // s
  double backflow_duration = 0.05;                 // s
  double backflow_fraction = 0.1;                  // of peak_velocity
  // MitralPulse (a documented analytic mitral inflow): with τ = t mod period, the E wave
  // f = sin(π τ / e_duration) for τ < e_duration, the A wave f = a_fraction sin(π (τ − a_start)
  // / a_duration) for a_start ≤ τ < a_start + a_duration, 0 in between (diastasis) and after
  // (the valve closed through systole), but for an optional closing backflow after the A wave
  // (backflow_duration, backflow_fraction as for SystolicPulse; read_case makes them 0 unless
  // given).
  double e_duration = 0.2;                         // s
  double a_start = 0.45;                           // s
  double a_duration = 0.15;                        // s
  double a_fraction = 0.6;                         // A-wave peak over E-wave peak
  // DoNothing only: β of the directional do-nothing condition (physics/backflow_stabilisation),
  // 0 = the plain zero-traction outlet.
  double backflow_stabilisation = 0.0;
  ClosedPhaseConfig closed_phase;                  // velocity inlets with a periodic waveform
  bool operator==(const BoundaryConfig&) const = default;
};

enum class TimeScheme { Steady, BackwardEuler, BDF2 };

struct TimeConfig {
  TimeScheme scheme = TimeScheme::Steady;
  double dt = 0.01;          // s
  double end = 1.0;          // s (start is 0)
  int max_step_cuts = 6;     // halvings of dt before the run gives up
  int max_steps = 1000000;   // refused when end / dt exceeds it
  double until_periodic = 0;  // deg > 0: end at the first period whose cycle difference is below it
  bool locate_impacts = false;  // end a step on a body's arrival on or departure from a stop (solver/stop_event_locator.hpp)
  bool land_on_kinks = false;   // end a step on each kink of the boundary time functions, BDF restarted there
  double event_grading = 0;     // s > 0: the steps after an impact or a kink below dt sqrt(s / event_grading)
  // Error-controlled steps (solver/step_control.hpp): dt is then the first step.
  bool adaptive = false;
  double tolerance = 1e-3;   // of the local error estimate, relative
  double dt_min = 0;         // s; 0: dt / 1000
  double dt_max = 0;         // s; 0: 10 dt
  bool operator==(const TimeConfig&) const = default;
};

// [linear_solver]: what factorizes Newton's Jacobians (fem/sparse_solver.hpp).
enum class LinearSolverType { Umfpack, Petsc };
struct LinearSolverConfig {
  LinearSolverType type = LinearSolverType::Umfpack;
  std::string petsc_options;  // PETSc's own option syntax; "" with petsc: MUMPS
  bool operator==(const LinearSolverConfig&) const = default;
};

struct NewtonConfig {
  double rtol = 1e-10;       // ||F|| <= rtol ||F_0||  or
  double atol = 1e-10;       // ||F|| <= atol
  int max_iterations = 25;
  // Keep the LU factorization across iterations and time steps while each iteration still
  // shrinks the residual by `reuse_contraction`; refactorize with a fresh Jacobian when
  // it does not. The converged solution is the same (the test is on the residual).
  bool reuse_factorization = false;
  double reuse_contraction = 0.2;
  // Anderson acceleration of the iterations on a held factorization (fem/newton.hpp); 0 = off.
  int anderson_depth = 0;
  // The price of a refactorization in held-factorization iterations (fem/newton.hpp); 0 = off.
  double refactorization_cost = 0;
  // Halvings of a fresh-Jacobian step that does not reduce ||F|| (fem/newton.hpp); 0 = none.
  int max_backtracks = 0;
  bool operator==(const NewtonConfig&) const = default;
};

// [forces]: coefficients c = 2 F / (rho U^2 L) on one boundary, and a pressure difference.
struct ForcesConfig {
  std::string boundary;                     // a declared boundary; empty = no force output
  double reference_velocity = 1.0;          // m/s
  double reference_length = 1.0;            // m
  std::vector<std::array<double, 2>> pressure_points;  // probes; with two, dp = p0 - p1
  double reference_area = 1.0;              // m²: a 3D case's coefficients 2F/(ρU²A)
  std::vector<std::array<double, 3>> pressure_points_3d;  // a 3D case's probes
  bool operator==(const ForcesConfig&) const = default;
};

struct OutputConfig {
  int fields_every = 0;      // write VTU every N steps (0: first and last only)
  int progress_every = 1;    // progress line every N steps
  int checkpoint_every = 50; // restart checkpoint every N steps
  std::vector<double> wss_profile_times;  // [beam] cases: wall shear stress along the faces at these times [s]
  bool figures = false;      // OUT/figures/ at the end of the run (scripts/report.py)
  bool operator==(const OutputConfig&) const = default;
};

// [body]: one rigid body on a joint read from a URDF file (a hinged leaflet).
struct BodyConfig {
  bool present = false;
  std::filesystem::path urdf;   // absolute, normalised (the TOML value is relative to the case file)
  std::string joint;            // URDF joint name
  std::vector<std::string> joints;  // bileaflet_channel: the upper and the lower leaflet's joints;
                                    // geometry: the bodies that close on contact
  std::string surface = "leaflet";  // mesh boundary group of the body
  // Length of the leaflet as meshed [m], when a case reads the geometry differently from the
  // URDF's collision box (the 22 mm / 22° / 20 mm inconsistency); 0: the box length.
  double geometric_length = 0;
  // Time integration of the body: with the fluid (time.scheme, BDF1/BDF2 for both), or the
  // thesis's (α, β, γ) family of eq. VII.11 with a backward-Euler fluid (ch. VII).
  enum class Integrator { TimeScheme, Family };
  Integrator integrator = Integrator::TimeScheme;
  double alpha = 1, beta = 1, gamma = 0;  // Family only (presets fill them)
  bool operator==(const BodyConfig&) const = default;
};

// [mesh_motion]: the elliptic extension of the body's motion into the fluid mesh, and when
// to remesh.
struct MeshMotionConfig {
  mesh::MotionModel model = mesh::MotionModel::kElasticity;
  double stiffening = 1.0;      // chi: stiffness ~ (|K|min/|K|)^chi
  double poisson_ratio = 0.3;   // elasticity only
  double remesh_quality = 0.3;  // remesh when the min radius ratio at the next angle falls below
  mesh::TransferMethod transfer = mesh::TransferMethod::Interpolation;  // the velocity onto a new mesh
  double remesh_angle_step = 0;  // [rad] > 0: new meshes only at the initial angles + multiples of it
  double remesh_time_step = 0;   // [s] > 0: lattice remeshes only at multiples of it (a multiple of dt)
  double remesh_grading = 0;     // [s] > 0: after a remesh, steps from 1e-5 s below dt sqrt(s / remesh_grading)
  bool operator==(const MeshMotionConfig&) const = default;
};

// [coupling]: how the body and the fluid are coupled in each step. Monolithic is ValveFSI's
// own (one Newton system); the others are the thesis's partitioned modes (ch. VII.2.5,
// physics/partitioned_coupling.hpp), kept to compare with.
struct CouplingConfig {
  enum class Mode { Monolithic, Explicit, Relaxed, Derivative };
  Mode mode = Mode::Monolithic;
  double omega = 0.025;          // relaxed: relaxation factor (thesis Table VII.4)
  double delta = 0.1;            // derivative: θ̈ perturbation [rad/s²] (thesis eq. VII.40)
  double relative_drop = 1e-3;   // subiterations converged at |M − Iθ̈| ≤ this × the first
  double absolute_tolerance = 0; // ... or at |M − Iθ̈| ≤ this [N m/m]
  int max_subiterations = 30;    // fluid solves per step
  bool operator==(const CouplingConfig&) const = default;
};

// [beam]: the leaflet is flexible, the thesis's ch. XI segment chain
// (physics/beam_segment_leaflet.hpp). The [body] URDF still gives the hinge, the initial
// angle, the length and thickness (its collision box) and the mass per metre of depth (its
// inertial mass, spread uniformly: μ = mass / box length). The stress-free shape is straight
// at rest_angle (default: the initial angle). Solved monolithically with the fluid's time scheme.
struct BeamConfig {
  bool present = false;
  int segments = 10;              // N
  double bending_stiffness = 0;   // EI [N m² per metre of depth]
  double hinge_stiffness = 0;     // k_s,hinge [N m/rad per metre]
  std::optional<double> rest_angle;  // direction of the stress-free straight chain [rad]
  bool operator==(const BeamConfig&) const = default;
};

// [contact]: the leaflet's contact with the walls (physics/contact_set.hpp), as inequality
// constraints of every Newton step. [beam] leaflets only.
struct ContactConfig {
  bool present = false;
  double min_gap = 0;              // g_min, the fluid gap kept open [m]
  double search_distance = 2e-3;   // candidate pairs within this distance at a step's start [m]
  double restitution = 0;          // coefficient of restitution e in [0, 1] (0: inelastic)
  std::vector<std::string> walls = {"wall"};  // the no-slip boundary groups the bodies touch
  bool operator==(const ContactConfig&) const = default;
};

// [indices]: the clinical haemodynamic indices of a valve case over its last cycle
// (physics/haemodynamic_indices.hpp): Δp between forces.pressure_points[0] and [1], the flow
// through the inlet, the velocity at orifice_point. A 2D model is per metre of depth: `depth`
// turns flows into volumes and lengths into areas.
struct IndicesConfig {
  bool present = false;
  double depth = 0;                              // [m]
  std::array<double, 2> orifice_point = {0, 0};  // where the Doppler velocity is taken [m]
  double geometric_orifice = 0;                  // GOA per metre of depth [m]; 0: no performance index
  double period = 0;                             // the cycle [s]; 0: the inlet's period
  bool operator==(const IndicesConfig&) const = default;
};

struct CaseConfig {
  std::filesystem::path file;        // the case file as given
  std::string name;                  // [case] name; default: the file's stem
  MeshConfig mesh;
  FluidConfig fluid;
  std::vector<BoundaryConfig> boundaries;  // sorted by name
  TimeConfig time;
  NewtonConfig newton;
  LinearSolverConfig linear_solver;
  ForcesConfig forces;
  OutputConfig output;
  BodyConfig body;
  MeshMotionConfig mesh_motion;
  CouplingConfig coupling;
  BeamConfig beam;
  ContactConfig contact;
  IndicesConfig indices;
  bool operator==(const CaseConfig&) const = default;
};

// Rigid bodies that close on contact (solver/rigid_bodies_problem.hpp with [contact]): the
// bileaflet generator's two leaflets, or a geometry mesh's [body] joints = [...].
inline bool contact_bodies(const CaseConfig& c) {
  return c.mesh.source == MeshSource::BileafletChannel || (c.mesh.source == MeshSource::Geometry && !c.body.joints.empty());
}

// A flow on tetrahedra (solver/flow_problem_3d.hpp): the 3D channel, or a mesh file of them.
inline bool three_dimensional(const CaseConfig& c) {
  return c.mesh.source == MeshSource::ChannelCylinder3d || (c.mesh.source == MeshSource::File && c.mesh.dimension == 3);
}

// Reads and validates a case file. `overrides` are "dotted.key=value" strings from --set;
// each replaces (or adds) that key before validation, with the value parsed as TOML.
// Throws CaseError for every problem: syntax, unknown key, wrong type, out-of-range value,
// missing required key, missing mesh file.
CaseConfig read_case(const std::filesystem::path& file,
                     const std::vector<std::string>& overrides = {});

// The resolved case (defaults filled, overrides applied) as TOML text, for the output folder.
std::string to_toml(const CaseConfig& config);

// How a restart may change a key from the case its checkpoint was written with: not at all
// (it changes the equations or the discretisation), only with --force (numerical settings a
// user may retune to get a run going: the step, Newton's tolerances), or freely (the end time
// and the output cadence).
enum class RestartRule { Fixed, Forced, Free };
// One key of the resolved case: "table.key" (a boundary's as "boundary.NAME.key"), its value
// as TOML, and its restart rule.
struct CaseSetting {
  std::string key, value;
  RestartRule rule = RestartRule::Fixed;
};
// Every key to_toml writes, in its order.
std::vector<CaseSetting> case_settings(const CaseConfig& config);

}  // namespace valvefsi::cases
