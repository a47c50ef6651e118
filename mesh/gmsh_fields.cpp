#include "mesh/gmsh_fields.hpp"

#include <gmsh.h>

#include <cstdio>
#include <stdexcept>

namespace valvefsi::mesh {

int threshold_field(int in, double size_min, double size_max, double dist_min, double dist_max) {
  namespace field = gmsh::model::mesh::field;
  const int thr = field::add("Threshold");
  field::setNumber(thr, "InField", in);
  field::setNumber(thr, "SizeMin", size_min);
  field::setNumber(thr, "SizeMax", size_max);
  field::setNumber(thr, "DistMin", dist_min);
  field::setNumber(thr, "DistMax", dist_max);
  return thr;
}

int distance_to_point_field(const Eigen::Vector2d& p) {
  namespace field = gmsh::model::mesh::field;
  const int f = field::add("MathEval");
  char expr[160];
  std::snprintf(expr, sizeof expr, "Sqrt((x-(%.17g))^2+(y-(%.17g))^2)", p.x(), p.y());
  field::setString(f, "F", expr);
  return f;
}

void add_physical_groups(const std::string& what, const std::vector<std::pair<int, const char*>>& names,
                         const std::map<int, std::vector<int>>& curves, int fluid_surface, int fluid_tag) {
  for (const auto& [tag, name] : names) {
    const auto it = curves.find(tag);
    if (it == curves.end() || it->second.empty()) throw std::runtime_error(what + ": no curve for " + name);
    gmsh::model::addPhysicalGroup(1, it->second, tag);
    gmsh::model::setPhysicalName(1, tag, name);
  }
  gmsh::model::addPhysicalGroup(2, {fluid_surface}, fluid_tag);
  gmsh::model::setPhysicalName(2, fluid_tag, "fluid");
}

}  // namespace valvefsi::mesh
