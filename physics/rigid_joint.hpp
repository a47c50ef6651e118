#pragma once
// Rigid bodies on one-degree-of-freedom joints, read from a URDF file (urdfdom).
//
// Frames (2D): the model lives in the x-y plane of the URDF's root link frame, which is the
// world (mesh) frame: x downstream (inlet at x = 0), y up, z out of the plane. Each joint's
// parent must be the root link, so the joint origin is a point of the world frame [m].
// The joint origin may carry an in-plane rotation (rpy = 0 0 ψ); roll and pitch must be 0.
//
// The child link's frame is the joint frame, moved by the joint coordinate q. The body
// (leaflet or block) lies along the child link's −y axis: at θ = 0 a hinged leaflet hangs
// straight down from its hinge. Its collision box has size "t l d": t (thickness) along the
// link's x, l (length) along the link's y, d (depth) along z, ignored; the box's centre is at
// (0, −offset, 0) in the link frame with no rotation, so the box of the TU/e leaflet
// (offset = l/2) spans from the hinge to the free tip.
//
// Angle sign. θ is the right-handed rotation about +z of the world frame, measured from
// the downward vertical −y. Its direction is (sin θ, −cos θ): the tip of a leaflet of
// length l is x_h + l (sin θ, −cos θ). A leaflet hanging down and rotating towards +x
// (downstream) turns counter-clockwise about +z, so θ > 0 downstream: this θ IS the thesis's
// "angle from the downward vertical, positive downstream" (REFERENCE.md §3–4, eq. XI.3).
// With URDF axis +z, θ = ψ + q; with axis −z (also accepted), θ = ψ − q, and the limits and
// the initial value are converted, so RigidJoint is always in the +z convention.
//
// Prismatic joints: the axis lies in the x-y plane (z component must be 0); it is rotated
// by ψ into the world frame and normalised. The position s [m] is the displacement of the
// child frame along that unit axis from the joint origin; limits and initial are in s (the
// URDF's q; no conversion).
//
// Initial value: the custom joint attribute valvefsi_initial="…" (rad or m, in URDF joint
// coordinates q; urdfdom ignores unknown attributes); 0 when absent. It must lie in
// [lower, upper].
//
// Collision shape from a file: <mesh filename="F"/> with F a .brep or .step file (relative to
// the URDF's folder, or absolute; not a package:// URL), scale 1 1 1, and an in-plane collision
// origin; the shape is the mesher's (mesh/conduit_with_bodies.hpp) and the box-based density
// and izz checks below do not apply to it.
//
// Mass and inertia are PER METRE OF DEPTH: mass in kg/m, inertia in kg m²/m (2D models use a
// reference depth of 1 m, REFERENCE.md). The URDF's <inertial> gives the mass and izz about
// the centre of mass at the inertial origin (c_x, c_y) in the child link frame; ixx … iyz
// are ignored. RigidJoint::inertia is about the joint axis at the hinge, by the parallel-axis
// theorem: I_hinge = izz + m (c_x² + c_y²).
//
// Errors: std::runtime_error, with a single-line message that starts with the URDF file's
// path and names the joint (and the link where it is the link's fault): missing file, XML
// syntax error, urdfdom's own rejections (e.g. a revolute/prismatic joint without <limit>,
// a child link that does not exist: urdfdom's message is quoted), no joint of the requested
// name, a type other than revolute/prismatic (fixed, continuous, floating, planar), lower >
// upper, a revolute axis not along ±z (tolerance 1e-9 after normalisation), a prismatic axis
// with a z component, a parent that is not the root link, an origin rotated out of the
// plane, a child link without <inertial>, mass ≤ 0, inertia ≤ 0 (revolute only; a prismatic
// body does not rotate), no collision box (or non-box geometry), a box not along the link's
// −y through the joint, an initial value outside [lower, upper], a link that is the child of
// two joints (urdfdom would keep one of them). Mass, inertia and box size are checked as the
// file writes them, and reported so ("mass = nan kg/m is not finite"): urdfdom reads such
// values as 0. Every inertia entry must be finite, and ixx, iyy, izz >= 0. The numbers must be a
// body's: the inertia tensor positive semi-definite (ixx = iyy = 0, as the 2D files write them,
// is), the mass no more than the densest solid (osmium, 22 590 kg/m³) fills the collision box
// with (ρ l t per metre of depth), for a revolute joint izz no more than m (l² + t²) (all the
// mass at the box's far corners from its centre of mass) and the limits less than a turn (2π)
// apart (a joint that turns round has no stops). dim other than 2 throws
// std::invalid_argument. urdfdom's console_bridge output is captured, not printed. Reading
// is serialised by a mutex (console_bridge's output handler is global).

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace valvefsi::physics {

struct RigidJoint {
  enum class Type { Revolute, Prismatic };
  Type type = Type::Revolute;
  std::string name, parent, child;  // joint, parent link, child link (URDF names)
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // hinge point / slide origin, world [m]
  Eigen::Vector2d axis = Eigen::Vector2d::Zero();    // prismatic: unit slide direction, world;
                                                     // revolute: (0, 0) (the axis is +z)
  double lower = 0, upper = 0;  // stops: θ [rad] (revolute) or s [m] (prismatic)
  double initial = 0;           // θ or s at t = 0, in [lower, upper]
  double mass = 0;              // [kg/m] per metre of depth
  double inertia = 0;           // [kg m²/m] about the joint axis at the hinge (parallel axis)
  Eigen::Vector2d box = Eigen::Vector2d::Zero();  // (length along the link's −y, thickness) [m]
  double box_offset = 0;  // distance from the joint origin to the box centre along the link's −y [m]
  // Or the body's shape as a file (<collision><geometry><mesh filename="leaflet.brep"/>):
  // absolute; its frame placed in the link frame at shape_offset [m], turned by shape_yaw [rad]
  // (the collision origin). Empty for a box (then box, box_offset hold).
  std::filesystem::path shape;
  Eigen::Vector2d shape_offset = Eigen::Vector2d::Zero();
  double shape_yaw = 0;
};

// Every joint of the file, in urdfdom's (name) order. Every joint must be revolute or
// prismatic and complete (see the errors above). Only dim = 2 is supported.
std::vector<RigidJoint> read_joints(const std::filesystem::path& urdf, int dim = 2);

// The joint named joint_name; other joints of the file are not checked.
RigidJoint read_joint(const std::filesystem::path& urdf, const std::string& joint_name, int dim = 2);

}  // namespace valvefsi::physics
