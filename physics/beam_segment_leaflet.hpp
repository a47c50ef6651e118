#pragma once
// A flexible leaflet as the thesis's chain of rigid segments (ch. XI, REFERENCE.md §4): N
// segments of length Δl = l/N joined by frictionless pivots with torsional springs
// k = EI/Δl, the first joined to the wall at the hinge x_h by k_hinge, the tip free.
//
// Unknowns: the N segment angles θ_i [rad] (from the downward vertical, positive
// downstream, as eq. XI.3), one block "beam". The thesis also carries the segment centres
// and the joint reactions (5N unknowns, eq. XI.3); here the centres are functions of the
// angles, x_c,i = x_h + Σ_{j<i} Δl d(θ_j) + (Δl/2) d(θ_i) with d(θ) = (sin θ, −cos θ), and the
// reactions are eliminated by writing the equations of motion in the angles (d'Alembert's
// principle: virtual work along δθ_j). N unknowns instead of 5N, no constraint rows, and the
// system stays an ODE in θ:
//
//   r_j = Σ_i m ẍ_c,i · ∂x_c,i/∂θ_j + I_c θ̈_j + ∂V/∂θ_j − Q_j = 0,   j = 1..N,
//
// with V = Σ_i ½ k_i φ_i², φ_i = (θ_i − θ_{i−1}) − (θ⁰_i − θ⁰_{i−1}) (θ⁰: the stress-free
// shape; the wall does not turn, so φ_1 = θ_1 − θ⁰_1), k_1 = k_hinge, k_i = EI/Δl (i ≥ 2),
// m = μ Δl, I_c = m (Δl² + t²)/12, and Q_j the generalized external force (point loads here;
// the fluid's consistent reactions when coupled).
//
// Time: the centres' accelerations are the BDF formula of their own positions (ẍ from ẋ from
// x, as the fluid's mesh velocity is the BDF formula of the node positions), θ̈ likewise; BDF1
// (backward Euler) or BDF2, or static (no inertia). The Jacobian is exact: every centre
// depends on each angle through one term, so ∂²x_c/∂θ_j∂θ_k = δ_jk w d''(θ_j).

#include "fem/bdf.hpp"
#include "fem/block_layout.hpp"
#include "fem/residual_model.hpp"

#include <Eigen/Core>

#include <vector>

namespace valvefsi::physics {

struct BeamSegmentParameters {
  Eigen::Vector2d hinge = Eigen::Vector2d::Zero();  // x_h [m]
  double length = 0.015;           // l [m]
  int segments = 10;               // N
  double bending_stiffness = 2.7e-5;  // EI [N m² per metre of depth]
  double hinge_stiffness = 0.0075;    // k_hinge [N m/rad per metre]
  double mass_per_length = 0.66;      // μ = ρ t [kg/m per metre of depth]
  double thickness = 6e-4;            // t [m] (rotary inertia of a segment)
  double hinge_angle = 0;             // direction of a straight stress-free leaflet [rad]
  std::vector<double> rest_angles;    // θ⁰_i, the stress-free shape (empty: straight along hinge_angle)
};

// A force of fixed direction on a point of segment i: s along it from its upstream joint,
// n along its normal e_z × d(θ_i).
struct BeamPointLoad {
  int segment = 0;
  double s = 0, n = 0;
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  // [N per metre of depth]
};

// The time history a step needs (levels n and n−1: angles, centres and their rates), to carry
// it over to a new BeamSegmentLeaflet on a new mesh, or into a checkpoint.
struct BeamHistory {
  Eigen::VectorXd theta_n, theta_nn, rate_n, rate_nn;
  std::vector<Eigen::Vector2d> centre_n, centre_nn, velocity_n, velocity_nn;
};

class BeamSegmentLeaflet : public fem::ResidualModel {
 public:
  // Appends the "beam" block (N angles) to `layout`.
  BeamSegmentLeaflet(BeamSegmentParameters p, fem::BlockLayout& layout);

  int offset() const { return offset_; }
  int segments() const { return p_.segments; }
  double segment_length() const { return dl_; }
  double spring(int i) const { return i == 0 ? p_.hinge_stiffness : p_.bending_stiffness / dl_; }
  const BeamSegmentParameters& parameters() const { return p_; }

  // The angles in x, and their stress-free values.
  Eigen::VectorXd angles(const Eigen::VectorXd& x) const { return x.segment(offset_, p_.segments); }
  Eigen::VectorXd rest_angles() const;
  // Joint points x_0 = x_h, …, x_N = tip, and segment centres, at the angles θ.
  std::vector<Eigen::Vector2d> joints(const Eigen::VectorXd& theta) const;
  std::vector<Eigen::Vector2d> centres(const Eigen::VectorXd& theta) const;
  // A point of segment i (s along it, n normal to it) and its derivative in θ_j.
  Eigen::Vector2d point(const Eigen::VectorXd& theta, int i, double s, double n) const;
  Eigen::Vector2d dpoint(const Eigen::VectorXd& theta, int i, double s, double n, int j) const;

  // Static (no inertia) until start_step is called; then BDF with the step's coefficients
  // (solver::TimeState::bdf()) and the state saved by accept_step (initially: at rest at
  // `theta0`).
  void set_state(const Eigen::VectorXd& theta0);
  void start_step(double dt, const fem::BdfCoefficients& bdf);
  // Rolls the history: the step's angles become level n.
  void accept_step(const Eigen::VectorXd& x);
  BeamHistory history() const { return {th_n_, th_nn_, thd_n_, thd_nn_, xc_n_, xc_nn_, xcd_n_, xcd_nn_}; }
  void set_history(const BeamHistory& h);

  void set_loads(std::vector<BeamPointLoad> loads) { loads_ = std::move(loads); }

  // θ̇ at n+1 by the step's BDF formula (zero when static).
  Eigen::VectorXd angle_rates(const Eigen::VectorXd& theta) const;

  // Linearised mass and stiffness matrices about θ (for natural frequencies): the inertia
  // term's ∂/∂θ̈ and ∂V/∂θ's Jacobian.
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& theta) const;
  Eigen::MatrixXd stiffness_matrix() const;

  void add_couplings(std::vector<std::vector<int>>& groups) const override;
  void add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const override;

 private:
  // ∂x_c,i/∂θ_j = w_ij d'(θ_j): w = Δl for j < i, Δl/2 for j = i, 0 beyond.
  double weight(int i, int j) const { return j < i ? dl_ : j == i ? dl_ / 2 : 0.0; }

  BeamSegmentParameters p_;
  int offset_;
  double dl_, mass_, inertia_;
  bool dynamic_ = false;
  fem::BdfCoefficients bdf_;
  double dt_ = 0;
  // History: angles and centres at n and n−1, with their BDF velocities.
  Eigen::VectorXd th_n_, th_nn_, thd_n_, thd_nn_;
  std::vector<Eigen::Vector2d> xc_n_, xc_nn_, xcd_n_, xcd_nn_;
  std::vector<BeamPointLoad> loads_;
};

}  // namespace valvefsi::physics
