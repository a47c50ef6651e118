#pragma once
// The gap between a point and a boundary segment, with its exact derivatives: the building
// block of 2D contact (points of a leaflet against segments of a wall, a housing, a stop or
// another leaflet's outline).
//
// Convention: the fluid lies on the LEFT of a → b. Where p projects inside the segment the
// gap is the signed distance to its line (negative = penetrated). Beyond the ends it is the
// distance to the nearer end, unsigned: there the point is either in the fluid beside the
// segment, or behind a neighbouring segment whose own gap goes negative. A signed distance
// to an end would jump from +d to −d where p crosses the line's extension.

#include <Eigen/Core>

namespace valvefsi::physics {

struct PointSegmentGap {
  double gap = 0;                      // [m]
  Eigen::Vector2d d_point, d_a, d_b;   // ∂gap/∂p, ∂gap/∂a, ∂gap/∂b
};

PointSegmentGap point_segment_gap(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b);

}  // namespace valvefsi::physics
