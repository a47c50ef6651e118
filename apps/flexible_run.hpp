#pragma once
// Time loop of a flow with a flexible leaflet (the ch. XI segment chain), solved
// monolithically per step: ALE Navier–Stokes + the beam's angles + mesh motion in one
// Newton iteration, remeshing (with the leaflet in its deformed shape) when the mesh quality
// at the predicted next angles would fall below a threshold, step halving on failure.
//
// With an output folder it writes as it goes: history.csv (per step: Newton iterations, the
// tip's position, the root and tip angles, the wall shear stress on each face (mean and
// maximum), remesh flag, nodes, probe pressures; with contact: the number of active
// contacts, their total force and the smallest gap), wss_profiles.csv (along both faces at
// chosen times), shape.csv
// (per step: every joint of the chain, hinge to tip, for leaflet-shape plots), remeshes.csv
// and newton.csv; every `checkpoint_every` steps checkpoint.bin (with the mesh in use saved as
// checkpoint_mesh_R.bin once per remesh), from which `restart` continues exactly.

#include "fem/newton.hpp"
#include "physics/contact_set.hpp"
#include "physics/flexible_discretisation.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace valvefsi::app {

struct FlexibleStep {
  int step = 0;
  double time = 0, dt = 0;
  const Eigen::VectorXd& x;
  physics::FlexibleDiscretisation& disc;  // its mesh is at the step's angles
  const fem::NewtonReport& newton;
  bool remeshed = false, last = false;
};

struct FlexibleRunParameters {
  physics::FlexibleSetup setup;
  std::string inlet_group = "inlet";
  // Plug inflow along +x [m/s] at the inlet; empty when the inlet is a pressure boundary
  // (setup.pressure_groups), and history.csv's inflow velocity is then the inlet's mean.
  std::function<double(double t)> inflow;
  fem::BdfOrder scheme = fem::BdfOrder::Two;  // fluid and beam alike
  double dt = 1e-3, end = 0.01;               // s
  Eigen::VectorXd initial_angles;             // the leaflet at rest at t = 0
  double remesh_quality = 0.3;
  int max_step_cuts = 4;
  fem::NewtonSettings newton{1e-10, 1e-12, 15};
  std::vector<Eigen::Vector2d> pressure_points;  // history gets p at each, and p0 − p1
  // Contact of the leaflet with the walls of `contact_group` (physics/contact_set.hpp), as
  // inequality constraints of every Newton step; none when empty.
  std::optional<physics::ContactSettings> contact;
  std::string contact_group = "wall";
  // The result's flow_in, pressure_drop and orifice_velocity series (for the haemodynamic
  // indices): the velocity's x component is taken here [m].
  Eigen::Vector2d orifice_point = Eigen::Vector2d::Zero();
  // wss_profiles.csv gets the wall shear stress along both faces at the first step at or
  // after each of these times [s].
  std::vector<double> wss_profile_times;
  std::filesystem::path out;
  int progress_every = 0;
  int checkpoint_every = 0;  // steps (0: none); needs `out`
  bool restart = false;      // continue from out/checkpoint.bin
  // Kept across restarts (saved in the checkpoint): the observer's (time, VTU file) list.
  std::vector<std::pair<double, std::string>>* field_files = nullptr;
  std::function<void(const FlexibleStep&)> on_step;  // after the initial state and every step
};

struct FlexibleRunResult {
  int steps = 0, remeshes = 0, newton_iterations = 0, worst_iterations = 0, step_cuts = 0, dofs = 0;
  int newton_backtracks = 0, fresh_retries = 0;  // NewtonReport's, summed over the run
  long factorizations = 0;
  double wall_seconds = 0, min_quality = 1;
  std::vector<double> time, tip_x, tip_y;  // per accepted step
  // Wall shear stress per step [Pa]: the face's length-weighted mean and its maximum.
  std::vector<double> wss_ventricular_avg, wss_ventricular_max, wss_aortic_avg, wss_aortic_max;
  std::vector<int> iterations;
  // Per step, for the haemodynamic indices: the flow into the inlet [m²/s per metre], p0 − p1
  // of the first two pressure points [Pa] (NaN without), u_x at orifice_point [m/s], and the
  // number of active contacts.
  std::vector<double> flow_in, pressure_drop, orifice_velocity;
  std::vector<int> contacts;
  int contact_active_steps = 0;  // steps with at least one contact force > 0
  double contact_force_max = 0;  // the largest total contact force of a step [N/m]
};

// Throws std::runtime_error naming the step and time if a step fails after all cuts, and
// naming the file if a restart checkpoint is missing or belongs to another case.
FlexibleRunResult run_flexible(const FlexibleRunParameters& p);

}  // namespace valvefsi::app
