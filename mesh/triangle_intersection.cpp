#include "mesh/triangle_intersection.hpp"

#include <cmath>

namespace valvefsi::mesh {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a[0] * b[1] - a[1] * b[0]; }

Triangle counter_clockwise(Triangle t) {
  if (cross(t[1] - t[0], t[2] - t[0]) < 0) std::swap(t[1], t[2]);
  return t;
}

}  // namespace

double polygon_area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

std::vector<Eigen::Vector2d> intersect(const Triangle& a_in, const Triangle& b_in) {
  const Triangle a = counter_clockwise(a_in), b = counter_clockwise(b_in);
  std::vector<Eigen::Vector2d> poly(a.begin(), a.end()), next;
  // Points within a relative hair of an edge count as on it, so that cells sharing an edge
  // give no sliver of round-off area.
  const double scale = (b[1] - b[0]).norm() + (b[2] - b[1]).norm() + (b[0] - b[2]).norm();
  const double eps = 1e-13 * scale;
  for (int e = 0; e < 3 && !poly.empty(); ++e) {
    const Eigen::Vector2d p = b[e], d = (b[(e + 1) % 3] - b[e]).normalized();
    const auto side = [&](const Eigen::Vector2d& x) { return cross(d, x - p); };  // > 0 inside
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& s = poly[i];
      const Eigen::Vector2d& t = poly[(i + 1) % poly.size()];
      const double fs = side(s), ft = side(t);
      const bool in_s = fs >= -eps, in_t = ft >= -eps;
      if (in_s) next.push_back(s);
      if (in_s != in_t && std::abs(fs - ft) > 0) {
        const double r = fs / (fs - ft);
        if (r > 0 && r < 1) next.push_back(s + r * (t - s));
      }
    }
    poly.swap(next);
  }
  if (poly.size() < 3 || polygon_area(poly) <= eps * eps) poly.clear();
  return poly;
}

}  // namespace valvefsi::mesh
