// The conduit of the tilting-disc valve (cases/tilting_disc_2d.toml): a straight 23 mm tube (the
// valve size, the tissue annulus) with the valve's seat ring, a housing of 20 mm inner diameter
// over 10 mm centred on the valve plane, stepped in by 45° chamfers. Lengths in m; x downstream,
// y across, symmetric about y = 0.
//   y = R_in  ______________          __________________ (upper wall; the lower one mirrored)
//                           \________/  seat ring at y = R_o over L_h
//   inlet x = 0            valve plane x_p                               outlet x = x_p + l_d
SetFactory("OpenCASCADE");
R_in = 0.023 / 2;         // conduit radius
R_o = 0.020 / 2;          // the ring's inner radius (the orifice)
x_p = 0.05;               // valve plane, 50 mm from the inlet
l_d = 0.06;               // valve plane to the outlet (the open disc reaches 13.7 mm downstream)
L_h = 0.010;              // ring length, centred on the valve plane
ch = R_in - R_o;          // axial length of each 45° chamfer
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
