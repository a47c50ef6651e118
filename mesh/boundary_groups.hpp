#pragma once
// The lookups of a mesh's boundary groups, for the 2D Mesh and the 3D TetMesh alike (both hold
// facets, facet_group and group_tags).

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace valvefsi::mesh {

// Tag of a named boundary; throws std::out_of_range naming the group and the ones there are.
template <class M>
int group_tag(const M& m, const std::string& name) {
  auto it = m.group_tags.find(name);
  if (it == m.group_tags.end()) {
    std::string known;
    for (const auto& [n, t] : m.group_tags) known += (known.empty() ? "" : ", ") + n;
    throw std::out_of_range("mesh has no boundary named '" + name + "' (it has: " + known + ")");
  }
  return it->second;
}

// The nodes on the facets of one group, sorted, unique.
template <class M>
std::vector<int> group_nodes(const M& m, int tag) {
  std::vector<int> out;
  for (std::size_t f = 0; f < m.facets.size(); ++f)
    if (m.facet_group[f] == tag) out.insert(out.end(), m.facets[f].begin(), m.facets[f].end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace valvefsi::mesh
