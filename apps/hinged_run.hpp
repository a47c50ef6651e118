#pragma once
// Time loop of a flow with one rigid body on a revolute hinge (a valve leaflet), solved
// monolithically per step: ALE Navier–Stokes + hinge angle + mesh motion in one Newton
// iteration, the opening stops as inequality constraints inside it (impacts inelastic: the
// body's velocity history is dropped on arrival), remeshing when the mesh quality at the
// next angle would fall below a threshold, step halving on failure. Or, for comparison, by
// the thesis's partitioned coupling modes (HingedRunParameters::coupling).
//
// With an output folder it writes as it goes: history.csv (one row per step), remeshes.csv
// (one row per remesh: time, angle, quality before/after, nodes before/after), newton.csv
// (the residual norm of every Newton iteration of every accepted step) and, every
// `checkpoint_every` steps, checkpoint.bin, from which `restart` continues exactly (the
// mesh in use is regenerated from the angle it was made at; its node fingerprint is checked).

#include "fem/newton.hpp"
#include "fem/partitioned_coupling.hpp"
#include "physics/hinged_discretisation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace valvefsi::app {

// What an observer sees after an accepted step (or, with step = 0, of the initial state).
struct HingedStep {
  int step = 0;
  double time = 0, dt = 0;
  const Eigen::VectorXd& x;
  physics::HingedDiscretisation& disc;  // its mesh is at the step's angle
  const fem::NewtonReport& newton;
  physics::BodyState body;
  double fluid_moment = 0, stop_moment = 0, pressure_difference = 0;
  bool on_stop = false, remeshed = false, last = false;
};

struct HingedRunParameters {
  physics::HingedSetup setup;                 // geometry, fluid, motion, hinge, walls
  std::string inlet_group = "inlet";
  std::function<double(double t)> inflow;     // plug inflow velocity along +x [m/s] at time t
  fem::BdfOrder scheme = fem::BdfOrder::Two;  // fluid and body alike, unless body_family is set
  // The body by the thesis's (α, β, γ) family instead (the fluid then uses `scheme`, BDF1 in
  // the thesis's setting).
  std::optional<physics::NewmarkFamily> body_family;
  // Monolithic (one Newton system per step), or one of the thesis's partitioned modes: the
  // same fluid solver called with the body's motion given, the moment balance M = I θ̈
  // iterated outside it (fem/partitioned_coupling.hpp). Partitioned runs write coupling.csv
  // (every fluid solve: its θ̈, θ, moment and residual M − I θ̈).
  fem::PartitionedCouplingSettings coupling{fem::CouplingMode::Monolithic};
  double dt = 2.45e-3, end = 0.1;             // s
  double initial_angle = 0.384;               // rad
  double lower = -1e300, upper = 1e300;       // opening stops [rad]
  double remesh_quality = 0.3;                // min radius ratio before a remesh
  int max_step_cuts = 4;
  fem::NewtonSettings newton{1e-10, 1e-12, 15};
  // Two points [m]: history.csv gets p at each and their difference (first − second).
  std::vector<Eigen::Vector2d> pressure_points;
  // The result's orifice_velocity series (for the haemodynamic indices): u_x here [m].
  Eigen::Vector2d orifice_point = Eigen::Vector2d::Zero();
  // A leaflet (hinged body) of this length and thickness [m] from the hinge along
  // (sin θ, −cos θ): history.csv gets the wall shear stress on its ventricular and aortic
  // faces (mean and maximum) in four last columns; 0: none.
  double leaflet_length = 0, leaflet_thickness = 0;
  // With a leaflet: wss_profiles.csv gets the wall shear stress along both faces at the first
  // step at or after each of these times [s].
  std::vector<double> wss_profile_times;
  std::filesystem::path out;                  // history.csv etc. go here (empty: none)
  int progress_every = 0;                     // progress line every N steps (0: none)
  int checkpoint_every = 0;                   // steps (0: no checkpoint); needs `out`
  bool restart = false;                       // continue from out/checkpoint.bin
  std::function<void(const HingedStep&)> on_step;  // after the initial state and every step
  // Kept across restarts (saved in the checkpoint): the observer's (time, VTU file) list.
  std::vector<std::pair<double, std::string>>* field_files = nullptr;
};

struct HingedRunResult {
  int steps = 0, remeshes = 0, newton_iterations = 0, worst_iterations = 0, stop_active_steps = 0, step_cuts = 0;
  int newton_backtracks = 0, fresh_retries = 0;  // NewtonReport's, summed over the run
  int impacts = 0;  // arrivals on a stop
  long fluid_solves = 0;  // Newton solves: one per monolithic step, one per subiteration partitioned
  int dofs = 0;     // unknowns of the last mesh
  long factorizations = 0;
  double wall_seconds = 0;
  double min_quality = 1;                     // lowest mesh quality accepted in the run
  std::vector<double> time, theta, pressure_difference;  // per accepted step
  std::vector<int> iterations;                           // Newton iterations per step
  // Face-averaged wall shear stress per step [Pa] (0 without a leaflet_length).
  std::vector<double> wss_ventricular_avg, wss_aortic_avg;
  // Per step, for the haemodynamic indices: the flow into the inlet [m²/s per metre], u_x at
  // orifice_point [m/s], and whether the body rests on its lower (closed) stop.
  std::vector<double> flow_in, orifice_velocity;
  std::vector<bool> closed;
  // Over the accepted steps (the series above); NaN before the first step.
  double theta_max() const { return theta.empty() ? NAN : *std::max_element(theta.begin(), theta.end()); }
  double theta_min() const { return theta.empty() ? NAN : *std::min_element(theta.begin(), theta.end()); }
  double t_theta_max() const {
    return theta.empty() ? NAN : time[std::max_element(theta.begin(), theta.end()) - theta.begin()];
  }
};

// Throws std::runtime_error naming the step and time if a step fails after all cuts, and
// naming the file if a restart checkpoint is missing or belongs to another case.
HingedRunResult run_hinged(const HingedRunParameters& p);

}  // namespace valvefsi::app
