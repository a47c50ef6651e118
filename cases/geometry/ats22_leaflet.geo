// A leaflet of the ATS Open Pivot 22 mm bileaflet valve (REFERENCE.md §5) in its URDF link frame,
// for cases/bileaflet_2d_straight_geometry.toml: a flat plate of chord c = 11.065961 mm and
// thickness t = 0.7 mm along the link's -y, the pivot (the origin) e = 2 mm from its outer edge
// (the numbers of cases/urdf/ats22_bileaflet.urdf's collision box).
// Writes ats22_leaflet.brep (the file the URDF names):
//   gmsh -0 cases/geometry/ats22_leaflet.geo -o cases/geometry/ats22_leaflet.brep
SetFactory("OpenCASCADE");
c = 0.011065961;
t = 0.0007;
e = 0.002;
Rectangle(1) = {-t/2, -(c - e), 0, t, c};
