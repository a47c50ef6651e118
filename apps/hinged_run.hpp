#pragma once
// Time loop of a flow with one rigid body on a revolute hinge (a valve leaflet), solved
// monolithically per step: ALE Navier–Stokes + hinge angle + mesh motion in one Newton
// iteration, the opening stops as inequality constraints inside it (impacts inelastic: the
// body's velocity history is dropped on arrival), remeshing when the mesh quality at the
// next angle would fall below a threshold, step halving on failure.
// Writes history.csv as it goes. (The case-file front end for it is still to come; this
// is the loop it will call.)

#include "fem/newton.hpp"
#include "physics/hinged_discretisation.hpp"

#include <filesystem>
#include <functional>
#include <string>

namespace valvefsi::app {

struct HingedRunParameters {
  physics::HingedSetup setup;                 // geometry, fluid, motion, hinge, walls
  std::string inlet_group = "inlet";
  std::function<double(double t)> inflow;     // plug inflow velocity along +x [m/s] at time t
  fem::BdfOrder scheme = fem::BdfOrder::Two;  // fluid and body alike
  double dt = 2.45e-3, end = 0.1;             // s
  double initial_angle = 0.384;               // rad
  double lower = -1e300, upper = 1e300;       // opening stops [rad]
  double remesh_quality = 0.3;                // min radius ratio before a remesh
  int max_step_cuts = 4;
  fem::NewtonSettings newton{1e-10, 1e-12, 15};
  std::filesystem::path out;                  // history.csv goes here (empty: none)
  int progress_every = 0;                     // progress line every N steps (0: none)
};

struct HingedRunResult {
  int steps = 0, remeshes = 0, newton_iterations = 0, worst_iterations = 0, stop_active_steps = 0, step_cuts = 0;
  int impacts = 0;  // arrivals on a stop
  long factorizations = 0;
  double theta_max = -1e300, t_theta_max = 0, theta_min = 1e300, wall_seconds = 0;
  std::vector<double> time, theta;            // per accepted step
};

// Throws std::runtime_error naming the step and time if a step fails after all cuts.
HingedRunResult run_hinged(const HingedRunParameters& p);

}  // namespace valvefsi::app
