#pragma once
// What a valve run samples after every step for its history and the haemodynamic indices,
// and the inlet nodes that carry its inflow.

#include "mesh/mesh.hpp"
#include "physics/flow_functionals.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace valvefsi::physics {

// The pressure at each probe, p0 − p1 (NaN without two), the flow into the inlet and u_x at
// the orifice point. The probes are located on the current (moved) mesh.
struct ValveProbes {
  std::vector<double> pressures;
  double pressure_drop = NAN, flow_in = 0, orifice_velocity = 0;
};

ValveProbes sample_valve_probes(const TaylorHoodSpace& space, const Eigen::VectorXd& x,
                                const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& orifice,
                                const BoundaryFlowRate& inlet);

// The nodes of `inlet` that carry the inflow: not on a body and not on a no-slip wall.
std::vector<int> free_inlet_nodes(const mesh::Mesh& m, const std::string& inlet, const std::vector<int>& body_nodes,
                                  const std::vector<std::string>& walls);

// A cheap checksum of the node positions (a restart checks it names the same mesh).
double mesh_fingerprint(const mesh::Mesh& m);

}  // namespace valvefsi::physics
