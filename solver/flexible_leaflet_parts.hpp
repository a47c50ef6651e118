#pragma once
// The parts of a flexible-leaflet problem that are rebuilt with every mesh (internal to
// solver/flexible_leaflet_*.cpp).

#include "physics/contact_walls.hpp"
#include "physics/flow_functionals.hpp"
#include "solver/flexible_leaflet_problem.hpp"

#include <memory>
#include <vector>

namespace valvefsi::solver {

// The leaflet's contact with the walls: its walls are the mesh's facets and its surface the
// mesh's beam, so it is rebuilt with every mesh.
struct LeafletContact {
  physics::BeamLeafletSurface surface;
  physics::ContactSet set;
  LeafletContact(physics::FlexibleDiscretisation& d, const physics::ContactSettings& s, const std::string& group)
      : surface(d.beam()), set(s) {
    for (auto& w : physics::wall_polylines(d.mesh(), group)) set.add_wall(std::move(w));
    set.add_surface(&surface);
  }
};

struct FlexibleLeafletProblem::MeshParts {
  std::vector<int> inlet;
  std::unique_ptr<physics::BoundaryFlowRate> inflow_rate;
  std::unique_ptr<physics::WallShearStress> shear;
  std::unique_ptr<LeafletContact> contact;
};

}  // namespace valvefsi::solver
