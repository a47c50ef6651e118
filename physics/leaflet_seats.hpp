#pragma once
// Leaflets held on their seats. A rigid leaflet that comes to rest on a wall (a housing
// seat) is held at that angle, as a Dirichlet value, with its reaction, the residual of its
// moment balance, as the contact force; it is let go, and the step solved again with the
// contact as a constraint, as soon as that reaction would pull. This is the same
// complementarity (g = 0 with λ ≥ 0, or λ = 0), enforced at the step rather than inside the
// Newton iteration, because a seated leaflet under a back pressure can have a negative
// linearised stiffness (W's diagonal turning negative for the rows on its angle alone: the
// pressure in its g_min gaps changes with the angle faster than its inertia resists at a
// 1 ms step), and the linearised complementarity problem then has no solution.

#include "fem/dirichlet.hpp"
#include "fem/newton.hpp"
#include "physics/contact_set.hpp"
#include "physics/rigid_body_set.hpp"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace valvefsi::physics {

class LeafletSeats {
 public:
  using Dof = std::function<int(int body)>;  // the unknown of a body's angle
  explicit LeafletSeats(int bodies);

  bool held(int k) const { return sign_[k] != 0; }
  // At a step's start: each held leaflet put exactly on its wall (Newton on its closest wall
  // gap in its angle): the angle it was accepted at, and after a remesh the wall's new
  // facets, leave its gap off by up to ~1e-8 m, which the held rows could not correct.
  void settle(const ContactSet& set, const Eigen::VectorXd& x, const Dof& dof);
  // The held angles, added to bc; returns their unknowns.
  std::vector<int> hold(fem::DirichletConditions& bc, const Dof& dof) const;
  // Makes c's relinearisation drop the held angles from every row, keeping each row's
  // value (those angles do not move in the step).
  static void strip(const std::vector<int>& held_dofs, fem::InequalityConstraints& c);
  // After a converged step: each held leaflet's contact force [N/m] from F_free, the residual
  // assembled without the hold (into reaction). A leaflet its wall would pull is let go;
  // returns true if one was (the step is then solved again).
  bool release_pulled(const Eigen::VectorXd& F_free, const Dof& dof, std::vector<double>& reaction);
  // After an accepted step: the leaflets that a contact (states, with c's rows from
  // first_contact on) presses on a wall are held from the next step on, at rest.
  void seat(const std::vector<ContactState>& states, const fem::InequalityConstraints& c, int first_contact,
            const Dof& dof, RigidBodySet& bodies);
  int seats() const { return seats_; }
  int releases() const { return releases_; }

  std::vector<double> state() const;
  void set_state(const std::vector<double>& s);  // throws std::invalid_argument on a wrong length

 private:
  // Per body: 0 when free, else the sign of ∂g/∂q of its seat contact (the sign its reaction
  // must have); the lever |∂g/∂q| and the seat angle.
  std::vector<int> sign_;
  std::vector<double> lever_, angle_;
  int seats_ = 0, releases_ = 0;
};

}  // namespace valvefsi::physics
