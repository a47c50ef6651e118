#pragma once
// Pieces the moving-body time loops (hinged_run, flexible_run, bodies_run) share.

#include "apps/checkpoint.hpp"
#include "fem/newton.hpp"
#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"
#include "physics/flow_functionals.hpp"

#include <cmath>

#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace valvefsi::app {

// The Newton counters of a run's result (steps, newton_iterations, step_cuts,
// newton_backtracks, fresh_retries): one solve's report added, and their copy in a checkpoint.
template <class Result>
void count_newton_solve(Result& r, const fem::NewtonReport& rep) {
  r.newton_iterations += rep.iterations, r.newton_backtracks += rep.backtracks, r.fresh_retries += rep.fresh_retries;
}
template <class Result>
void save_counters(const Result& r, Checkpoint& c) {
  c.step = r.steps, c.newton_iterations = r.newton_iterations, c.step_cuts = r.step_cuts;
  c.newton_backtracks = r.newton_backtracks, c.fresh_retries = r.fresh_retries;
}
template <class Result>
void restore_counters(const Checkpoint& c, Result& r) {
  r.steps = c.step, r.newton_iterations = int(c.newton_iterations), r.step_cuts = int(c.step_cuts);
  r.newton_backtracks = int(c.newton_backtracks), r.fresh_retries = int(c.fresh_retries);
}

// A cheap checksum of the node positions: a checkpoint records the mesh it was written on.
inline double mesh_fingerprint(const mesh::Mesh& m) {
  double f = 0;
  for (const auto& n : m.nodes) f += n[0] + 0.5 * n[1];
  return f;
}

// The nodes of `inlet` that carry the inflow: not on the body and not on a no-slip wall.
inline std::vector<int> free_inlet_nodes(const mesh::Mesh& m, const std::string& inlet,
                                         const std::vector<int>& body_nodes, const std::vector<std::string>& walls) {
  std::set<int> taken(body_nodes.begin(), body_nodes.end());
  for (const auto& g : walls)
    for (int node : m.nodes_on(m.tag(g))) taken.insert(node);
  std::vector<int> free;
  for (int node : m.nodes_on(m.tag(inlet)))
    if (!taken.count(node)) free.push_back(node);
  return free;
}

// After a failed step `step` from time t with `cuts` halvings so far: throws naming step, time
// and reason once max_cuts is reached; else halves dt (saying so if verbose), counts the cut
// and makes the solver refactorize (the mass term changed with dt).
inline void cut_step_or_fail(int step, double t, int cuts, int max_cuts, double& dt, const std::string& reason,
                             bool verbose, fem::NewtonSolver& newton, int& step_cuts) {
  if (cuts >= max_cuts) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "step %d at t = %.6g s: Newton failed after %d step cuts (dt = %.3g s): %s", step, t,
                  cuts, dt, reason.c_str());
    throw std::runtime_error(msg);
  }
  if (verbose) std::printf("step %d at t = %.6g s: %s; retrying with dt = %.4g s\n", step, t, reason.c_str(), dt / 2);
  dt /= 2;
  ++step_cuts;
  newton.invalidate_factorization();
}

// The assembly checks det J at the quadrature points only; a curved cell can fold at a corner
// or mid-edge node between them (a body moving further in one step than the prediction the
// remesh check used). A converged step whose coordinates q leave such a cell is failed, so
// that it is cut: the shorter step stays on a valid mesh, and the next step's prediction then
// asks for the remesh. Returns the mesh's strict quality at q (NaN for a step that had failed).
template <class Discretisation, class Coordinates>
double fail_step_on_folded_mesh(Discretisation& disc, const Coordinates& q, fem::NewtonReport& rep) {
  if (!rep.converged) return NAN;
  const double quality = disc.quality_at(q);
  if (!(quality > 0))
    rep.converged = false, rep.reason = "the mesh at the step's solution has a cell with det J <= 0 at a corner or mid-edge node";
  return quality;
}

// What a valve run samples after every step for its history and the haemodynamic indices:
// the pressure at each probe, p0 − p1 (NaN without two), the flow into the inlet and u_x at
// the orifice point. The probes are located on the current (moved) mesh.
struct ValveProbes {
  std::vector<double> pressures;
  double pressure_drop = NAN, flow_in = 0, orifice_velocity = 0;
};

inline ValveProbes sample_valve_probes(const physics::TaylorHoodSpace& space, const Eigen::VectorXd& x,
                                       const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& orifice,
                                       const physics::BoundaryFlowRate& inlet) {
  ValveProbes v;
  const mesh::PointLocator locator(space.mesh());
  for (const auto& pt : points) v.pressures.push_back(physics::pressure_at(space, x, locator.nearest(pt)));
  if (v.pressures.size() >= 2) v.pressure_drop = v.pressures[0] - v.pressures[1];
  v.flow_in = -inlet(x);  // ∫ u·n is outward
  v.orifice_velocity = physics::velocity_at(space, x, locator.nearest(orifice))[0];
  return v;
}

}  // namespace valvefsi::app
