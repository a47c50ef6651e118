#pragma once
// What contact needs from a moving body: its candidate contact points and its outline, each
// point with its derivative in the global unknowns. One implementation per body model, so
// the contact set never knows whether it holds a rigid leaflet or a beam.

#include "physics/beam_segment_leaflet.hpp"

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace valvefsi::physics {

// A point of a body at the unknowns x: where it is and ∂x/∂x_k for the unknowns it moves with.
struct SurfacePoint {
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  std::vector<std::pair<int, Eigen::Vector2d>> d;
};

class ContactSurface {
 public:
  virtual ~ContactSurface() = default;
  // The points that may touch something: both faces and the tip, the root excluded (it is
  // attached to its wall by construction).
  virtual std::vector<SurfacePoint> contact_points(const Eigen::VectorXd& x) const = 0;
  // The outline as a closed polygon, clockwise, so that the fluid is on the left of every
  // edge (physics/contact_gap.hpp), for other bodies' points to touch.
  virtual std::vector<SurfacePoint> outline(const Eigen::VectorXd& x) const = 0;
};

// A rigid flat leaflet on a hinge: it spans s ∈ [start, start + length] along d(θ) =
// (sin θ, −cos θ) from the hinge (θ as in physics/rigid_joint.hpp), thickness t about that
// centre line. A leaflet hinged at its root has start = 0; a bileaflet valve's leaflet,
// pivoted near its outer edge, has start = −(pivot offset).
struct RigidLeafletShape {
  Eigen::Vector2d hinge = Eigen::Vector2d::Zero();
  int angle_index = 0;          // θ's index in the unknowns
  double length = 0.01, thickness = 6e-4;
  double start = 0;             // s of the edge nearest the hinge side [m]
  // Contact points on each face at `face_points` equal spacings from `root_exclusion` of the
  // length to the far edge (its corners included); with root_exclusion = 0 the near edge's
  // corners too.
  int face_points = 5;
  double root_exclusion = 0.5;  // fraction of the length without contact points
};

class RigidLeafletSurface : public ContactSurface {
 public:
  explicit RigidLeafletSurface(RigidLeafletShape s) : s_(s) {}
  std::vector<SurfacePoint> contact_points(const Eigen::VectorXd& x) const override;
  std::vector<SurfacePoint> outline(const Eigen::VectorXd& x) const override;

 private:
  SurfacePoint at(const Eigen::VectorXd& x, double s, double n) const;
  RigidLeafletShape s_;
};

// The segment chain: contact points at every joint but the hinge, on both faces (the tip's
// corners included); the outline runs along one face to the tip and back along the other.
class BeamLeafletSurface : public ContactSurface {
 public:
  explicit BeamLeafletSurface(const BeamSegmentLeaflet& beam) : beam_(beam) {}
  std::vector<SurfacePoint> contact_points(const Eigen::VectorXd& x) const override;
  std::vector<SurfacePoint> outline(const Eigen::VectorXd& x) const override;

 private:
  SurfacePoint at(const Eigen::VectorXd& theta, int segment, double s, double n) const;
  const BeamSegmentLeaflet& beam_;
};

// Reverses `polygon` if it runs counter-clockwise (then the fluid outside is on the left).
void make_clockwise(std::vector<SurfacePoint>& polygon);

}  // namespace valvefsi::physics
