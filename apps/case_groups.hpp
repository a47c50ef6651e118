#pragma once
// A case's boundaries against its mesh's physical groups, for triangles or tetrahedra: each
// [boundary.NAME] names a group of the mesh, and each group with nodes has its condition
// (`named`: the case's boundaries and the bodies' surfaces). CaseError naming the key.

#include "apps/case/case_config.hpp"

#include <set>
#include <string>

namespace valvefsi::app {

template <class Mesh>
void require_case_groups(const cases::CaseConfig& config, const Mesh& m) {
  for (const auto& b : config.boundaries)
    if (!m.group_tags.count(b.name)) {
      std::string known;
      for (const auto& [n, t] : m.group_tags) known += (known.empty() ? "" : ", ") + n;
      throw cases::CaseError(config.file.string(), "boundary." + b.name,
                             "the mesh has no boundary of that name (it has: " + known + ")");
    }
}

template <class Mesh>
void require_conditions(const cases::CaseConfig& config, const Mesh& m, const std::set<std::string>& named) {
  for (const auto& [name, tag] : m.group_tags)
    if (!named.count(name) && !m.nodes_on(tag).empty())
      throw cases::CaseError(config.file.string(), "boundary",
                             "mesh boundary '" + name + "' has no [boundary." + name + "] condition");
}

}  // namespace valvefsi::app
