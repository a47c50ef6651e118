#pragma once
// Wall shear stress on a leaflet's two faces, from the P2 velocity: on each boundary edge of
// the body group, at 3 Gauss points, τ = μ (∇u + ∇uᵀ) n with n the edge's normal, and the
// wall shear stress is its tangential part |τ − (τ·n) n| [Pa], evaluated in the fluid cell
// the edge belongs to (on the moved mesh: call after the mesh is at the step's position).
//
// Faces: a `FaceClassifier` tells, for a point of the leaflet surface, which face it is on —
// ventricular (upstream: the side the forward flow comes from), aortic (downstream, facing
// the sinus) or neither (the root disc, the tip edge) — and its position along the leaflet
// (arc length from the hinge, for distributions).

#include "physics/taylor_hood_space.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace valvefsi::physics {

enum class LeafletFace { Ventricular, Aortic, Neither };

struct FacePoint {
  LeafletFace face = LeafletFace::Neither;
  double s = 0;  // along the leaflet from the hinge [m]
};
using FaceClassifier = std::function<FacePoint(const Eigen::Vector2d& x)>;

struct ShearSample {
  Eigen::Vector2d x;
  FacePoint where;
  double wss = 0;     // [Pa]
  double weight = 0;  // quadrature weight (length) [m]
};

struct FaceShear {
  double average = 0, maximum = 0, length = 0;  // length-weighted mean [Pa], max [Pa], face length [m]
};
struct LeafletShear {
  FaceShear ventricular, aortic;
};

// The faces of a leaflet whose centre line is the chain of `joints` (hinge first; two joints
// for a rigid leaflet) and whose thickness is t: a point is on segment i's aortic face when it
// lies at +t/2 along the segment's normal e_z × d (downstream for a leaflet hanging into the
// flow), ventricular at −t/2; points within 0.6 t of the hinge (the root disc) or near the tip
// edge are on neither.
FaceClassifier segment_chain_faces(std::vector<Eigen::Vector2d> joints, double thickness);

class WallShearStress {
 public:
  // The edges of `group` and the cells they bound are found once per mesh.
  WallShearStress(const TaylorHoodSpace& space, const std::string& group, double viscosity);

  std::vector<ShearSample> samples(const Eigen::VectorXd& x, const FaceClassifier& classify) const;
  static LeafletShear summarise(const std::vector<ShearSample>& samples);

 private:
  struct Edge {
    int cell, local;  // cell and its local edge (0: 0-1, 1: 1-2, 2: 2-0)
    bool reversed;    // the facet runs against the cell's edge direction
  };
  const TaylorHoodSpace& space_;
  double mu_;
  std::vector<Edge> edges_;
};

}  // namespace valvefsi::physics
