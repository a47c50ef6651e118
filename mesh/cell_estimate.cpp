#include "mesh/cell_estimate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace valvefsi::mesh {
namespace {

constexpr double kPi = std::numbers::pi;
const double kPerArea = 4 / std::sqrt(3.0);  // cells per h² of area

// ∫ (a + b d) / h(d)² dd over [0, d1], h = h0 up to d0, then linear to H at d1.
double band_integral(double a, double b, double h0, double H, double d0, double d1) {
  double f = (a * d0 + 0.5 * b * d0 * d0) / (h0 * h0);
  if (!(d1 > d0)) return f;
  if (!(H > h0)) return f + (a * (d1 - d0) + 0.5 * b * (d1 * d1 - d0 * d0)) / (std::min(h0, H) * std::min(h0, H));
  const double s = (H - h0) / (d1 - d0);
  f += a / s * (1 / h0 - 1 / H);
  f += b / s * ((d0 - h0 / s) * (1 / h0 - 1 / H) + std::log(H / h0) / s);
  return f;
}

// Collects the parts over a fluid area A [m²] with far-field size H.
class Sum {
 public:
  Sum(double area, double h_far) : area_(area), h_far_(h_far) {
    est_.parts.push_back({{"h_far"}, kPerArea * area / (h_far * h_far)});
  }
  // A size field: h_min up to distance d0 of a set with perimeter a + b d at distance d, then
  // growing to h_far at d1. `size` and `distance` name the parameters that set h_min and d1.
  void band(std::vector<std::string> size, const std::string& distance, double a, double b, double h_min, double d0,
            double d1) {
    const double whole = area_ / (h_min * h_min), in_band = band_integral(a, b, h_min, h_far_, d0, d1);
    if (in_band >= whole && !distance.empty()) size.insert(size.begin(), distance);
    else if (!distance.empty()) size.push_back(distance);
    est_.parts.push_back({size, kPerArea * std::min(in_band, whole)});
  }
  // A region of `region_area` at size h (clipped to the fluid area).
  void region(std::vector<std::string> size, double region_area, double h) {
    est_.parts.push_back({size, kPerArea * std::min(region_area, area_) / (h * h)});
  }
  // A part integrated by the caller: ∫ dA / h² [1].
  void integral(std::vector<std::string> parameters, double value) {
    est_.parts.push_back({parameters, kPerArea * value});
  }
  CellEstimate result() {
    for (const auto& p : est_.parts) est_.cells += p.cells;
    return est_;
  }

 private:
  double area_, h_far_;
  CellEstimate est_;
};

double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& x) {
  const Eigen::Vector2d ab = b - a;
  const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (x - (a + s * ab)).norm();
}

double quad_distance(const std::array<Eigen::Vector2d, 4>& q, const Eigen::Vector2d& x) {
  double d = segment_distance(q[3], q[0], x);
  for (int i = 0; i < 3; ++i) d = std::min(d, segment_distance(q[i], q[i + 1], x));
  return d;
}

// A gap field h = (d_A + d_B) / k between leaflet A (outline q) and a body at distance
// delta(y) >= w from each point y of A's outline. Along the normal from y, d_B >= delta - a at
// distance a, so ∫_0^{kH} da / h² <= k² (2 / delta - 1 / (k H)) where delta < k H (beyond, the
// field exceeds h_far and does not count); the corners' fans, 2π in all, add
// 2π k² ∫_0^{kH} a da / max(w, a)² = 2π k² (1/2 + ln(k H / w)).
template <class Delta>
double pair_integral(const std::array<Eigen::Vector2d, 4>& q, Delta delta, double w, double k, double H) {
  constexpr int kSamples = 400;  // per edge
  double f = 2 * kPi * k * k * (0.5 + std::log(std::max(1.0, k * H / w)));
  for (int e = 0; e < 4; ++e) {
    const Eigen::Vector2d a = q[e], b = q[(e + 1) % 4];
    const double ds = (b - a).norm() / kSamples;
    for (int i = 0; i < kSamples; ++i) {
      const double d = std::max(w, delta(a + (i + 0.5) / kSamples * (b - a)));
      if (d < k * H) f += k * k * (2 / d - 1 / (k * H)) * ds;
    }
  }
  return f;
}

}  // namespace

const CellEstimatePart& CellEstimate::largest() const {
  return *std::max_element(parts.begin(), parts.end(),
                           [](const auto& a, const auto& b) { return a.cells < b.cells; });
}

