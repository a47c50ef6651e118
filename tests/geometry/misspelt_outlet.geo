// The TU/e channel with its outlet group misspelt (tests/test_valvefsi_cli.cpp, BadGeometryCli).
//   y = h  ______  sinus (half disc r1, centre on the top wall)  ____r2_____
//  inlet  |                                                              | outlet
//   y = 0 |______________________________________________________________|
// Lengths in m: channel height h, inflow l1 (inlet to the sinus's upstream edge), sinus radius
// r1, the downstream edge rounded with r2 (a fillet tangent to the sinus and the top wall),
// outflow l2 from the sinus's downstream edge.
SetFactory("OpenCASCADE");
h = 0.020; l1 = 0.040; r1 = 0.020; r2 = 0.0075; l2 = 0.040;
Lt = l1 + 2*r1 + l2;
dfx = Sqrt((r1 + r2)^2 - r2^2);   // the fillet centre's x past the sinus centre
alpha = Atan2(r2, dfx);           // polar angle of the sinus-fillet tangent point about C
Point(1) = {0, 0, 0};
Point(2) = {Lt, 0, 0};
Point(3) = {Lt, h, 0};
Point(4) = {l1 + r1 + dfx, h, 0};                               // fillet meets the top wall
Point(5) = {l1 + r1 + r1*Cos(alpha), h + r1*Sin(alpha), 0};     // fillet meets the sinus
Point(6) = {l1 + r1 + dfx, h + r2, 0};                          // fillet centre F
Point(7) = {l1 + r1, h, 0};                                     // sinus centre C
Point(8) = {l1, h, 0};                                          // upstream sinus edge (hinge)
Point(9) = {0, h, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Circle(4) = {4, 6, 5};
Circle(5) = {5, 7, 8};
Line(6) = {8, 9};
Line(7) = {9, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7};
Plane Surface(1) = {1};
Physical Curve("inlet") = {7};
Physical Curve("outlett") = {2};
Physical Curve("wall") = {1, 3, 4, 5, 6};
