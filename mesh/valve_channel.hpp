#pragma once
// The 2D aortic-valve channel of the thesis (ch. VII, VIII, XI; REFERENCE.md §3) with a
// rigid hinged leaflet, meshed with curved 6-node triangles.
//
// Coordinates [m]: x downstream, y up; the bottom wall is y = 0, the top wall y = h.
//
//   y=h  ______________  sinus (half disc, r1)  ___r2____________
//       |   inflow l1   H\_________________/C'   outflow l2     |
//  inlet|                 \ leaflet (theta)                     |outlet
//       |__________________\________________________________  __|
//   y=0  x=0             x=l1       x=l1+2r1            x=l1+2r1+l2
//
// Geometric choices (thesis text, seeds/000_7e5c6edb5c437492.txt, ch. VIII.2.1 and VII.3):
//  * Sinus = half disc whose centre lies ON the top wall, C = (l1 + r1, h): "Located in the
//    middle of the length of the channel, is a cilindrical cavity with a radius of 20 mm",
//    and the channel is "20 mm and length of 120 mm" = l1 + 2 r1 + l2 = 40 + 40 + 40 mm, so
//    the cavity mouth is one full diameter and l1, l2 are measured from the mouth's edges.
//  * Upstream cavity edge: a sharp 90° corner at (l1, h) (the text rounds only the
//    downstream one); the leaflet root sits there: "At the upstream transition of the
//    channel to the cavity a stiff strip of lexane, representing the leaflet, is attached to
//    the top of the channel".
//  * Downstream edge: "the transition of the cavity to the outflow channel is rounded, with a
//    radius of 7.5 mm" -> a fillet arc of radius r2 tangent to the sinus circle and to y = h
//    (centre F = (l1 + r1 + sqrt((r1 + r2)^2 - r2^2), h + r2), in the wall material).
//  * Leaflet = rectangle of length L, thickness t centred on the ray from the hinge H in
//    direction d = (sin theta, -cos theta), FUSED with a disc of radius t/2 centred at H
//    (a rounded root, like the taped hinge). With H on the wall the disc half-buries itself
//    in the wall corner, so there is no gap and no sliver over the hinge, and the fluid
//    corners at the root stay near 90° for any theta (checked from 0.2 to 1.6 rad).
//  * hinge_offset > 0 lowers H below the wall (one reading of the 22 mm / 22° / 20 mm
//    inconsistency); a rigid post of width t (group "wall") then joins the wall to the
//    hinge disc. Note: lowering the hinge moves the tip further down, so it cannot by
//    itself cure that inconsistency; a geometric leaflet length <= ~21.1 mm can.
//  * theta is measured from the downward vertical, positive downstream (opening swings the
//    leaflet towards and into the sinus; theta = pi/2 lies along the sinus mouth).

#include "mesh/mesh.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace valvefsi::mesh {

struct ValveChannelGeometry {
  double channel_height = 0.02;       // h [m]
  double inflow_length = 0.04;        // l1: inlet to the upstream cavity edge [m]
  double outflow_length = 0.04;       // l2: downstream cavity edge to the outlet [m] (0.06 ch. XI)
  double sinus_radius = 0.02;         // r1 [m]; centre on the top wall
  double transition_radius = 0.0075;  // r2 [m] (0.007 in ch. VII)
  double leaflet_length = 0.022;      // L [m], hinge to tip along the centre line
  double leaflet_thickness = 0.001;   // t [m]
  std::optional<double> hinge_x;      // hinge x [m]; empty = inflow_length (cavity edge)
  double hinge_offset = 0;            // hinge below the top wall [m], >= 0 (post of width t)
  double theta = 0.384;               // [rad] from the downward vertical, + downstream
  // A flexible leaflet instead (the ch. XI segment chain): one angle per segment, N equal
  // segments of leaflet_length / N from the hinge; empty: the rigid leaflet at theta. The
  // outline is the chain's centre line offset by ±t/2 with mitred joints, the rounded root
  // as for the rigid leaflet, a square tip.
  std::vector<double> leaflet_angles;
  double min_gap = 2e-4;              // smallest fluid gap leaflet <-> any wall [m]
  double h_far = 0.0016;              // element size far from the leaflet [m]
  double h_leaflet = 0.0004;          // element size on the leaflet surface [m]
  double h_gap = 0.0003;              // size near the tip / in the tip gap [m] (capped at gap/3)
  double h_sinus = 0.0012;            // size on the sinus and fillet arcs [m]
  double refine_distance = 0.01;      // sizes grow to h_far over this distance [m]
  bool operator==(const ValveChannelGeometry&) const = default;
};

// Physical tags.
enum ValveChannelTag : int {
  kValveFluid = 1, kValveInlet = 2, kValveOutlet = 3, kValveWall = 4, kValveLeaflet = 5
};

// Derived points of the geometry [m].
struct ValveChannelPoints {
  Eigen::Vector2d hinge;         // H
  Eigen::Vector2d sinus_center;  // C = (l1 + r1, h)
  Eigen::Vector2d fillet_center; // F
  double total_length;           // l1 + 2 r1 + l2
};
ValveChannelPoints valve_channel_points(const ValveChannelGeometry& g);

// Tip of the leaflet centre line, H + L (sin theta, -cos theta) (the chain's last joint).
Eigen::Vector2d leaflet_tip(const ValveChannelGeometry& g);
// The joints of the leaflet's centre line, hinge to tip (two points for a rigid leaflet).
std::vector<Eigen::Vector2d> leaflet_joints(const ValveChannelGeometry& g);

// Smallest distance from the free part of the leaflet outline (the outer half of both
// faces, and the tip edge) to the boundary (walls, sinus, fillet, post, inlet, outlet);
// negative when the outline from 2 t off the hinge to the tip pokes through a wall (then
// minus the depth of the deepest point). Capped near L/2 by the hinge corner itself.
double leaflet_wall_gap(const ValveChannelGeometry& g);

// Checks the channel's parameters (not the leaflet's): every length and size positive and
// finite, the rounded transition ending before the outlet, every element size at most
// channel_height. Throws GeometryError (mesh/geometry_error.hpp) naming the parameter.
void check_valve_channel(const ValveChannelGeometry& g);

// Meshes the fluid = channel + sinus - leaflet with curved P2 triangles. Groups: "inlet"
// (x = 0), "outlet", "wall" (all rigid walls, sinus, fillet, post), "leaflet", surface
// "fluid". Throws std::runtime_error "valve_channel: ..." (one line) on inconsistent
// parameters, e.g. a gap smaller than min_gap, or Gmsh's failure.
Mesh mesh_valve_channel(const ValveChannelGeometry& g);

}  // namespace valvefsi::mesh
