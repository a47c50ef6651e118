#include "physics/contact_gap.hpp"

#include <cmath>

namespace valvefsi::physics {

PointSegmentGap point_segment_gap(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b) {
  PointSegmentGap r;
  const Eigen::Vector2d e = b - a, w = p - a;
  const double L2 = e.squaredNorm();
  const double s = w.dot(e) / L2;
  if (s >= 0 && s <= 1) {
    // g = (e × w) / |e|, e × w = e_x w_y − e_y w_x.
    const double L = std::sqrt(L2);
    const double c = e.x() * w.y() - e.y() * w.x();
    r.gap = c / L;
    r.d_point = Eigen::Vector2d(-e.y(), e.x()) / L;
    r.d_b = Eigen::Vector2d(w.y(), -w.x()) / L - c * e / (L2 * L);
    r.d_a = -r.d_point - r.d_b;
    return r;
  }
  const bool at_a = s < 0;
  const Eigen::Vector2d q = at_a ? a : b;
  const Eigen::Vector2d d = p - q;
  r.gap = d.norm();
  r.d_point = d / r.gap;
  r.d_a = at_a ? Eigen::Vector2d(-r.d_point) : Eigen::Vector2d::Zero();
  r.d_b = at_a ? Eigen::Vector2d::Zero() : Eigen::Vector2d(-r.d_point);
  return r;
}

}  // namespace valvefsi::physics
