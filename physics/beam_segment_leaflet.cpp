#include "physics/beam_segment_leaflet.hpp"

#include <stdexcept>

namespace valvefsi::physics {
namespace {
Eigen::Vector2d d0(double t) { return {std::sin(t), -std::cos(t)}; }   // d(θ): along the segment
Eigen::Vector2d d1(double t) { return {std::cos(t), std::sin(t)}; }    // d'(θ) = e_z × d: its normal
}  // namespace

BeamSegmentLeaflet::BeamSegmentLeaflet(BeamSegmentParameters p, fem::BlockLayout& layout) : p_(std::move(p)) {
  if (p_.segments < 1) throw std::invalid_argument("BeamSegmentLeaflet: needs at least one segment");
  if (!(p_.length > 0 && p_.bending_stiffness > 0 && p_.hinge_stiffness > 0 && p_.mass_per_length >= 0))
    throw std::invalid_argument("BeamSegmentLeaflet: length, EI and k_hinge must be > 0, mass >= 0");
  if (!p_.rest_angles.empty() && int(p_.rest_angles.size()) != p_.segments)
    throw std::invalid_argument("BeamSegmentLeaflet: rest_angles must have one angle per segment");
  offset_ = layout.add("beam", p_.segments);
  dl_ = p_.length / p_.segments;
  mass_ = p_.mass_per_length * dl_;
  inertia_ = mass_ * (dl_ * dl_ + p_.thickness * p_.thickness) / 12;
  set_state(rest_angles());
}

Eigen::VectorXd BeamSegmentLeaflet::rest_angles() const {
  if (p_.rest_angles.empty()) return Eigen::VectorXd::Constant(p_.segments, p_.hinge_angle);
  return Eigen::Map<const Eigen::VectorXd>(p_.rest_angles.data(), p_.segments);
}

std::vector<Eigen::Vector2d> BeamSegmentLeaflet::joints(const Eigen::VectorXd& theta) const {
  std::vector<Eigen::Vector2d> x(p_.segments + 1, p_.hinge);
  for (int i = 0; i < p_.segments; ++i) x[i + 1] = x[i] + dl_ * d0(theta[i]);
  return x;
}

std::vector<Eigen::Vector2d> BeamSegmentLeaflet::centres(const Eigen::VectorXd& theta) const {
  const auto x = joints(theta);
  std::vector<Eigen::Vector2d> c(p_.segments);
  for (int i = 0; i < p_.segments; ++i) c[i] = 0.5 * (x[i] + x[i + 1]);
  return c;
}

Eigen::Vector2d BeamSegmentLeaflet::point(const Eigen::VectorXd& theta, int i, double s, double n) const {
  Eigen::Vector2d x = p_.hinge;
  for (int j = 0; j < i; ++j) x += dl_ * d0(theta[j]);
  return x + s * d0(theta[i]) + n * d1(theta[i]);
}

Eigen::Vector2d BeamSegmentLeaflet::dpoint(const Eigen::VectorXd& theta, int i, double s, double n, int j) const {
  if (j < i) return dl_ * d1(theta[j]);
  if (j == i) return s * d1(theta[i]) - n * d0(theta[i]);  // d'' = −d
  return Eigen::Vector2d::Zero();
}

void BeamSegmentLeaflet::set_state(const Eigen::VectorXd& theta0) {
  th_n_ = th_nn_ = theta0;
  thd_n_ = thd_nn_ = Eigen::VectorXd::Zero(p_.segments);
  xc_n_ = xc_nn_ = centres(theta0);
  xcd_n_ = xcd_nn_ = std::vector<Eigen::Vector2d>(p_.segments, Eigen::Vector2d::Zero());
}

void BeamSegmentLeaflet::set_history(const BeamHistory& h) {
  if (h.theta_n.size() != p_.segments || h.centre_n.size() != std::size_t(p_.segments))
    throw std::invalid_argument("BeamSegmentLeaflet::set_history: the history has another number of segments");
  th_n_ = h.theta_n, th_nn_ = h.theta_nn, thd_n_ = h.rate_n, thd_nn_ = h.rate_nn;
  xc_n_ = h.centre_n, xc_nn_ = h.centre_nn, xcd_n_ = h.velocity_n, xcd_nn_ = h.velocity_nn;
}

void BeamSegmentLeaflet::start_step(double dt, const fem::BdfCoefficients& bdf) {
  dynamic_ = true;
  dt_ = dt;
  bdf_ = bdf;
}

void BeamSegmentLeaflet::accept_step(const Eigen::VectorXd& x) {
  const Eigen::VectorXd th = angles(x);
  const auto xc = centres(th);
  const auto& a = bdf_.a;
  Eigen::VectorXd thd = (a[0] * th + a[1] * th_n_ + a[2] * th_nn_) / dt_;
  std::vector<Eigen::Vector2d> xcd(p_.segments);
  for (int i = 0; i < p_.segments; ++i) xcd[i] = (a[0] * xc[i] + a[1] * xc_n_[i] + a[2] * xc_nn_[i]) / dt_;
  th_nn_ = th_n_, thd_nn_ = thd_n_, xc_nn_ = xc_n_, xcd_nn_ = xcd_n_;
  th_n_ = th, thd_n_ = thd, xc_n_ = xc, xcd_n_ = xcd;
}

Eigen::VectorXd BeamSegmentLeaflet::angle_rates(const Eigen::VectorXd& theta) const {
  if (!dynamic_) return Eigen::VectorXd::Zero(p_.segments);
  const auto& a = bdf_.a;
  return (a[0] * theta + a[1] * th_n_ + a[2] * th_nn_) / dt_;
}

Eigen::MatrixXd BeamSegmentLeaflet::mass_matrix(const Eigen::VectorXd& theta) const {
  const int N = p_.segments;
  Eigen::MatrixXd M = inertia_ * Eigen::MatrixXd::Identity(N, N);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j <= i; ++j)
      for (int k = 0; k <= i; ++k) M(j, k) += mass_ * weight(i, j) * weight(i, k) * d1(theta[j]).dot(d1(theta[k]));
  return M;
}

