#include "mesh/mesh.hpp"

#include "mesh/boundary_groups.hpp"

namespace valvefsi::mesh {

int Mesh::tag(const std::string& name) const { return group_tag(*this, name); }

std::vector<int> Mesh::nodes_on(int t) const { return group_nodes(*this, t); }

}  // namespace valvefsi::mesh
