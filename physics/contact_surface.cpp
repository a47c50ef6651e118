#include "physics/contact_surface.hpp"

#include <algorithm>
#include <cmath>

namespace valvefsi::physics {

namespace {
Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }  // e_z × v
}  // namespace

void make_clockwise(std::vector<SurfacePoint>& polygon) {
  double area2 = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i].x;
    const auto& b = polygon[(i + 1) % polygon.size()].x;
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  if (area2 > 0) std::reverse(polygon.begin(), polygon.end());
}

SurfacePoint RigidLeafletSurface::at(const Eigen::VectorXd& x, double s, double n) const {
  const double th = x[s_.angle_index];
  const Eigen::Vector2d d(std::sin(th), -std::cos(th));
  SurfacePoint p;
  p.x = s_.hinge + s * d + n * perp(d);
  p.d = {{s_.angle_index, perp(p.x - s_.hinge)}};  // a rigid rotation about the hinge
  return p;
}

std::vector<SurfacePoint> RigidLeafletSurface::contact_points(const Eigen::VectorXd& x) const {
  std::vector<SurfacePoint> pts;
  const int k = std::max(s_.face_points, 1);
  for (int i = 0; i < k; ++i) {
    const double frac = k == 1 ? 1.0 : s_.root_exclusion + (1.0 - s_.root_exclusion) * i / (k - 1);
    for (const double n : {0.5 * s_.thickness, -0.5 * s_.thickness})
      pts.push_back(at(x, s_.start + frac * s_.length, n));
  }
  return pts;
}

std::vector<SurfacePoint> RigidLeafletSurface::outline(const Eigen::VectorXd& x) const {
  const double h = 0.5 * s_.thickness, a = s_.start, b = s_.start + s_.length;
  std::vector<SurfacePoint> poly = {at(x, a, h), at(x, b, h), at(x, b, -h), at(x, a, -h)};
  make_clockwise(poly);
  return poly;
}

SurfacePoint BeamLeafletSurface::at(const Eigen::VectorXd& theta, int i, double s, double n) const {
  SurfacePoint p;
  p.x = beam_.point(theta, i, s, n);
  for (int j = 0; j <= i; ++j) p.d.push_back({beam_.offset() + j, beam_.dpoint(theta, i, s, n, j)});
  return p;
}

std::vector<SurfacePoint> BeamLeafletSurface::contact_points(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd th = beam_.angles(x);
  const double h = 0.5 * beam_.parameters().thickness, dl = beam_.segment_length();
  std::vector<SurfacePoint> pts;
  for (int i = 0; i < beam_.segments(); ++i)
    for (const double n : {h, -h}) pts.push_back(at(th, i, dl, n));
  return pts;
}

std::vector<SurfacePoint> BeamLeafletSurface::outline(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd th = beam_.angles(x);
  const double h = 0.5 * beam_.parameters().thickness, dl = beam_.segment_length();
  const int N = beam_.segments();
  std::vector<SurfacePoint> poly;
  for (int i = 0; i < N; ++i) poly.push_back(at(th, i, 0, h));
  poly.push_back(at(th, N - 1, dl, h));
  poly.push_back(at(th, N - 1, dl, -h));
  for (int i = N - 1; i >= 0; --i) poly.push_back(at(th, i, 0, -h));
  make_clockwise(poly);
  return poly;
}

}  // namespace valvefsi::physics
