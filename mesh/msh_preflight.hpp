#pragma once
// A look at a MSH file before Gmsh reads it, for the counts Gmsh trusts. Gmsh 4.8 sizes arrays
// from the counts a file declares before it reads what they count, and zero-fills some: a
// 100-byte MSH 4.1 file declaring 2e8 nodes took 4.7 GB and 29 s to refuse, one declaring 2e9
// more memory than the machine has (found by tests/fuzz). Every such count is compared with the
// bytes the file has left (each thing counted takes at least one byte), walking the sections
// the way Gmsh's readers do: $Nodes and $Elements (MSH 4, ASCII and binary), $Entities (MSH 4
// binary) and $Elements (MSH 2, ASCII and binary); and the dimension of each MSH 4 physical
// name and the node tags of elements, which Gmsh uses as indices unchecked. Sections ValveFSI
// has no use for and whose counts Gmsh trusts too (partitions, periodic links, ghost cells,
// parametrizations, post-processing data) are refused. Where a section's layout cannot be
// followed any further (a malformed number) the walk stops there: Gmsh's reader fails at the
// same place.

#include <string>
#include <string_view>

namespace valvefsi::mesh {

// "" if the file's counts fit in it, else the reason, e.g. "$Nodes declares 2000000000 nodes
// in 60 bytes" or "section $Periodic is not supported".
std::string msh_count_problem(std::string_view file);

}  // namespace valvefsi::mesh
