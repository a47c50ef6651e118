#pragma once
// The parts of a rigid-bodies problem that are rebuilt with every mesh (internal to
// solver/rigid_bodies_*.cpp).

#include "physics/contact_walls.hpp"
#include "physics/flow_functionals.hpp"
#include "solver/rigid_bodies_problem.hpp"

#include <memory>
#include <vector>

namespace valvefsi::solver {

// The leaflets' contact: its walls are the mesh's facets, so it is rebuilt with every mesh.
struct LeafletsContact {
  std::vector<physics::RigidLeafletSurface> surfaces;
  physics::ContactSet set;
  LeafletsContact(const RigidBodiesSetup::Contact& c, const RigidBodiesSetup& s, physics::HingedDiscretisation& d)
      : set(c.settings) {
    for (std::size_t k = 0; k < c.shapes.size(); ++k) {
      physics::RigidLeafletShape shape = c.shapes[k];
      shape.hinge = s.setup.bodies[k].hinge, shape.angle_index = d.hinged().angle_dof(int(k));
      surfaces.emplace_back(shape);
    }
    for (const auto& group : c.groups)
      for (auto& w : physics::wall_polylines(d.mesh(), group)) set.add_wall(std::move(w));
    for (const auto& surface : surfaces) set.add_surface(&surface);
  }
};

struct RigidBodiesProblem::MeshParts {
  std::vector<int> inlet;  // the inlet nodes that carry the inflow
  std::unique_ptr<physics::BoundaryFlowRate> inflow_rate;
  std::unique_ptr<physics::WallShearStress> shear;  // of the one leaflet, if it has a length
  std::unique_ptr<LeafletsContact> contact;
};

}  // namespace valvefsi::solver
