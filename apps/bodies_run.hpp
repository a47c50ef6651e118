#pragma once
// Time loop of a flow with several rigid leaflets on hinges (the two leaflets of a bileaflet
// valve), solved monolithically per step: ALE Navier–Stokes + every leaflet's angle + mesh
// motion in one Newton iteration. Inside it, as inequality constraints: each leaflet's
// opening stop, and the contact of the leaflets with each other and with the walls and
// housing (physics/contact_set.hpp), so the valve closes on contact, with the fluid gap
// g_min kept open. Remeshing when the mesh quality at the predicted next angles would fall
// below a threshold; step halving on failure.
//
// A leaflet that comes to rest on a wall (a housing seat) is then held at that angle, as a
// Dirichlet value, with its reaction, the residual of its moment balance, as the contact
// force; it is let go, and the step solved again with the contact as a constraint, as soon
// as that reaction would pull. This is the same complementarity (g = 0 with λ ≥ 0, or
// λ = 0), enforced at the step rather than inside the Newton iteration, because a seated
// leaflet under a back pressure can have a negative linearised stiffness (seen as W's
// diagonal turning negative for the rows on its angle alone: the pressure in its g_min gaps
// changes with the angle faster than its inertia resists at a 1 ms step), and the
// linearised complementarity problem then has no solution. The inlet can be a velocity inlet, a pressure
// boundary, or a velocity inlet that turns into a pressure boundary in the valve's closed
// phase (the back pressure closes the valve and its leakage is a result).
//
// With an output folder it writes as it goes: history.csv (per step: Newton iterations, the
// inlet's mean velocity, every angle and rate, the contacts, remesh flag, nodes, probe
// pressures), remeshes.csv, and every checkpoint_every steps checkpoint.bin (with the mesh in
// use), from which `restart` continues the run as if it had not stopped. (Restitution's
// impact memory is not in the checkpoint, as it does not survive a remesh either: with the
// default inelastic contact a restarted run repeats the straight one.)

#include "fem/newton.hpp"
#include "physics/contact_set.hpp"
#include "physics/hinged_discretisation.hpp"

#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace valvefsi::app {

struct BodiesStep {
  int step = 0;
  double time = 0, dt = 0;
  const Eigen::VectorXd& x;
  physics::HingedDiscretisation& disc;
  bool remeshed = false, last = false;
};

struct BodiesRunParameters {
  physics::HingedSetup setup;        // geometry, fluid, motion, the bodies, walls
  std::string inlet_group = "inlet";
  // Velocity at an inlet node x at time t [m/s]; empty when the inlet is a pressure boundary
  // (setup.pressure_groups).
  std::function<Eigen::Vector2d(const Eigen::Vector2d& x, double t)> inflow;
  // With both an inflow and a pressure group on the inlet: the inlet is a pressure boundary
  // while this is true at t [s] (a valve's closed phase), the velocity inlet otherwise.
  std::function<bool(double t)> inlet_pressure_phase;
  fem::BdfOrder scheme = fem::BdfOrder::Two;
  double dt = 1e-3, end = 0.01;      // s
  Eigen::VectorXd initial;           // q at t = 0 [rad], at rest
  Eigen::VectorXd lower, upper;      // the stops of each q [rad] (±inf: none)
  // Contact: every body is a flat rigid leaflet of these shapes (hinge, angle index and
  // start are set by the loop from setup.bodies), against each other and the walls of
  // contact_group.
  std::vector<physics::RigidLeafletShape> shapes;
  physics::ContactSettings contact;
  std::string contact_group = "wall";
  double remesh_quality = 0.3;
  int max_step_cuts = 4;
  fem::NewtonSettings newton{1e-10, 1e-12, 15};
  std::vector<Eigen::Vector2d> pressure_points;  // history gets p at each, and p0 − p1
  Eigen::Vector2d orifice_point = Eigen::Vector2d::Zero();  // the result's orifice_velocity: u_x here [m]
  std::filesystem::path out;
  int progress_every = 0;   // prints a line every so many steps (0: quiet)
  int checkpoint_every = 0; // steps; 0: no checkpoints (the last step always writes one if > 0)
  bool restart = false;     // continue from out/checkpoint.bin
  // After every step (and once for the initial state, step 0, unless restarting): for field
  // output. field_files, if set, is saved in and restored from the checkpoint.
  std::function<void(const BodiesStep&)> on_step;
  std::vector<std::pair<double, std::string>>* field_files = nullptr;
};

struct BodiesRunResult {
  int steps = 0, remeshes = 0, newton_iterations = 0, worst_iterations = 0, step_cuts = 0, dofs = 0;
  int newton_backtracks = 0, fresh_retries = 0;  // NewtonReport's, summed over the run
  int contact_active_steps = 0, stop_active_steps = 0;
  int seats = 0, seat_releases = 0;  // leaflets held on a wall, and let go when the wall would pull
  long factorizations = 0;
  double wall_seconds = 0, min_quality = 1;
  double min_gap = std::numeric_limits<double>::infinity();  // the smallest contact gap − g_min [m] (inf: none near)
  std::vector<double> time;
  std::vector<Eigen::VectorXd> q;  // per step
  std::vector<int> contacts;       // active contacts per step (a held leaflet's seat counts)
  std::vector<int> seated;         // bodies on a wall per step (held, or with a wall contact)
  // Per step, for the haemodynamic indices: the flow into the inlet [m²/s per metre], p0 − p1
  // [Pa] (NaN without two pressure points), u_x at orifice_point [m/s].
  std::vector<double> flow_in, pressure_drop, orifice_velocity;
};

// Throws std::runtime_error naming the step and time if a step fails after all cuts.
BodiesRunResult run_bodies(const BodiesRunParameters& p);

}  // namespace valvefsi::app
