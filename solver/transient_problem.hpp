#pragma once
// What the one time stepper (solver::TimeStepper) needs of a kind of run, in the spirit of
// MFEM's TimeDependentOperator and ODESolver::Step: the problem owns its unknowns, its
// discretisation on the current mesh and its physical state between steps; the stepper owns
// time, the step size, the solution levels x^n and x^{n-1}, the Newton solver and its
// initial guess, checkpoints and output. One step, as the stepper drives it:
//
//   needs_remesh(ts, levels)? -> remesh(levels)          (a new mesh, the levels carried over)
//   repeat: start_step(ts, levels); x = guess; constrain(x); solve(newton, x); check(x)
//           until accepted (a cut halves Δt, a redo retries the same Δt)
//   accept(x); observe(x)                                   (a row of named values)
//
// Which parts a problem overrides says what it is: a fixed-mesh flow has no remesh and no
// constraints; a rigid-body problem has stops and contact, a partitioned solve() and remeshes.

#include "fem/csc_matrix.hpp"
#include "fem/newton.hpp"
#include "physics/taylor_hood_space.hpp"
#include "physics/taylor_hood_space_3d.hpp"
#include "physics/navier_stokes.hpp"
#include "solver/checkpoint.hpp"
#include "solver/time_state.hpp"

#include <Eigen/Core>

#include <string>
#include <variant>
#include <vector>

namespace valvefsi::solver {

// The flow's space a problem solves on: triangles or tetrahedra. Output (fields, counters) and
// the default error norm read the mesh and the velocity unknowns through it.
using FlowSpace = std::variant<const physics::TaylorHoodSpace*, const physics::TaylorHoodSpace3*>;
int cells(const FlowSpace& space);
// The velocity unknowns: node-major, `count` from `first` (both spaces number them so).
struct VelocityBlock {
  int first = 0, count = 0;
};
VelocityBlock velocity_block(const FlowSpace& space);

// The two solution levels BDF2 needs, owned by the stepper, and with adaptive steps the one
// before them, for the local error estimate's predictor (solver/bdf_error_estimate.hpp).
struct SolutionLevels {
  Eigen::VectorXd now, before;  // x^n, x^{n-1}
  Eigen::VectorXd older;        // x^{n-2}; empty unless the steps are adaptive
};

// The flow's time levels of the step ts (none when steady): BDF coefficients, t^{n+1}, x^n, x^{n-1}.
physics::TimeLevels time_levels(const TimeState& ts, const SolutionLevels& levels);

// What check() decides about a converged (or failed) attempt.
enum class Verdict {
  Accept,  // take the step
  Cut,     // fail it: the stepper halves Δt and tries again
  Redo,    // try the same Δt again (the problem changed its state: a seated leaflet let go)
  Shorten, // an event (an impact) lies inside the step: try again with the step `dt`
};
struct StepCheck {
  Verdict verdict = Verdict::Accept;
  std::string reason;  // of a cut
  double dt = 0;       // Shorten: the step to try
};

// A remesh, for remeshes.csv: the mesh quality at the configuration that asked for it, and
// after; the node counts; and the problem's remesh_columns() values (the angle, say).
struct RemeshReport {
  double quality_before = 0, quality_after = 0;
  int nodes_before = 0, nodes_after = 0;
  std::vector<double> coordinates;
};

// A column of the problem's per-step observation: written to history.csv, or only kept for
// the run's summary (a flag the summary needs but a history reader does not).
struct Column {
  std::string name;
  bool written = true;
};

// Further per-step tables of a problem (shape.csv, wss_profiles.csv, coupling.csv): a file
// and its columns, the first of which is the step (a restart truncates by it).
struct TableSpec {
  std::string file;
  std::vector<std::string> columns;
};
struct TableRow {
  int table = 0;  // index into tables()
  std::vector<double> values;
};

// A scalar of the run for summary.json (counted by the problem: remeshes' quality, impacts).
struct NamedValue {
  std::string name;
  double value = 0;
  bool integer = false;
};

class TransientProblem {
 public:
  virtual ~TransientProblem() = default;

