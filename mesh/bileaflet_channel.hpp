#pragma once
// A planar section of a bileaflet mechanical heart valve in a conduit (the ATS Open Pivot
// 22 mm valve of the thesis, ch. II, IX, X; REFERENCE.md §5), with two rigid flat leaflets
// that move independently, meshed with curved 6-node triangles.
//
// Coordinates [m]: x downstream, y across; the conduit is symmetric about y = 0, but the
// whole section is meshed (no symmetry line), so the two leaflets can take any angles.
//
// The upper half (the lower one is its mirror image, with leaflet_lower about P_l):
//
//                                                         ______________________ y = R_out
//                                                      .-'      (expanding conduit)
//   y = R_in ____________________          ___________/ . . . . . . . . . . . . (straight)
//           |                    \________/  housing ring, y = R_o over housing_length    |
//      inlet|                  P_u o                                                      |outlet
//           |                       \  leaflet_upper, closed (phi = 25°)                  |
//   y = 0   |- - - - - - - - - - - - \ - - - - - - - - - - - - - - - - - - - - - - - - - -|
//          x = 0            x_p = upstream_length                    x = upstream + downstream
//
// Geometric choices:
//  * Conduit: radius R_in = D_in / 2 from the inlet to the housing; downstream of the
//    housing either straight (outlet_diameter == inlet_diameter) or expanding to R_out =
//    D_out / 2 over `expansion_length`, starting at the housing's downstream face, then
//    straight to the outlet. The expansion is a reverse curve of two equal circular arcs,
//    tangent to the walls at both ends and to each other at the midpoint
//    M = (x_h + L_e / 2, (R_in + R_out) / 2), x_h the housing's downstream face: a C1 ramp that OCC and the P2 edges
//    represent exactly (mid nodes on the true arcs), with a closed-form area (the curve is
//    point-symmetric about M, so its integral is L_e (R_in + R_out) / 2). Each arc turns by
//    alpha = 2 atan(dR / L_e), dR = R_out - R_in, and has radius rho = L_e / (2 sin alpha);
//    the default (21.9 -> 40 mm over 20 mm) has alpha = 48.7°, rho = 13.3 mm.
//  * Housing ring: the wall steps in from R_in to the orifice radius R_o = 10.4 mm
//    (0.55 mm) over `housing_length` = 6 mm centred on the valve plane, with 45° chamfers
//    (axial length `housing_chamfer` = the 0.55 mm step) at both ends, so no fluid corner is
//    sharper than 135° there.
//  * Leaflets: rectangles of chord c and thickness t (0.7 mm, a pyrolytic-carbon leaflet),
//    rotating about pivots P_u = (x_p, y_p), P_l = (x_p, -y_p) on the valve plane
//    (x_p = upstream_length). phi is measured from the valve plane (the y direction):
//    the unit vector from the pivot towards the INNER edge (near y = 0) is
//    d_u = (sin phi_upper, -cos phi_upper), d_l = (sin phi_lower, +cos phi_lower);
//    phi = 85° is fully open, 25° closed. The leaflet spans P - e d (outer edge, upstream
//    when open) to P + (c - e) d (inner edge), e = `pivot_offset` (2 mm = 18 % of c).
//  * Defaults: the full-size valve closes. At phi_c = 25° the inner edges' corners nearest
//    the centre line leave the thesis's tip gap c_gap = 5e-5 m between the leaflets, and
//    the outer edges' corners nearest the housing leave a clearance delta = 5e-5 m to the
//    orifice wall y = ±R_o. With the upper leaflet's corner heights
//      inner: y_p - (c - e) cos phi_c - (t / 2) sin phi_c = c_gap / 2,
//      outer: y_p + e cos phi_c + (t / 2) sin phi_c      = R_o - delta,
//    subtracting gives  c = (R_o - delta - c_gap / 2 - t sin phi_c) / cos phi_c  and then
//    y_p = R_o - delta - e cos phi_c - (t / 2) sin phi_c: c = 11.065961 mm,
//    y_p = 8.389468 mm (rounded down to 1 nm, so both gaps are >= 5e-5 m). Above 25° the
//    inner corner rises away from the centre line and the outer one falls away from the
//    housing, both monotonically (the outer height peaks at atan(t / 2e) = 10°), so every
//    opening angle leaves wider gaps; at 85° the leaflets are 14.5 mm apart and
//    1.48 mm off the housing. bileaflet_closing_fit evaluates these formulas.

#include "mesh/mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <numbers>
#include <string>

