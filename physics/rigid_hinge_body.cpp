#include "physics/rigid_hinge_body.hpp"

#include <cmath>

namespace valvefsi::physics {

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }
}  // namespace

RigidHingeBody::RigidHingeBody(RigidHingeBodyParameters p, fem::BlockLayout& layout)
    : p_(p), offset_(layout.add("hinge", 1)) {}

Eigen::Vector2d RigidHingeBody::load_point(double theta) const {
  const double a = theta - load_.point_angle;
  const Eigen::Vector2d r = load_.point - p_.hinge;
  return p_.hinge + Eigen::Vector2d(std::cos(a) * r.x() - std::sin(a) * r.y(), std::sin(a) * r.x() + std::cos(a) * r.y());
}

void RigidHingeBody::start_step(BodyTimeIntegrator integrator, double dt, const fem::BdfCoefficients& bdf) {
  dynamic_ = true, external_ = nullptr;
  integrator_ = integrator;
  integrator_.start_step(dt, bdf, now_, before_);
}

void RigidHingeBody::accept_step(const Eigen::VectorXd& x) {
  before_ = now_;
  now_ = dynamic_ ? integrator_.state(x[offset_]) : BodyState{x[offset_], 0, 0};
}

void RigidHingeBody::add_couplings(std::vector<std::vector<int>>& groups) const { groups.push_back({offset_}); }

void RigidHingeBody::add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  const double th = x[offset_];
  const Eigen::Vector2d r = load_point(th) - p_.hinge;
  double f = p_.spring * (th - p_.spring_rest) - load_.moment - cross(r, load_.force);
  double dfdth = p_.spring - cross(perp(r), load_.force);
  if (dynamic_) {
    const BodyTimeIntegrator& integrator = external_ ? *external_ : integrator_;
    f += p_.inertia * integrator.acceleration(th);
    dfdth += p_.inertia * integrator.dacceleration_dq();
  }
  F[offset_] += f;
  if (J) J->add(offset_, offset_, dfdth);
}

}  // namespace valvefsi::physics
