#pragma once
// Runs a valve case — the valve_channel mesh with a [body] leaflet on a URDF hinge — and
// writes its output folder: summary.json, history.csv, remeshes.csv, fields.pvd + VTU files
// of the moving mesh, case.toml (the resolved case) and checkpoint.bin for restarts.
//
// summary.json carries, besides the run's counters, the angle statistics of the LAST full
// inflow period ("third cycle" for a three-period run): theta_max_deg, t_theta_max (shifted
// time: measured from the start of that period), theta_min_deg, and cycle_difference_deg =
// max |θ(t) − θ(t − T)| over that period (how periodic the solution has become).

#include "apps/case/case_config.hpp"
#include "apps/flow_run.hpp"
#include "apps/io/summary_json.hpp"
#include "fem/newton.hpp"
#include "mesh/mesh_motion.hpp"
#include "physics/rigid_joint.hpp"

namespace valvefsi::app {

void run_valve_case(const cases::CaseConfig& config, const RunOptions& options);

// The boundary of that name (CaseError if the case has none).
const cases::BoundaryConfig& case_boundary(const cases::CaseConfig& c, const std::string& name);
// What the valve loops support, checked before any work: a plug inflow along +x at the inlet,
// a natural outlet, no-slip walls. Throws CaseError naming the key.
void check_valve_case(const cases::CaseConfig& c);
// The case's [body] joint from its URDF (CaseError on body.urdf if it cannot be read).
physics::RigidJoint read_case_joint(const cases::CaseConfig& c);

// The case's settings as the solver's types (shared by the rigid and the flexible loops).
mesh::MeshMotionOptions motion_options(const cases::CaseConfig& c);
fem::NewtonSettings newton_settings(const cases::CaseConfig& c);

// The counters every moving-body run reports in summary.json: remeshes, min_mesh_quality,
// dofs, steps, step_cuts, newton_iterations, worst_newton_iterations, newton_backtracks,
// newton_fresh_retries, factorizations, wall_seconds.
template <class Result>
void set_run_counters(io::SummaryJson& s, const Result& r) {
  s.set("remeshes", r.remeshes);
  s.set("min_mesh_quality", r.min_quality);
  s.set("dofs", r.dofs);
  s.set("steps", r.steps);
  s.set("step_cuts", r.step_cuts);
  s.set("newton_iterations", r.newton_iterations);
  s.set("worst_newton_iterations", r.worst_iterations);
  s.set("newton_backtracks", r.newton_backtracks);     // step halvings (newton.max_backtracks)
  s.set("newton_fresh_retries", r.fresh_retries);      // iterations redone on a fresh plain Jacobian
  s.set("factorizations", r.factorizations);
  s.set("wall_seconds", r.wall_seconds);
}

// Runs `loop`; if it throws, writes a "failed" summary.json (status and error) in `out` and
// throws RunError with the message.
template <class Loop>
auto run_or_record_failure(io::SummaryJson& summary, const std::filesystem::path& out, Loop&& loop) {
  try {
    return loop();
  } catch (const std::exception& e) {
    summary.set("status", "failed");
    summary.set("error", std::string(e.what()));
    summary.write(out / "summary.json");
    throw RunError(e.what());
  }
}

}  // namespace valvefsi::app
