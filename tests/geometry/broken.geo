// Not a script Gmsh can read (tests/test_conduit_with_bodies.cpp).
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 0.12 0.02};
