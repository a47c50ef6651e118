#include "physics/rigid_body_set.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace valvefsi::physics {

RigidBodySet::RigidBodySet(std::vector<BodyTimeIntegrator> integrators, const Eigen::VectorXd& initial,
                           Eigen::VectorXd lower, Eigen::VectorXd upper)
    : integrators_(std::move(integrators)), lower_(std::move(lower)), upper_(std::move(upper)) {
  const int K = int(integrators_.size());
  if (initial.size() != K || lower_.size() != K || upper_.size() != K)
    throw std::invalid_argument("RigidBodySet: one integrator, initial coordinate and stop pair per body");
  for (int k = 0; k < K; ++k) now_.push_back({initial[k], 0, 0});
  before_ = now_;
  was_on_stop_.assign(K, 0);
}

Eigen::VectorXd RigidBodySet::coordinates() const {
  Eigen::VectorXd q(size());
  for (int k = 0; k < size(); ++k) q[k] = now_[k].q;
  return q;
}

Eigen::VectorXd RigidBodySet::previous_coordinates() const {
  Eigen::VectorXd q(size());
  for (int k = 0; k < size(); ++k) q[k] = before_[k].q;
  return q;
}

Eigen::VectorXd RigidBodySet::predicted(double dt) const {
  Eigen::VectorXd q(size());
  for (int k = 0; k < size(); ++k) q[k] = std::clamp(now_[k].q + dt * now_[k].qdot, lower_[k], upper_[k]);
  return q;
}

void RigidBodySet::start_step(double dt, const fem::BdfCoefficients& bdf) {
  for (int k = 0; k < size(); ++k) integrators_[k].start_step(dt, bdf, now_[k], before_[k]);
}

void RigidBodySet::add_stops(const std::function<int(int)>& dof, fem::InequalityConstraints& c,
                             std::vector<int>& row_body, int free_body) const {
  std::vector<double> b(c.b.data(), c.b.data() + c.b.size());
  for (int k = 0; k < size(); ++k) {
    if (k == free_body) continue;
    if (std::isfinite(lower_[k])) c.rows.push_back({{dof(k), 1.0}}), b.push_back(lower_[k]), row_body.push_back(k);
    if (std::isfinite(upper_[k])) c.rows.push_back({{dof(k), -1.0}}), b.push_back(-upper_[k]), row_body.push_back(k);
  }
  c.b = Eigen::Map<Eigen::VectorXd>(b.data(), Eigen::Index(b.size()));
}

bool RigidBodySet::accept(const std::vector<BodyState>& next, const std::vector<char>& on_stop) {
  bool impact = false;
  for (int k = 0; k < size(); ++k) {
    before_[k] = now_[k];
    now_[k] = next[k];
    if (on_stop[k] && !was_on_stop_[k]) {
      bring_to_rest(k);
      impact = true;
      ++impacts_;
    }
    was_on_stop_[k] = on_stop[k];
  }
  return impact;
}

void RigidBodySet::bring_to_rest(int k) {
  now_[k].qdot = now_[k].qddot = 0;
  before_[k] = now_[k];
}

std::vector<double> RigidBodySet::state() const {
  std::vector<double> s = {double(size()), double(impacts_)};
  for (int k = 0; k < size(); ++k)
    s.insert(s.end(), {now_[k].q, now_[k].qdot, now_[k].qddot, before_[k].q, before_[k].qdot, before_[k].qddot,
                       double(was_on_stop_[k])});
  return s;
}

void RigidBodySet::set_state(const std::vector<double>& s) {
  if (s.size() != 2 + 7 * std::size_t(size()) || int(s[0]) != size())
    throw std::invalid_argument("the bodies' state is of another number of bodies");
  impacts_ = int(s[1]);
  for (int k = 0; k < size(); ++k) {
    const double* v = &s[2 + 7 * std::size_t(k)];
    now_[k] = {v[0], v[1], v[2]}, before_[k] = {v[3], v[4], v[5]}, was_on_stop_[k] = v[6] != 0;
  }
}

}  // namespace valvefsi::physics
