#pragma once
// A fluid region from geometry files: a conduit that Gmsh reads, minus rigid bodies that are
// each a planar face read from their own shape file and placed at their joint's current pose,
// cut with OpenCASCADE booleans and meshed with curved 6-node triangles. A remesh reads the
// same files again with new poses (DESIGN-NOTES.md, "Bodies cut out of a conduit").
//
// Conduit: a .geo script on the OpenCASCADE kernel (SetFactory("OpenCASCADE")), or a file it
// merges (.brep, .step), whose named physical curve groups are the boundaries a case file
// names (inlet, outlet, wall, ...): every curve of the conduit's boundary must be in one.
// Bodies: .brep or .step files, one face (or several) in the plane z = 0 of the shape's frame;
// each body's outline in the fluid becomes the boundary group the body names.
//
// Which fluid curve is which is decided by geometry, not by tag (a cut renumbers what it
// splits): a curve belongs to the conduit group or the body whose uncut curve it lies on (a
// second Gmsh model holds the uncut conduit and the placed bodies). Sizes (each times the
// case's size_scale, applied by the caller):
//  * h_body on every body curve, growing to h_far over refine_distance;
//  * a curved curve of curvature k gets arc_angle / k (wall_arc_angle on the conduit, growing
//    over refine_distance; body_arc_angle on a body, growing with slope 0.3): the same angle
//    per edge, so the P2 edges follow the curve;
//  * each body's sharp corners (its outline turning by more than 30°: a leaflet's tip) get
//    h_gap within e + h_gap, e the shorter curve ending there (the tip's edge, about the
//    thickness) or refine_distance / 5 if less, growing with slope 0.3;
//  * every gap narrower than 3 h_body between a body and the other boundaries (a wall or
//    another body) gets g / 3, three cells across, within min(g, refine_distance / 5) + g / 3
//    of the gap's point on the body, growing with slope 0.3.
// A body may meet the conduit's boundary only near its joint (a leaflet hinged on the wall):
// within a tenth of its extent from the joint origin. The gap is measured away from such
// junctions (a point whose distance to the other boundary is less than half its distance
// to the junction is on the junction's corner, not across a gap).
//
// Written for 2D faces; the cut, the classification and the sizes use nothing of the
// dimension but the faces' and curves' (a 3D path would cut volumes and class surfaces).

#include "mesh/mesh.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace valvefsi::mesh {

// A body at its pose: world = origin + R(angle) (shape_offset + R(shape_yaw) p) for a point p
// of the shape file. (origin, angle) is the body (URDF link) frame; (shape_offset, shape_yaw)
// the shape's frame in it (the URDF <collision><origin>).
struct PlacedBody {
  std::filesystem::path shape;  // .brep, .step or .stp; empty: the box below (a URDF <box>)
  // The box of a URDF link, when there is no shape file: length along the shape frame's −y,
  // thickness along its x, its centre box_offset along −y from the origin [m].
  Eigen::Vector2d box = Eigen::Vector2d::Zero();  // (length, thickness)
  double box_offset = 0;
  std::string group;            // the boundary group of its outline
  Eigen::Vector2d shape_offset = Eigen::Vector2d::Zero();
  double shape_yaw = 0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // [m]
  double angle = 0;                                  // [rad], about +z
  bool operator==(const PlacedBody&) const = default;
};

struct ConduitWithBodies {
  std::filesystem::path conduit;  // .geo (or .brep/.step merged by one)
  std::vector<PlacedBody> bodies;
  double h_far = 0.0016;          // element size away from the bodies [m]
  double h_body = 0.0004;         // element size on the bodies [m]
  double h_gap = 0.0003;          // element size across a body's narrowest gap (at most gap / 3) [m]
  double refine_distance = 0.01;  // sizes grow to h_far over this distance [m]
  double min_gap = 2e-4;          // the narrowest gap a body may leave to the other boundaries [m]
  double wall_arc_angle = 0.06;   // angle per edge on curved conduit curves [rad]
  double body_arc_angle = 0.125;  // angle per edge on curved body curves [rad]
  bool operator==(const ConduitWithBodies&) const = default;
};

// The sizes' own rules (positive, finite; angles in (0, 1] rad), before Gmsh sees them:
// GeometryError naming the field.
void check_conduit_sizes(const ConduitWithBodies& g);

// The meshed fluid region. Groups: the conduit's, then one per body, and "fluid". Throws
// std::runtime_error, one line that starts with the file at fault: a file Gmsh cannot read, a
// conduit without named curve groups or with a boundary curve in none, a group name used
// twice, a shape file without a face or out of the plane z = 0, a body outside the conduit,
// crossing its boundary away from the joint, or splitting the fluid, a gap below min_gap.
Mesh mesh_conduit_with_bodies(const ConduitWithBodies& g);

}  // namespace valvefsi::mesh