  // ---- unknowns
  // The state at t = 0 (both levels), with the problem's state set to it.
  virtual Eigen::VectorXd initial_state() = 0;
  // The system matrix; its pattern lasts until the next remesh.
  virtual fem::CscMatrix& matrix() = 0;
  // The flow's space on the current mesh, its nodes at the last accepted configuration.
  virtual FlowSpace flow_space() const = 0;

  // ---- one step
  // Prepares the step ts from the levels: boundary values at t^{n+1}, the bodies' time
  // integrators, contact candidates. Returns true when the operator changed in a way a held
  // factorization does not see (an inlet turning into a pressure boundary).
  virtual bool start_step(const TimeState& ts, const SolutionLevels& levels) = 0;
  // Sets the prescribed values (Dirichlet rows) on the stepper's initial guess.
  virtual void constrain(Eigen::VectorXd& x) const = 0;
  // F(x) and, when J != nullptr, its Jacobian. A problem whose mesh follows its unknowns
  // moves the mesh to x's configuration first: assembling updates its state.
  virtual void assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) = 0;
  // The step's inequality constraints (stops, contact), or nullptr.
  virtual fem::InequalityConstraints* constraints() { return nullptr; }
  // The step's solve; one Newton solve of assemble() with constraints() unless overridden
  // (the partitioned coupling modes iterate several fluid solves). x: in, the initial guess.
  virtual fem::NewtonReport solve(fem::NewtonSolver& newton, Eigen::VectorXd& x);
  // Judges the attempt (the report says whether Newton converged): a folded cell, a contact
  // point that moved beyond the search distance, a seated leaflet pulled by its wall.
  virtual StepCheck check(const Eigen::VectorXd& x, const fem::NewtonReport& report);
  // Takes the step: the problem's state moves to x (which it may adjust: a partitioned explicit
  // step's angle follows its accepted acceleration). Returns true when the time history must
  // restart (an impact on a stop): the next step is then backward Euler for every unknown.
  virtual bool accept(Eigen::VectorXd& x) = 0;

  // The size of the local error estimate e of a step ending at x, relative: the adaptive
  // steps' tolerance bounds it. Unless overridden, the velocity's, |e_u| / |u| over its nodal
  // values (the pressure, an algebraic unknown, has no error of its own to control; the max
  // norm asked for steps far below 1e-5 s in the boundary layer growing from an impulsive
  // stop, where Newton meets its round-off floor, with no effect on the leaflet resting on
  // its stop). `transferred`: the
  // levels e was computed from were carried over from another mesh, and the fields' part of e
  // is the transfer's error, which no smaller step reduces (it grows like it over Δt): only
  // unknowns a remesh copies count then (a body's coordinates), and -1 says there are none.
  virtual double relative_error(const Eigen::VectorXd& e, const Eigen::VectorXd& x, bool transferred) const;

  // ---- remeshing
  virtual bool can_remesh() const { return false; }
  // Whether the step ts, taken on this mesh, would leave it too poor.
  virtual bool needs_remesh(const TimeState& ts, const SolutionLevels& levels) { return false; }
  // Replaces the mesh at the current configuration and carries the levels over to it (all
  // three, when `older` is not empty).
  virtual RemeshReport remesh(SolutionLevels& levels);
  virtual std::vector<std::string> remesh_columns() const { return {}; }

  // ---- restart: the problem's own sections (and the mesh in use), and reading them back.
  virtual void save(CheckpointWriter& w) const {}
  virtual void load(const CheckpointReader& r) {}

  // ---- output
  virtual std::vector<Column> columns() const = 0;
  // One value per column at the accepted x (the mesh is left at x's configuration).
  virtual std::vector<double> observe(const Eigen::VectorXd& x) = 0;
  virtual std::vector<TableSpec> tables() const { return {}; }
  // The table rows produced since the last call.
  virtual std::vector<TableRow> take_table_rows() { return {}; }
  // A few words for the progress line ("theta 45.23 deg (on stop)").
  virtual std::string progress_note(const std::vector<double>& observed) const { return ""; }
  virtual std::vector<NamedValue> counters() const { return {}; }
};

}  // namespace valvefsi::solver
