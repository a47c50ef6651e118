#pragma once
// What Gmsh reads from a .msh file but a fluid domain cannot be, checked when a mesh is read
// (mesh/msh_reader.cpp): without these a tangled mesh, a mesh with a hole, a duplicated
// triangle or a stray tetrahedron all ran to "completed".

#include "mesh/mesh.hpp"

#include <string>

namespace valvefsi::mesh {

// Throws std::runtime_error "WHAT: ..." (one line, naming the first offending cell or edge
// with its nodes' coordinates) unless the cells (counter-clockwise, as Mesh keeps them) tile
// a domain once:
//  * no two cells have the same three vertices;
//  * every edge belongs to one or two cells, and two cells that share an edge lie on its two
//    sides (they run through it in opposite directions); a fold or a tangle, a node moved
//    across its neighbours, breaks this;
//  * every boundary edge (of one cell) is on a facet of a physical group: an unnamed one is a
//    hole or a boundary the case cannot give a condition;
//  * the boundary is closed and simple: two boundary edges at each of its nodes, and no two of
//    them cross or overlap.
// With every interior edge run through in opposite directions, the cells' areas sum to the
// area the boundary encloses (the interior edges cancel); with a simple boundary that is the
// domain's area, so the cells cover it once: no overlaps.
void check_mesh_topology(const Mesh& m, const std::string& what);

// Throws std::runtime_error "WHAT: element E is a TYPE (nodes ...); a 2D case takes triangles
// (and their boundary lines) only" if Gmsh's current model holds 3D elements. Needs a live
// GmshSession with the file merged.
void check_no_volume_elements(const std::string& what);

}  // namespace valvefsi::mesh
