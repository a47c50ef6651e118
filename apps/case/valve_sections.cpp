// [body], [mesh_motion], [coupling], [beam] and [contact]: the rules between their keys (the
// keys: body_keys.cpp, coupling_keys.cpp) and the leaflet's geometry from its URDF joint.
#include "apps/case/case_keys.hpp"
#include "apps/case/case_sections.hpp"
#include "apps/case/key_table.hpp"

#include "physics/rigid_joint.hpp"

#include <cmath>
#include <cstdio>

namespace valvefsi::cases::detail {

namespace {

// alpha, beta and gamma are given with integrator = "family" and only then: a preset sets them
// (read_table has read them, or rejected them with another integrator).
void check_family(const Scope& s, const BodyConfig& b) {
  if (b.integrator != BodyConfig::Integrator::Family) return;
  std::string word;
  s.string("integrator", word);
  for (std::string_view k : {"alpha", "beta", "gamma"}) {
    if (word == "family" && !s.has(k)) s.fail(k, "required with integrator = \"family\" (eq. VII.11)");
    if (word != "family" && s.has(k)) s.fail(k, "not with the preset integrator = " + quote(word) + " (use \"family\")");
  }
}

// The leaflet of a valve_channel mesh from its revolute joint; checks that it fits in the
// channel at its initial and closed angles.
void fill_leaflet_from_joint(const Scope& s, const physics::RigidJoint& j, const BodyConfig& b, ValveChannelParams& g) {
  if (j.type != physics::RigidJoint::Type::Revolute)
    s.fail("joint", "joint " + quote(b.joint) + " of " + b.urdf.string() + " is prismatic; a leaflet needs a revolute hinge");
  if (std::abs(j.box_offset - 0.5 * j.box[0]) > 1e-9 * j.box[0])
    s.fail("urdf", b.urdf.string() + ": link " + quote(j.child) + ": the collision box must span from the hinge to the "
                   "tip (centre at length/2 along -y) for a valve_channel leaflet");
  g.leaflet_length = b.geometric_length > 0 ? b.geometric_length : j.box[0];
  g.leaflet_thickness = j.box[1];
  g.hinge_x = j.origin[0];
  g.hinge_offset = g.channel_height - j.origin[1];
  g.theta = j.initial;
  if (g.hinge_offset < -1e-12 || j.origin[0] <= 0 || j.origin[0] >= g.inflow_length + 2 * g.sinus_radius)
    s.fail("urdf", b.urdf.string() + ": joint " + quote(b.joint) + ": the hinge (" + fmt(j.origin[0]) + ", " +
                   fmt(j.origin[1]) + ") must lie on or below the top wall y = channel_height = " +
                   fmt(g.channel_height) + ", over the channel");
  g.hinge_offset = std::max(0.0, g.hinge_offset);
  // A leaflet that does not fit cannot be meshed: say so here, naming the cause.
  for (double theta : {j.lower, j.initial}) {
    ValveChannelParams at = g;
    at.theta = theta;
    const double gap = mesh::leaflet_wall_gap(at);
    char gap_text[32];
    std::snprintf(gap_text, sizeof gap_text, "%.3g", gap);
    if (gap < g.min_gap)
      s.fail(b.geometric_length > 0 ? "geometric_length" : "urdf",
             "a leaflet of length " + fmt(g.leaflet_length) + " m at " + fmt(theta) + " rad (" +
                 fmt(std::round(theta * 180 / M_PI * 100) / 100) + " deg) leaves a gap of " + gap_text +
                 " m to the walls, below mesh.valve_channel.min_gap = " + fmt(g.min_gap) +
                 " m (a 22 mm leaflet at 22 deg pokes through a 20 mm channel: see REFERENCE.md §3)");
  }
}

// The URDF joint `name`; a joint the file does not have is the fault of `key`, any other
// problem of body.urdf.
physics::RigidJoint joint_named(const Scope& s, const BodyConfig& b, const std::string& name, const char* key) {
  try {
    return physics::read_joint(b.urdf, name);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    s.fail(what.find("no joint named") != std::string::npos ? key : "urdf", what);
  }
}

// A body of a geometry mesh: its shape file (or box) from the URDF, placed at the joint's initial angle,
// its outline the group `group`.
mesh::PlacedBody placed_shape(const Scope& s, const char* key, const physics::RigidJoint& j, const BodyConfig& b,
                              const std::string& group) {
  if (j.type != physics::RigidJoint::Type::Revolute)
    s.fail(key, "joint " + quote(j.name) + " of " + b.urdf.string() +
                    " is prismatic; a geometry mesh takes hinged bodies for now");
  // A shape file, or the URDF's <box> primitive (physics/rigid_joint.hpp: along the link's −y).
  mesh::PlacedBody body;
  body.shape = j.shape, body.group = group;
  if (j.shape.empty()) body.box = j.box, body.box_offset = j.box_offset;
  body.shape_offset = j.shape_offset, body.shape_yaw = j.shape_yaw;
  body.origin = j.origin, body.angle = j.initial;
  return body;
}

// The bodies of a geometry mesh that close on contact: one per joint, named after its link.
void place_shapes_from_joints(const Scope& s, const BodyConfig& b, CaseConfig& c) {
  c.mesh.geometry.bodies.clear();
  for (const auto& name : b.joints) {
    const physics::RigidJoint j = joint_named(s, b, name, "joints");
    c.mesh.geometry.bodies.push_back(placed_shape(s, "joints", j, b, j.child));
  }
}

}  // namespace

void read_body(const Scope& top, CaseConfig& c) {
  auto bs = top.sub("body");
  const bool valve = c.mesh.source == MeshSource::ValveChannel;
  const bool block = c.mesh.source == MeshSource::BlockChannel;
  const bool bileaflet = c.mesh.source == MeshSource::BileafletChannel;
  const bool geometry = c.mesh.source == MeshSource::Geometry;
  if (!bs) {
    if (valve) top.fail("body", "required table [body] is missing: a valve_channel mesh needs the leaflet's URDF");
    if (block) top.fail("body", "required table [body] is missing: a block_channel mesh needs the block's URDF");
    if (bileaflet) top.fail("body", "required table [body] is missing: a bileaflet_channel mesh needs the leaflets' URDF");
    return;
  }
  const Scope& s = *bs;
  if (!valve && !block && !bileaflet && !geometry)
    s.fail("urdf", "a [body] needs mesh.source = \"valve_channel\", \"block_channel\", \"bileaflet_channel\" or "
                   "\"geometry\" (the meshes with a moving body)");
  BodyConfig& b = c.body;
  b.present = true;
  const std::string surface = block ? "block" : "leaflet";
  b.surface = surface;  // the mesh's; a case that names another is rejected below
  read_table(s, kBodyTable, b, c);
  if (geometry && !b.joints.empty()) return place_shapes_from_joints(s, b, c);
  if (bileaflet) {
    if (b.joints.empty())
      s.fail("joints", "required: the upper and the lower leaflet's joint names, joints = [\"upper\", \"lower\"]");
    b.surface = "leaflet_upper";
    const physics::RigidJoint up = joint_named(s, b, b.joints[0], "joints"), lo = joint_named(s, b, b.joints[1], "joints");
    fill_bileaflet_from_joints(s, up, lo, b.urdf, c.mesh.bileaflet_channel);
    return;
  }
  if (b.surface != surface && !geometry)
    s.fail("surface", "the " + std::string(block ? "block_channel" : "valve_channel") + " mesh's body surface is " +
                          quote(surface) + ", got " + quote(b.surface));
  check_family(s, b);

  const physics::RigidJoint j = joint_named(s, b, b.joint, "joint");
  if (block) {
    fill_block_from_joint(s, j, b.urdf, c.mesh.block_channel);
    return;
  }
  if (geometry) {
    c.mesh.geometry.bodies = {placed_shape(s, "joint", j, b, b.surface)};
    return;
  }
  fill_leaflet_from_joint(s, j, b, c.mesh.valve_channel);
}

void read_mesh_motion(const Scope& top, CaseConfig& c) {
  auto ms = top.sub("mesh_motion");
  if (!ms) return;
  if (!c.body.present) ms->fail("model", "[mesh_motion] is only allowed with a moving [body]");
  read_table(*ms, kMeshMotionTable, c.mesh_motion, c);
}

void read_coupling(const Scope& top, CaseConfig& c) {
  CouplingConfig& k = c.coupling;
  if (auto cs = top.sub("coupling")) {
    if (!c.body.present) cs->fail("mode", "[coupling] is only allowed with a moving [body]");
    // "monolithic" is accepted: the case.toml a run writes says so, and must read back.
    read_table(*cs, kCouplingTable, k, c);
  }
  if (c.body.present && c.body.integrator == BodyConfig::Integrator::Family && c.body.alpha == 0 &&
      k.mode == CouplingConfig::Mode::Monolithic)
    top.fail("body", "integrator with alpha = 0 (the explicit scheme) has no implicit form: it needs a partitioned "
                     "[coupling] mode (\"explicit\", \"relaxed\" or \"derivative\")");
}

void read_beam(const Scope& top, CaseConfig& c) {
  auto bs = top.sub("beam");
  if (!bs) return;
  if (!c.body.present || c.mesh.source != MeshSource::ValveChannel)
    bs->fail("segments", "[beam] needs a [body] leaflet on a valve_channel mesh (its URDF gives hinge, length, mass)");
  c.beam.present = true;
  read_table(*bs, kBeamTable, c.beam, c);
  if (c.body.integrator != BodyConfig::Integrator::TimeScheme)
    top.fail("body", "integrator: a [beam] leaflet is integrated with the fluid's time scheme (\"time_scheme\")");
  if (c.coupling.mode != CouplingConfig::Mode::Monolithic)
    top.fail("coupling", "mode: a [beam] leaflet is solved monolithically only");
}

void read_contact(const Scope& top, CaseConfig& c) {
  auto cs = top.sub("contact");
  if (!cs) return;
  const Scope& s = *cs;
  const bool bileaflet = c.mesh.source == MeshSource::BileafletChannel;
  if (!c.beam.present && !contact_bodies(c))
    s.fail("min_gap", "[contact] is for [beam] leaflets and the bileaflet valve; a rigid leaflet stops at its URDF "
                      "joint limits");
  ContactConfig& k = c.contact;
  k.present = true;
  read_table(s, kContactTable, k, c);
  const bool geometry = c.mesh.source == MeshSource::Geometry;
  const double mesh_gap = bileaflet  ? c.mesh.bileaflet_channel.min_gap
                          : geometry ? c.mesh.geometry.min_gap
                                     : c.mesh.valve_channel.min_gap;
  const std::string table = bileaflet ? "bileaflet_channel" : geometry ? "geometry" : "valve_channel";
  if (k.min_gap < mesh_gap)
    s.fail("min_gap", "must be at least mesh." + table + ".min_gap = " + fmt(mesh_gap) +
                          " m (a remesh needs that gap), got " + fmt(k.min_gap));
  if (k.search_distance <= 2 * k.min_gap)
    s.fail("search_distance", "must exceed 2 min_gap = " + fmt(2 * k.min_gap) + " m, got " + fmt(k.search_distance));
}

}  // namespace valvefsi::cases::detail
