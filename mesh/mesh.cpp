#include "mesh/mesh.hpp"

#include <algorithm>
#include <stdexcept>

namespace valvefsi::mesh {

int Mesh::tag(const std::string& name) const {
  auto it = group_tags.find(name);
  if (it == group_tags.end()) {
    std::string known;
    for (const auto& [n, t] : group_tags) known += (known.empty() ? "" : ", ") + n;
    throw std::out_of_range("mesh has no boundary named '" + name + "' (it has: " + known + ")");
  }
  return it->second;
}

std::vector<int> Mesh::nodes_on(int t) const {
  std::vector<int> out;
  for (std::size_t f = 0; f < facets.size(); ++f)
    if (facet_group[f] == t) out.insert(out.end(), facets[f].begin(), facets[f].end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace valvefsi::mesh
