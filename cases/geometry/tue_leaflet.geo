// The TU/e rigid leaflet's shape (REFERENCE.md §3; cases/tue_validation_geometry.toml) in its
// URDF link frame: the leaflet lies along the link's -y from the hinge at the origin.
// A 20 mm x 1 mm plate with a square tip, fused with a disc of radius t/2 at the hinge (the
// rounded root of mesh/valve_channel.hpp, which buries itself in the wall corner).
// Writes tue_leaflet.brep (the file the URDF names):
//   gmsh -0 cases/geometry/tue_leaflet.geo -o cases/geometry/tue_leaflet.brep
SetFactory("OpenCASCADE");
L = 0.020;  // the meshed length (body.geometric_length of tue_validation.toml)
t = 0.001;  // thickness
Rectangle(1) = {-t/2, -L, 0, t, L};
Disk(2) = {0, 0, 0, t/2};
BooleanUnion{ Surface{1}; Delete; }{ Surface{2}; Delete; }
