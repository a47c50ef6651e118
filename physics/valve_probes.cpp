#include "physics/valve_probes.hpp"

#include "mesh/point_locator.hpp"

#include <set>

namespace valvefsi::physics {

ValveProbes sample_valve_probes(const TaylorHoodSpace& space, const Eigen::VectorXd& x,
                                const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& orifice,
                                const BoundaryFlowRate& inlet) {
  ValveProbes v;
  const mesh::PointLocator locator(space.mesh());
  for (const auto& pt : points) v.pressures.push_back(pressure_at(space, x, locator.nearest(pt)));
  if (v.pressures.size() >= 2) v.pressure_drop = v.pressures[0] - v.pressures[1];
  v.flow_in = -inlet(x);  // ∫ u·n is outward
  v.orifice_velocity = velocity_at(space, x, locator.nearest(orifice))[0];
  return v;
}

std::vector<int> free_inlet_nodes(const mesh::Mesh& m, const std::string& inlet, const std::vector<int>& body_nodes,
                                  const std::vector<std::string>& walls) {
  std::set<int> taken(body_nodes.begin(), body_nodes.end());
  for (const auto& g : walls)
    for (int node : m.nodes_on(m.tag(g))) taken.insert(node);
  std::vector<int> free;
  for (int node : m.nodes_on(m.tag(inlet)))
    if (!taken.count(node)) free.push_back(node);
  return free;
}

double mesh_fingerprint(const mesh::Mesh& m) {
  double f = 0;
  for (const auto& n : m.nodes) f += n[0] + 0.5 * n[1];
  return f;
}

}  // namespace valvefsi::physics
