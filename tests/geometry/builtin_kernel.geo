// A conduit on Gmsh's built-in kernel, which cannot cut bodies out (tests/test_conduit_with_bodies.cpp).
Point(1) = {0, 0, 0}; Point(2) = {0.12, 0, 0}; Point(3) = {0.12, 0.02, 0}; Point(4) = {0, 0.02, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Physical Curve("inlet") = {4}; Physical Curve("outlet") = {2}; Physical Curve("wall") = {1, 3};
