#pragma once
// After a remesh, the velocity carried to the new mesh (interpolated or L2-projected) is not
// discretely divergence-free there; the first solve removes its divergent part through a
// pressure impulse. This makes it divergence-free at the transfer instead: the velocity
// nearest to u0 in L2,
//   min ½ (u − u0)ᵀ M (u − u0)  subject to  ∫ q ∇·u dΩ = 0 for every P1 pressure q,
// with u kept equal to u0 on the boundary nodes of every facet group but the open ones (the
// outlet, where the solve imposes no velocity). One saddle-point solve on the new mesh.
// (Measured on the TU/e case, validation/README.md: it does not raise BDF2's observed order
// through remeshes, so the divergent part was not what limited it.)

#include "physics/taylor_hood_space.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace valvefsi::physics {

struct DivergenceFreeReport {
  double divergence_before = 0, divergence_after = 0;  // ‖B u‖ of the field given and returned
  double change = 0;                                   // max |u − u0| [m/s]
};

// Replaces the velocity of x (on `space`) by its divergence-free projection; the pressure is
// left as it is.
DivergenceFreeReport make_divergence_free(const TaylorHoodSpace& space, Eigen::VectorXd& x,
                                          const std::vector<std::string>& open_groups);

}  // namespace valvefsi::physics
