#pragma once
// The checks a converged step on a moving mesh must pass before it is accepted (shared by
// the rigid-body and flexible-leaflet problems); each failure cuts the step.

#include "physics/contact_set.hpp"
#include "solver/transient_problem.hpp"

#include <functional>

namespace valvefsi::solver {

// Newton's verdict, then: no contact point moved more than (search_distance − g_min)/2 from
// where the step's candidate pairs were chosen (`contact` may be null: no contact); and the
// mesh at the step's solution is valid at every node. The assembly checks det J at the
// quadrature points only; a curved cell can fold at a corner or mid-edge node between them (a
// body moving further in one step than the prediction the remesh check used). Such a step is
// cut: the shorter step stays on a valid mesh, and the next step's prediction then asks for
// the remesh. `quality()` is the mesh's quality at the step's solution, stored in `quality`
// (NaN when not evaluated).
StepCheck check_moving_mesh_step(const fem::NewtonReport& report, const physics::ContactSet* contact,
                                 const Eigen::VectorXd& x, const std::function<double()>& quality, double& q);

}  // namespace valvefsi::solver