namespace valvefsi::mesh {

struct BileafletChannelGeometry {
  double inlet_diameter = 0.0219;      // D_in [m]
  double outlet_diameter = 0.0219;     // D_out [m]; == D_in straight, > D_in expanding (0.040)
  double upstream_length = 0.05;       // inlet to the valve plane [m]
  double downstream_length = 0.05;     // valve plane to the outlet [m]
  double expansion_length = 0.02;      // L_e: ramp from the housing's downstream face [m]
  double orifice_diameter = 0.0208;    // D_o, housing inner diameter [m]
  double housing_length = 0.006;       // axial length, centred on the valve plane [m]
  double housing_chamfer = 0.00055;    // axial length of each end's chamfer [m] (0 = a step)
  double leaflet_chord = 0.011065961;  // c [m]
  double leaflet_thickness = 0.0007;   // t [m]
  double pivot_offset = 0.002;         // e: pivot to the outer edge along the leaflet [m]
  double pivot_y = 0.008389468;        // y_p [m]; the pivots are (upstream_length, ±y_p)
  double phi_upper = 25 * std::numbers::pi / 180;  // [rad] from the valve plane; 85° open
  double phi_lower = 25 * std::numbers::pi / 180;  // [rad] mirror convention, see above
  double min_gap = 5e-5;               // smallest allowed fluid gap leaflet <-> leaflet/wall [m]
  double h_far = 0.001;                // element size far from valve and walls' features [m]
  double h_leaflet = 0.0002;           // element size on the leaflet faces [m]
  double h_gap = 0.0001;               // size at the leaflet edges, where the gaps close [m]
  double h_housing = 0.00025;          // element size on the housing ring [m]
  double refine_distance = 0.01;       // leaflet and housing sizes grow to h_far over this [m]
  bool operator==(const BileafletChannelGeometry&) const = default;
};

// Physical tags.
enum BileafletChannelTag : int {
  kBileafletFluid = 1,
  kBileafletInlet = 2,
  kBileafletOutlet = 3,
  kBileafletWall = 4,
  kBileafletLeafletUpper = 5,
  kBileafletLeafletLower = 6
};

enum class BileafletLeaflet { upper, lower };

// Derived points and lengths of the geometry [m].
struct BileafletChannelPoints {
  Eigen::Vector2d pivot_upper;   // P_u = (upstream_length, +pivot_y)
  Eigen::Vector2d pivot_lower;   // P_l = (upstream_length, -pivot_y)
  double valve_plane_x;          // x_p = upstream_length
  double inlet_radius;           // R_in
  double outlet_radius;          // R_out
  double orifice_radius;         // R_o
  double housing_start;          // x of the housing's upstream face
  double housing_end;            // x of its downstream face (where an expansion starts)
  double expansion_end;          // x where R_out is reached (= housing_end if straight)
  double total_length;           // upstream_length + downstream_length
  // The upper wall's expansion arcs (meaningless when straight): the first has its centre
  // above the wall at (housing_end, R_in + rho), the second below at (expansion_end,
  // R_out - rho); the lower wall's are mirrored.
  double expansion_arc_radius;   // rho
  Eigen::Vector2d expansion_arc_centers[2];
};
BileafletChannelPoints bileaflet_channel_points(const BileafletChannelGeometry& g);

// The chord and pivot height that close the valve at phi_closed with the tip gap
// `tip_gap` between the leaflets and `outer_clearance` to the orifice wall, for the
// geometry's orifice, thickness and pivot offset (formulas in the file comment).
struct BileafletClosingFit {
  double leaflet_chord;
  double pivot_y;
};
BileafletClosingFit bileaflet_closing_fit(const BileafletChannelGeometry& g, double phi_closed,
                                          double tip_gap, double outer_clearance);

// The leaflet's four corners, counter-clockwise: [0] outer edge, -n side; [1] inner edge,
// -n side; [2] inner edge, +n side; [3] outer edge, +n side, with n = d rotated by +90°.
// For the upper leaflet at 25°, the +n face is the downstream (aortic) face; for the
// lower leaflet, the -n face.
std::array<Eigen::Vector2d, 4> bileaflet_outline(const BileafletChannelGeometry& g,
                                                 BileafletLeaflet which);

// A signed fluid gap [m]: the distance between two bodies, `a` on the first and `b` on
// the second with |b - a| = value (the segment that realises it). Negative = the bodies
// overlap, by minus the penetration depth (leaflet-leaflet: the separating-axis depth;
// leaflet-wall: the deepest corner, wall vertex or arc extremum inside the other body), and
// a = b is then that deepest point (for leaflets that cross without a corner inside the
// other, leaflet_upper's corner [0]). `where` names the second body's nearest piece:
// "leaflet_lower", or "upstream wall", "housing", "expansion", "downstream wall", "inlet",
// "outlet".
struct BileafletGap {
  double value;
  Eigen::Vector2d a, b;
  std::string where;
};
struct BileafletGaps {
  BileafletGap leaflets;    // leaflet_upper <-> leaflet_lower
  BileafletGap upper_wall;  // leaflet_upper <-> the conduit boundary (walls, housing, inlet, outlet)
  BileafletGap lower_wall;  // leaflet_lower <-> the conduit boundary
};
BileafletGaps bileaflet_gaps(const BileafletChannelGeometry& g);

// Checks the conduit's and the housing's parameters (not the leaflets'): positive and finite,
// the housing inside the conduit, an expansion that fits, the element sizes at most
// orifice_diameter. Throws GeometryError (mesh/geometry_error.hpp) naming the parameter.
void check_bileaflet_conduit(const BileafletChannelGeometry& g);

// Meshes the fluid = conduit - housing - both leaflets with curved P2 triangles. Groups:
// "inlet" (x = 0), "outlet", "wall" (conduit walls and housing), "leaflet_upper",
// "leaflet_lower", surface "fluid". Sizes: the minimum of h_far; h_leaflet on the leaflets
// and h_housing on the housing, each growing to h_far over refine_distance; h_gap within t
// of each leaflet edge's midpoint, growing with slope 0.3; and for each pair of bodies
// (upper/lower leaflet, upper leaflet/walls, lower leaflet/walls) (d_A + d_B) / 4, with
// d_A, d_B the distances to the two bodies: in a gap of width w that is w / 4 across, so
// every gap down to min_gap has >= 2 cells across (3 to 3.5 measured). Throws std::runtime_error
// "bileaflet_channel: ..." (one line) naming the offending parameter: a non-positive or
// inconsistent dimension, leaflets that overlap each other or a wall, a gap below
// min_gap, or Gmsh's failure.
Mesh mesh_bileaflet_channel(const BileafletChannelGeometry& g);

}  // namespace valvefsi::mesh
