// The straight conduit of the ATS 22 mm bileaflet valve's planar section (REFERENCE.md §5) as a
// geometry file: the conduit mesh/bileaflet_channel.cpp builds for bileaflet_2d_straight.toml,
// for cases/bileaflet_2d_straight_geometry.toml. Lengths in m; x downstream, y across, symmetric
// about y = 0.
//   y = R_in  ______________          __________________ (upper wall; the lower one mirrored)
//                           \________/  housing ring at y = R_o over housing_length, 45° chamfers
//   inlet x = 0            valve plane x_p                               outlet x = x_p + l_d
SetFactory("OpenCASCADE");
R_in = 0.0219 / 2;        // conduit radius
R_o = 0.0208 / 2;         // orifice (housing ring) radius
x_p = 0.05;               // valve plane, 50 mm from the inlet
l_d = 0.05;               // valve plane to the outlet
L_h = 0.006;              // housing length, centred on the valve plane
ch = 0.00055;             // axial length of each chamfer (= R_in - R_o: 45°)
x0 = x_p - L_h / 2; x1 = x_p + L_h / 2; Lt = x_p + l_d;
Point(1) = {0, -R_in, 0};
Point(2) = {x0, -R_in, 0};
Point(3) = {x0 + ch, -R_o, 0};
Point(4) = {x1 - ch, -R_o, 0};
Point(5) = {x1, -R_in, 0};
Point(6) = {Lt, -R_in, 0};
Point(7) = {Lt, R_in, 0};
Point(8) = {x1, R_in, 0};
Point(9) = {x1 - ch, R_o, 0};
Point(10) = {x0 + ch, R_o, 0};
Point(11) = {x0, R_in, 0};
Point(12) = {0, R_in, 0};
For i In {1:11}
  Line(i) = {i, i + 1};
EndFor
Line(12) = {12, 1};
Curve Loop(1) = {1:12};
Plane Surface(1) = {1};
Physical Curve("inlet") = {12};
Physical Curve("outlet") = {6};
Physical Curve("wall") = {1:5, 7:11};
