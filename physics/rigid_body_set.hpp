#pragma once
// The rigid bodies of a run between its steps: each body's coordinate q (a hinge angle
// [rad] or a slide position [m]) with q̇ and q̈ at the levels n and n−1, its time integrator,
// its opening stops, and the rule for an arrival on a stop.
//
// Impact rule (inelastic, restitution 0): a body that arrives on a stop in a step loses its
// velocity history: q̇ = q̈ = 0 at level n, level n−1 set equal to it, and the time history
// of the whole system restarts (the next two steps are backward Euler for every unknown, the
// second so that BDF2 does not reach back across the fluid's jump: solver/time_stepper.hpp). BDF2's
// memory of the approach velocity would otherwise throw the body back off the stop, step
// after step (chatter), and the mesh velocity, the BDF formula of node positions, would not
// be zero next to a body at rest.

#include "fem/newton.hpp"
#include "physics/body_time_integrator.hpp"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace valvefsi::physics {

class RigidBodySet {
 public:
  // One integrator, initial coordinate (at rest) and stop pair per body (±inf: no stop).
  RigidBodySet(std::vector<BodyTimeIntegrator> integrators, const Eigen::VectorXd& initial, Eigen::VectorXd lower,
               Eigen::VectorXd upper);

  int size() const { return static_cast<int>(now_.size()); }
  const BodyState& now(int k) const { return now_[k]; }
  const BodyState& before(int k) const { return before_[k]; }
  Eigen::VectorXd coordinates() const;           // q^n of every body
  Eigen::VectorXd previous_coordinates() const;  // q^{n-1}
  double lower(int k) const { return lower_[k]; }
  double upper(int k) const { return upper_[k]; }
  // q^n + Δt q̇^n, kept within the stops: where a step of dt would take the bodies.
  Eigen::VectorXd predicted(double dt) const;

  // Starts every body's integrator for a step of dt from the levels n, n−1, with the step's
  // BDF coefficients.
  void start_step(double dt, const fem::BdfCoefficients& bdf);
  const BodyTimeIntegrator& integrator(int k) const { return integrators_[k]; }

  // Appends the stops, q_k − lower_k ≥ 0 and upper_k − q_k ≥ 0 for the finite limits, as rows
  // on the unknown dof(k); row_body gets the body of each row appended.
  // `free_body` (≥ 0): that body's stops are left out (a trial of an impact's location).
  void add_stops(const std::function<int(int)>& dof, fem::InequalityConstraints& c, std::vector<int>& row_body,
                 int free_body = -1) const;
  bool was_on_stop(int k) const { return was_on_stop_[k] != 0; }

  // Takes the step: the bodies' states become `next` (level n), with on_stop[k] telling
  // whether body k rests on a stop. Returns true when one arrived on a stop (the impact
  // rule above applied): the caller restarts the time history.
  bool accept(const std::vector<BodyState>& next, const std::vector<char>& on_stop);
  // Body k is held still from here on (seated on a wall): its velocity history is dropped.
  void bring_to_rest(int k);
  int impacts() const { return impacts_; }

  // Everything above that a restart needs, as numbers.
  std::vector<double> state() const;
  void set_state(const std::vector<double>& s);  // throws std::invalid_argument on a wrong length

 private:
  std::vector<BodyTimeIntegrator> integrators_;
  std::vector<BodyState> now_, before_;
  Eigen::VectorXd lower_, upper_;
  std::vector<char> was_on_stop_;
  int impacts_ = 0;
};

}  // namespace valvefsi::physics
