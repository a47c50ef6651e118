#include "physics/leaflet_seats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace valvefsi::physics {
namespace {
// The angle near q at which body k's closest wall contact has zero gap (Newton on the gap,
// with a central-difference slope); q itself if it has no wall candidate.
double seat_on_wall(const ContactSet& set, Eigen::VectorXd x, int dof, int k, double q) {
  auto wall_gap = [&](double qk) {
    x[dof] = qk;
    double g = INFINITY;
    for (const auto& s : set.states(x, fem::InequalityConstraints{}))
      if (s.surface == k && s.wall >= 0) g = std::min(g, s.gap);
    return g;
  };
  for (int it = 0; it < 4; ++it) {
    const double g = wall_gap(q);
    if (!std::isfinite(g) || std::abs(g) < 1e-14) break;
    const double h = 1e-7, slope = (wall_gap(q + h) - wall_gap(q - h)) / (2 * h);
    if (!(std::abs(slope) > 0)) break;
    q -= g / slope;
  }
  return q;
}
}  // namespace

LeafletSeats::LeafletSeats(int bodies) : sign_(bodies, 0), lever_(bodies, 0.0), angle_(bodies, 0.0) {}

void LeafletSeats::settle(const ContactSet& set, const Eigen::VectorXd& x, const Dof& dof) {
  for (std::size_t k = 0; k < sign_.size(); ++k)
    if (sign_[k]) angle_[k] = seat_on_wall(set, x, dof(int(k)), int(k), angle_[k]);
}

std::vector<int> LeafletSeats::hold(fem::DirichletConditions& bc, const Dof& dof) const {
  std::vector<int> held;
  for (std::size_t k = 0; k < sign_.size(); ++k)
    if (sign_[k]) {
      held.push_back(dof(int(k)));
      bc.add(held.back(), angle_[k]);
    }
  return held;
}

void LeafletSeats::strip(const std::vector<int>& held_dofs, fem::InequalityConstraints& c) {
  if (held_dofs.empty()) return;
  c.relinearise = [inner = c.relinearise, held_dofs](const Eigen::VectorXd& v, fem::InequalityConstraints& cc) {
    inner(v, cc);
    for (int i = 0; i < cc.size(); ++i) {
      auto& row = cc.rows[i];
      for (std::size_t j = row.size(); j-- > 0;)
        if (std::find(held_dofs.begin(), held_dofs.end(), row[j].first) != held_dofs.end()) {
          cc.b[i] -= row[j].second * v[row[j].first];
          row.erase(row.begin() + std::ptrdiff_t(j));
        }
    }
  };
}

bool LeafletSeats::release_pulled(const Eigen::VectorXd& F_free, const Dof& dof, std::vector<double>& reaction) {
  bool released = false;
  for (std::size_t k = 0; k < sign_.size(); ++k) {
    if (!sign_[k]) continue;
    reaction[k] = F_free[dof(int(k))] * sign_[k] / lever_[k];
    if (reaction[k] < 0) sign_[k] = 0, released = true, ++releases_;
  }
  return released;
}

void LeafletSeats::seat(const std::vector<ContactState>& states, const fem::InequalityConstraints& c, int first_contact,
                        const Dof& dof, RigidBodySet& bodies) {
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto& s = states[i];
    const int k = s.surface;
    if (!(s.force > 0 && s.wall >= 0 && !sign_[k])) continue;
    for (const auto& [col, v] : c.rows[first_contact + int(i)])
      if (col == dof(k) && v != 0) {
        sign_[k] = v > 0 ? 1 : -1, lever_[k] = std::abs(v), angle_[k] = bodies.now(k).q;
        bodies.bring_to_rest(k);
        ++seats_;
      }
  }
}

std::vector<double> LeafletSeats::state() const {
  std::vector<double> s = {double(sign_.size()), double(seats_), double(releases_)};
  for (std::size_t k = 0; k < sign_.size(); ++k) s.insert(s.end(), {double(sign_[k]), lever_[k], angle_[k]});
  return s;
}

void LeafletSeats::set_state(const std::vector<double>& s) {
  if (s.size() != 3 + 3 * sign_.size() || std::size_t(s[0]) != sign_.size())
    throw std::invalid_argument("the seats' state is of another number of bodies");
  seats_ = int(s[1]), releases_ = int(s[2]);
  for (std::size_t k = 0; k < sign_.size(); ++k) sign_[k] = int(s[3 + 3 * k]), lever_[k] = s[4 + 3 * k], angle_[k] = s[5 + 3 * k];
}

}  // namespace valvefsi::physics