CellEstimate estimate_cells(const ChannelCylinderGeometry& g) {
  const double r = g.radius;
  Sum sum(g.length * g.height - kPi * r * r, g.h_far);
  sum.band({"h_cylinder"}, "refine_distance", 2 * kPi * r, 2 * kPi, g.h_cylinder, 0, g.refine_distance);
  // The wake box, blended to h_far over `Thickness` = r on every side.
  sum.region({"h_wake", "wake_length"}, (g.wake_length + 2 * r) * (4 * r + 2 * r), std::min(g.h_wake, g.h_far));
  return sum.result();
}

CellEstimate estimate_cells(const ValveChannelGeometry& g) {
  const double h = g.channel_height, r1 = g.sinus_radius, r2 = g.transition_radius, R = g.refine_distance;
  const double t = g.leaflet_thickness, L = g.leaflet_length;
  const double total = g.inflow_length + 2 * r1 + g.outflow_length;
  Sum sum(total * h + kPi * r1 * r1 / 2 + r2 * (r1 + r2), g.h_far);
  sum.band({"h_leaflet"}, "refine_distance", 2 * (2 * L + 2 * t), 2 * kPi, g.h_leaflet, 0, R);
  // The tip: h_gap, at most a third of its gap to the walls (at the leaflet's angle, as the mesh
  // the case is checked with; a remesh at another angle has another gap, but not below min_gap).
  const double w = std::max({g.min_gap, 1e-3 * t, leaflet_wall_gap(g)});
  const double h_gap = std::min(g.h_gap, w / 3), r_gap = std::min(w, 2 * t) + h_gap;
  sum.band({"h_gap"}, "refine_distance", 0, 2 * kPi, h_gap, r_gap, r_gap + R);
  const double h_hinge = std::min(g.h_leaflet, t / 16);
  sum.band({"h_leaflet"}, "", 0, 2 * kPi, h_hinge, t / 2, t / 2 + (g.h_far - h_hinge) / 0.3);
  sum.band({"h_sinus"}, "refine_distance", 2 * kPi * r1, 2 * kPi, g.h_sinus, 0, R);
  sum.band({"h_sinus", "transition_radius"}, "refine_distance", kPi * r2, 2 * kPi, g.h_sinus * r2 / r1, 0, R);
  return sum.result();
}

CellEstimate estimate_cells(const BlockChannelGeometry& g) {
  Sum sum(g.length * g.height, g.h_far);
  const double h_gap = std::min(g.h_gap, g.gap / 3);
  sum.band({"h_gap"}, "", 2 * (2 * g.block_length + 2 * g.height), 2 * kPi, h_gap, g.gap, g.gap + g.block_length);
  return sum.result();
}

CellEstimate estimate_cells(const BileafletChannelGeometry& g) {
  const BileafletChannelPoints p = bileaflet_channel_points(g);
  const double R = g.refine_distance, t = g.leaflet_thickness, c = g.leaflet_chord;
  // The conduit, its expansion counted at the outlet's radius all along.
  Sum sum(p.total_length * 2 * std::max(p.inlet_radius, p.outlet_radius), g.h_far);
  const double leaflet = 2 * (c + t);
  sum.band({"h_leaflet"}, "refine_distance", 2 * 2 * leaflet, 2 * 2 * kPi, g.h_leaflet, 0, R);
  const double housing = 2 * (g.housing_length + 2 * (p.inlet_radius - p.orifice_radius) + 2 * g.housing_chamfer);
  sum.band({"h_housing"}, "refine_distance", 2 * housing, 2 * 2 * kPi, g.h_housing, 0, R);
  for (int k = 0; k < 4; ++k)  // both edges of both leaflets
    sum.band({"h_gap"}, "", 0, 2 * kPi, g.h_gap, t, t + (g.h_far - g.h_gap) / 0.3);
  // The three gap fields (d_A + d_B) / 4, at the leaflets' angles: the walls are nowhere nearer
  // the centre line than the orifice, |y| >= R_o (a lower bound of the distance to them).
  const double w = std::max(g.min_gap, 1e-4 * c), k = 4;
  const auto up = bileaflet_outline(g, BileafletLeaflet::upper), lo = bileaflet_outline(g, BileafletLeaflet::lower);
  const auto to_wall = [&](const Eigen::Vector2d& x) { return p.orifice_radius - std::abs(x.y()); };
  const double pairs = pair_integral(up, [&](const Eigen::Vector2d& x) { return quad_distance(lo, x); }, w, k, g.h_far) +
                       pair_integral(up, to_wall, w, k, g.h_far) + pair_integral(lo, to_wall, w, k, g.h_far);
  sum.integral({"min_gap"}, pairs);
  return sum.result();
}

}  // namespace valvefsi::mesh
