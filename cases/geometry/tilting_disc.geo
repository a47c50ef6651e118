// The disc of a tilting-disc valve in its URDF link frame (cases/tilting_disc_2d.toml): the
// planar section through the disc's diameter, a plate of length L (the disc's diameter) and
// thickness t along the link's -y, pivoting about the origin, which lies e from its minor
// (upper) end: e = 0.3 L, so 70 % of the disc lies on the major side, as in a tilting disc
// whose eccentric pivot makes a major and a minor orifice. Numbers: tilting_disc_2d.toml's header.
// Writes tilting_disc.brep (the file the URDF names):
//   gmsh -0 cases/geometry/tilting_disc.geo -o cases/geometry/tilting_disc.brep
SetFactory("OpenCASCADE");
L = 0.020030663;   // the disc's diameter [m]: both ends seat on the ring at 10 deg (the case's header)
e = 0.006009199;   // pivot to the minor end (0.3 L)
t = 0.001;         // thickness
Rectangle(1) = {-t/2, -(L - e), 0, t, L};
