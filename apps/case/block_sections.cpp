// The [body] of a block-channel case: the finite-element version of the thesis's 1D gap test
// (ch. VII.2), a block on a prismatic joint (cases/KEYS.md; its keys: mesh_keys.cpp).
#include "apps/case/case_sections.hpp"

#include "physics/rigid_joint.hpp"

#include <cmath>

namespace valvefsi::cases::detail {

void fill_block_from_joint(const Scope& s, const physics::RigidJoint& j, const std::filesystem::path& urdf,
                           BlockChannelParams& g) {
  const std::string where = urdf.string() + ": joint " + quote(j.name);
  if (j.type != physics::RigidJoint::Type::Prismatic)
    s.fail("joint", where + " is revolute; a block_channel block slides on a prismatic joint");
  if (std::abs(j.axis[1]) > 1e-12)
    s.fail("joint", where + ": the slide axis must be along x (the channel), got (" + fmt(j.axis[0]) + ", " +
                        fmt(j.axis[1]) + ")");
  // The box: length along the link's −y is the block's height, "thickness" along x its length.
  if (std::abs(j.box_offset) > 1e-12 * j.box[0])
    s.fail("urdf", where + ": link " + quote(j.child) + ": the block's collision box must be centred on the joint "
                       "origin (xyz = 0 0 0)");
  if (std::abs(j.origin[1] - g.height / 2) > 1e-9 * g.height)
    s.fail("urdf", where + ": the block must sit on the channel's centre line y = height/2 = " + fmt(g.height / 2) +
                       ", its joint origin is at y = " + fmt(j.origin[1]));
  g.block_length = j.box[1];
  g.gap = (g.height - j.box[0]) / 2;
  if (!(g.gap > 0))
    s.fail("urdf", where + ": a block of height " + fmt(j.box[0]) + " m leaves no gap in a channel of height " +
                       fmt(g.height) + " m");
  for (double q : {j.lower, j.upper, j.initial}) {
    const double x = j.origin[0] + q * j.axis[0];
    if (!(x - g.block_length / 2 > 0 && x + g.block_length / 2 < g.length))
      s.fail("urdf", where + ": at s = " + fmt(q) + " m the block (centre x = " + fmt(x) +
                         ") leaves the channel [0, " + fmt(g.length) + "]: narrow the joint limits");
  }
  g.block_x = j.origin[0] + j.initial * j.axis[0];
}

}  // namespace valvefsi::cases::detail