Eigen::MatrixXd BeamSegmentLeaflet::stiffness_matrix() const {
  const int N = p_.segments;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(N, N);
  // V = Σ ½ k_i φ_i², φ_i = θ_i − θ_{i−1} − (rest), θ_0 fixed.
  for (int i = 0; i < N; ++i) {
    K(i, i) += spring(i);
    if (i > 0) K(i - 1, i - 1) += spring(i), K(i, i - 1) -= spring(i), K(i - 1, i) -= spring(i);
  }
  return K;
}

void BeamSegmentLeaflet::add_couplings(std::vector<std::vector<int>>& groups) const {
  std::vector<int> all(p_.segments);
  for (int i = 0; i < p_.segments; ++i) all[i] = offset_ + i;
  groups.push_back(all);  // the inertia couples every angle to every other (a dense N×N block)
}

void BeamSegmentLeaflet::add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  const int N = p_.segments, o = offset_;
  const Eigen::VectorXd th = angles(x), rest = rest_angles();
  // Springs: ∂V/∂θ_j = k_j φ_j − k_{j+1} φ_{j+1}.
  // φ_i = (θ_i − θ⁰_i) − (θ_{i−1} − θ⁰_{i−1}), the wall's direction fixed at its rest (the hinge spring).
  for (int i = 0; i < N; ++i) {
    const double moment = spring(i) * ((th[i] - rest[i]) - (i > 0 ? th[i - 1] - rest[i - 1] : 0.0));
    F[o + i] += moment;
    if (i > 0) F[o + i - 1] -= moment;
    if (J) {
      J->add(o + i, o + i, spring(i));
      if (i > 0) {
        J->add(o + i - 1, o + i - 1, spring(i));
        J->add(o + i, o + i - 1, -spring(i));
        J->add(o + i - 1, o + i, -spring(i));
      }
    }
  }
  // Point loads: −Q_j = −F · ∂x_p/∂θ_j; ∂/∂θ_k of it is nonzero only for k = j.
  for (const auto& L : loads_) {
    for (int j = 0; j <= L.segment; ++j) {
      F[o + j] -= L.force.dot(dpoint(th, L.segment, L.s, L.n, j));
      if (J) {
        const Eigen::Vector2d dd = j < L.segment ? Eigen::Vector2d(-dl_ * d0(th[j]))
                                                 : Eigen::Vector2d(-L.s * d0(th[j]) - L.n * d1(th[j]));
        J->add(o + j, o + j, -L.force.dot(dd));
      }
    }
  }
  if (!dynamic_) return;
  // Inertia: Σ_i m ẍ_c,i · w_ij d'(θ_j) + I_c θ̈_j, with ẍ = (a0 ẋ + a1 ẋⁿ + a2 ẋⁿ⁻¹)/Δt and
  // ẋ = (a0 x + a1 xⁿ + a2 xⁿ⁻¹)/Δt, so ∂ẍ/∂x = a0²/Δt².
  const auto& a = bdf_.a;
  const double c2 = a[0] * a[0] / (dt_ * dt_);
  const auto xc = centres(th);
  for (int i = 0; i < N; ++i) {
    const Eigen::Vector2d v = (a[0] * xc[i] + a[1] * xc_n_[i] + a[2] * xc_nn_[i]) / dt_;
    const Eigen::Vector2d acc = (a[0] * v + a[1] * xcd_n_[i] + a[2] * xcd_nn_[i]) / dt_;
    for (int j = 0; j <= i; ++j) {
      const double wj = weight(i, j);
      F[o + j] += mass_ * wj * acc.dot(d1(th[j]));
      if (J) {
        for (int k = 0; k <= i; ++k) J->add(o + j, o + k, mass_ * wj * c2 * weight(i, k) * d1(th[k]).dot(d1(th[j])));
        J->add(o + j, o + j, -mass_ * wj * acc.dot(d0(th[j])));  // ∂d'(θ_j)/∂θ_j = −d
      }
    }
  }
  for (int j = 0; j < N; ++j) {
    const double w = (a[0] * th[j] + a[1] * th_n_[j] + a[2] * th_nn_[j]) / dt_;
    const double acc = (a[0] * w + a[1] * thd_n_[j] + a[2] * thd_nn_[j]) / dt_;
    F[o + j] += inertia_ * acc;
    if (J) J->add(o + j, o + j, inertia_ * c2);
  }
}

}  // namespace valvefsi::physics
