// [mesh.bileaflet_channel] and the [body] of a bileaflet case: the planar ATS Open Pivot
// valve (REFERENCE.md §5) with two rigid leaflets on URDF revolute joints (cases/KEYS.md).
#include "apps/case/case_keys.hpp"
#include "apps/case/case_sections.hpp"
#include "apps/case/key_table.hpp"

#include "physics/rigid_joint.hpp"

#include <cmath>
#include <numbers>

namespace valvefsi::cases::detail {

void fill_bileaflet_from_joints(const Scope& s, const physics::RigidJoint& up, const physics::RigidJoint& lo,
                                const std::filesystem::path& urdf, BileafletChannelParams& g) {
  for (const auto* j : {&up, &lo}) {
    const std::string where = urdf.string() + ": joint " + quote(j->name);
    if (j->type != physics::RigidJoint::Type::Revolute) s.fail("joints", where + " is prismatic; a leaflet needs a pivot");
    if (std::abs(j->origin[0] - g.upstream_length) > 1e-9)
      s.fail("joints", where + ": the pivot must lie on the valve plane x = upstream_length = " + fmt(g.upstream_length) +
                           " m, it is at x = " + fmt(j->origin[0]));
  }
  if (std::abs(up.origin[1] + lo.origin[1]) > 1e-9 || !(up.origin[1] > 0))
    s.fail("joints", urdf.string() + ": the pivots must be mirror images about y = 0, the upper one above: (" +
                         fmt(up.origin[0]) + ", " + fmt(up.origin[1]) + ") and (" + fmt(lo.origin[0]) + ", " +
                         fmt(lo.origin[1]) + ")");
  if (std::abs(up.box[0] - lo.box[0]) > 1e-12 || std::abs(up.box[1] - lo.box[1]) > 1e-12 ||
      std::abs(up.box_offset - lo.box_offset) > 1e-12)
    s.fail("joints", urdf.string() + ": the two leaflets' collision boxes must be the same");
  // The box spans along the link's −y from box_offset − c/2 to box_offset + c/2: the outer
  // edge is e = c/2 − box_offset from the pivot.
  g.leaflet_chord = up.box[0], g.leaflet_thickness = up.box[1], g.pivot_offset = up.box[0] / 2 - up.box_offset;
  g.pivot_y = up.origin[1];
  if (!(g.pivot_offset >= 0 && g.pivot_offset < g.leaflet_chord))
    s.fail("joints", urdf.string() + ": the pivot must lie on the leaflet (box centre within c/2 of the joint)");
  // θ (physics/rigid_joint.hpp) against φ from the valve plane: upper θ = φ, lower θ = π − φ.
  g.phi_upper = up.initial, g.phi_lower = std::numbers::pi - lo.initial;
}

}  // namespace valvefsi::cases::detail
