// A conduit with a boundary curve in no physical group (tests/test_conduit_with_bodies.cpp).
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 0.12, 0.02};
Physical Curve("inlet") = {4};
Physical Curve("outlet") = {2};
Physical Curve("wall") = {1};
