#pragma once
// A rigid body on a hinge: I θ̈ + k (θ − θ_rest) = M + (p(θ) − x_h) × f, with a constant
// moment M and a force f of fixed direction on a point p carried by the body. In a flow
// (physics/hinged_flow.hpp) this is the body's own residual; the fluid's reactions are
// condensed into its row there (fem::SlavedRows). Alone, it serves contact and stop problems
// in vacuum, where the exact answer is a moment balance. Unknown: θ [rad] (as
// physics/rigid_joint.hpp), or the position s [m] of a body on a slide (unloaded: m s̈ with
// `inertia` the mass). Static (no inertia) until start_step or follow.

#include "fem/block_layout.hpp"
#include "fem/residual_model.hpp"
#include "physics/body_time_integrator.hpp"

#include <Eigen/Core>

namespace valvefsi::physics {

struct RigidHingeBodyParameters {
  Eigen::Vector2d hinge = Eigen::Vector2d::Zero();
  double inertia = 1e-6;      // about the hinge [kg m²/m]
  double spring = 0;          // k [N m/rad per metre]
  double spring_rest = 0;     // θ_rest [rad]
};

struct RigidHingeLoad {
  double moment = 0;                                       // M [N m/m]
  Eigen::Vector2d force = Eigen::Vector2d::Zero();         // f [N/m]
  Eigen::Vector2d point = Eigen::Vector2d::Zero();         // p at θ = point_angle [m]
  double point_angle = 0;
};

class RigidHingeBody : public fem::ResidualModel {
 public:
  // Appends its block "hinge" (one unknown) to the layout.
  RigidHingeBody(RigidHingeBodyParameters p, fem::BlockLayout& layout);
  // Its unknown at `offset`, in a block that another part laid out.
  RigidHingeBody(RigidHingeBodyParameters p, int offset) : p_(p), offset_(offset) {}
  int offset() const { return offset_; }
  void set_load(const RigidHingeLoad& l) { load_ = l; }
  // Where the loaded point is at θ.
  Eigen::Vector2d load_point(double theta) const;

  // Dynamic from here on: a step of dt with the body's state at level n (and n−1).
  void start_step(BodyTimeIntegrator integrator, double dt, const fem::BdfCoefficients& bdf);
  // Dynamic with an integrator someone else keeps and starts (the run's bodies); nullptr:
  // static.
  void follow(const BodyTimeIntegrator* integrator) { external_ = integrator, dynamic_ = integrator != nullptr; }
  void set_state(double theta) { now_ = before_ = {theta, 0, 0}; }
  void accept_step(const Eigen::VectorXd& x);
  const BodyState& state() const { return now_; }

  void add_couplings(std::vector<std::vector<int>>& groups) const override;
  void add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const override;

 private:
  RigidHingeBodyParameters p_;
  int offset_;
  RigidHingeLoad load_;
  bool dynamic_ = false;
  BodyTimeIntegrator integrator_ = BodyTimeIntegrator::bdf();
  const BodyTimeIntegrator* external_ = nullptr;  // follow()'s
  BodyState now_, before_;
};

}  // namespace valvefsi::physics
