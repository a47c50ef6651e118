#include "apps/case/valve_sections.hpp"

#include "physics/rigid_joint.hpp"

#include <cmath>
#include <cstdio>

namespace valvefsi::cases::detail {

void read_valve_channel(const Scope& s, ValveChannelParams& g) {
  const std::string from_body = "comes from the [body] URDF (its collision box, joint origin and "
                                "valvefsi_initial), not from [mesh.valve_channel]";
  s.only({"channel_height", "inflow_length", "outflow_length", "sinus_radius", "transition_radius", "min_gap",
          "h_far", "h_leaflet", "h_gap", "h_sinus", "refine_distance"},
         {},
         {{"leaflet_length", from_body + " (set body.geometric_length to mesh another length)"},
          {"leaflet_thickness", from_body},
          {"hinge_x", from_body},
          {"hinge_offset", from_body},
          {"theta", from_body}});
  positive(s, "channel_height", g.channel_height, "m");
  positive(s, "inflow_length", g.inflow_length, "m");
  positive(s, "outflow_length", g.outflow_length, "m");
  positive(s, "sinus_radius", g.sinus_radius, "m");
  positive(s, "transition_radius", g.transition_radius, "m");
  positive(s, "min_gap", g.min_gap, "m");
  positive(s, "h_far", g.h_far, "m");
  positive(s, "h_leaflet", g.h_leaflet, "m");
  positive(s, "h_gap", g.h_gap, "m");
  positive(s, "h_sinus", g.h_sinus, "m");
  positive(s, "refine_distance", g.refine_distance, "m");
}

namespace {

// Named members of the (α, β, γ) family (REFERENCE.md §2, Table VII.3).
struct FamilyPreset {
  std::string_view name;
  double alpha, beta, gamma;
};
constexpr FamilyPreset kFamilyPresets[] = {
    {"backward_euler", 1, 1, 0},     {"newmark_trapezoidal", 0.25, 0.5, 0.25},
    {"newmark_implicit", 0.5, 1, 0}, {"newmark_damped", 0.4, 0.6, 0.1},
    {"explicit", 0, 0, 0},  // Table VII.1: partitioned only (see read_coupling)
};

void read_body_integrator(const Scope& s, BodyConfig& b) {
  std::string name = "time_scheme";
  s.string("integrator", name);
  const bool custom = name == "family";
  if (name == "time_scheme") {
    for (std::string_view k : {"alpha", "beta", "gamma"})
      if (s.has(k)) s.fail(k, "only with integrator = \"family\"");
    b.integrator = BodyConfig::Integrator::TimeScheme;
    return;
  }
  b.integrator = BodyConfig::Integrator::Family;
  if (custom) {
    for (std::string_view k : {"alpha", "beta", "gamma"})
      if (!s.has(k)) s.fail(k, "required with integrator = \"family\" (eq. VII.11)");
    s.number("alpha", b.alpha, ""), s.number("beta", b.beta, ""), s.number("gamma", b.gamma, "");
    if (!(b.alpha >= 0)) s.fail("alpha", "must be >= 0, got " + fmt(b.alpha));
    return;
  }
  for (const auto& p : kFamilyPresets)
    if (p.name == name) {
      for (std::string_view k : {"alpha", "beta", "gamma"})
        if (s.has(k)) s.fail(k, "not with the preset integrator = " + quote(name) + " (use \"family\")");
      b.alpha = p.alpha, b.beta = p.beta, b.gamma = p.gamma;
      return;
    }
  s.fail("integrator", "unknown value " + quote(name) + "; allowed: \"time_scheme\", \"family\", \"backward_euler\", "
                       "\"newmark_trapezoidal\", \"newmark_implicit\", \"newmark_damped\", \"explicit\"");
}

}  // namespace

void read_body(const Scope& top, const std::filesystem::path& case_file, CaseConfig& c) {
  auto bs = top.sub("body");
  const bool valve = c.mesh.source == MeshSource::ValveChannel;
  const bool block = c.mesh.source == MeshSource::BlockChannel;
  const bool bileaflet = c.mesh.source == MeshSource::BileafletChannel;
  if (!bs) {
    if (valve) top.fail("body", "required table [body] is missing: a valve_channel mesh needs the leaflet's URDF");
    if (block) top.fail("body", "required table [body] is missing: a block_channel mesh needs the block's URDF");
    if (bileaflet) top.fail("body", "required table [body] is missing: a bileaflet_channel mesh needs the leaflets' URDF");
    return;
  }
  const Scope& s = *bs;
  if (!valve && !block && !bileaflet)
    s.fail("urdf", "a [body] needs mesh.source = \"valve_channel\", \"block_channel\" or \"bileaflet_channel\" (the "
                   "meshes with a moving body)");
  if (bileaflet)
    s.only({"urdf", "joints"}, {},
           {{"joint", "a bileaflet valve has two: joints = [\"upper\", \"lower\"]"},
            {"surface", "the bileaflet_channel mesh's surfaces are \"leaflet_upper\" and \"leaflet_lower\""},
            {"geometric_length", "only for a valve_channel leaflet"},
            {"integrator", "the leaflets are integrated with the fluid's time scheme"}});
  else
    s.only({"urdf", "joint", "surface", "geometric_length", "integrator", "alpha", "beta", "gamma"});
  BodyConfig& b = c.body;
  b.present = true;
  std::string f;
  if (!s.string("urdf", f)) s.fail("urdf", "required key is missing (the URDF file of the body's joint)");
  if (f.empty()) s.fail("urdf", "must not be empty");
  std::filesystem::path p(f);
  if (p.is_relative()) p = case_file.parent_path() / p;
  b.urdf = std::filesystem::absolute(p).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(b.urdf, ec))
    s.fail("urdf", "URDF file not found: " + b.urdf.string() + " (relative paths are taken from the case file's folder)");
  if (bileaflet) {
    if (!s.strings("joints", b.joints) || b.joints.size() != 2)
      s.fail("joints", "required: the upper and the lower leaflet's joint names, joints = [\"upper\", \"lower\"]");
    b.surface = "leaflet_upper";
    physics::RigidJoint up, lo;
    try {
      up = physics::read_joint(b.urdf, b.joints[0]);
      lo = physics::read_joint(b.urdf, b.joints[1]);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      s.fail(what.find("no joint named") != std::string::npos ? "joints" : "urdf", what);
    }
    fill_bileaflet_from_joints(s, up, lo, b.urdf, c.mesh.bileaflet_channel);
    return;
  }
  if (!s.string("joint", b.joint)) s.fail("joint", "required key is missing (the name of the URDF joint)");
  const std::string surface = block ? "block" : "leaflet";
  b.surface = surface;
  s.string("surface", b.surface);
  if (b.surface != surface)
    s.fail("surface", "the " + std::string(block ? "block_channel" : "valve_channel") + " mesh's body surface is " +
                          quote(surface) + ", got " + quote(b.surface));
  if (block && s.has("geometric_length")) s.fail("geometric_length", "only for a valve_channel leaflet");
  if (s.number("geometric_length", b.geometric_length, "m")) require_positive(s, "geometric_length", b.geometric_length);
  read_body_integrator(s, b);

  physics::RigidJoint j;
  try {
    j = physics::read_joint(b.urdf, b.joint);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    s.fail(what.find("no joint named") != std::string::npos ? "joint" : "urdf", what);
  }
  if (block) {
    fill_block_from_joint(s, j, b.urdf, c.mesh.block_channel);
    return;
  }
  if (j.type != physics::RigidJoint::Type::Revolute)
    s.fail("joint", "joint " + quote(b.joint) + " of " + b.urdf.string() + " is prismatic; a leaflet needs a revolute hinge");
  if (std::abs(j.box_offset - 0.5 * j.box[0]) > 1e-9 * j.box[0])
    s.fail("urdf", b.urdf.string() + ": link " + quote(j.child) + ": the collision box must span from the hinge to the "
                   "tip (centre at length/2 along -y) for a valve_channel leaflet");
  ValveChannelParams& g = c.mesh.valve_channel;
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

void read_mesh_motion(const Scope& top, CaseConfig& c) {
  auto ms = top.sub("mesh_motion");
  if (!ms) return;
  const Scope& s = *ms;
  if (!c.body.present) s.fail("model", "[mesh_motion] is only allowed with a moving [body]");
  s.only({"model", "stiffening", "poisson_ratio", "remesh_quality"});
  MeshMotionConfig& m = c.mesh_motion;
  s.enumeration("model", m.model, kMotionModels);
  if (s.number("stiffening", m.stiffening, "") && m.stiffening < 0)
    s.fail("stiffening", "must be >= 0, got " + fmt(m.stiffening));
  if (s.number("poisson_ratio", m.poisson_ratio, "") && !(m.poisson_ratio >= 0 && m.poisson_ratio < 0.5))
    s.fail("poisson_ratio", "must be in [0, 0.5), got " + fmt(m.poisson_ratio));
  if (s.number("remesh_quality", m.remesh_quality, "") && !(m.remesh_quality >= 0 && m.remesh_quality < 1))
    s.fail("remesh_quality", "must be in [0, 1) (0: never remesh), got " + fmt(m.remesh_quality));
}

void read_coupling(const Scope& top, CaseConfig& c) {
  CouplingConfig& k = c.coupling;
  if (auto cs = top.sub("coupling")) {
    const Scope& s = *cs;
    if (!c.body.present) s.fail("mode", "[coupling] is only allowed with a moving [body]");
    s.only({"mode", "omega", "delta", "relative_drop", "absolute_tolerance", "max_subiterations"});
    s.enumeration("mode", k.mode, kCouplingModes);
    // "monolithic" is accepted: the case.toml a run writes says so, and must read back.
    if (c.mesh.source == MeshSource::BileafletChannel && k.mode != CouplingConfig::Mode::Monolithic)
      s.fail("mode", "the bileaflet valve is solved monolithically only");
    using M = CouplingConfig::Mode;
    auto only_with = [&](std::string_view key, std::initializer_list<M> modes) {
      if (!s.has(key)) return;
      for (M m : modes)
        if (k.mode == m) return;
      s.fail(key, "not used with mode = " + quote(name_of(k.mode, kCouplingModes)));
    };
    only_with("omega", {M::Relaxed});
    only_with("delta", {M::Derivative});
    for (auto key : {"relative_drop", "absolute_tolerance", "max_subiterations"}) only_with(key, {M::Relaxed, M::Derivative});
    if (s.number("omega", k.omega, "") && !(k.omega > 0 && k.omega <= 1)) s.fail("omega", "must be in (0, 1], got " + fmt(k.omega));
    if (s.number("delta", k.delta, "rad/s2") && !(k.delta > 0)) s.fail("delta", "must be > 0 [rad/s2], got " + fmt(k.delta));
    if (s.number("relative_drop", k.relative_drop, "") && !(k.relative_drop > 0 && k.relative_drop < 1))
      s.fail("relative_drop", "must be in (0, 1), got " + fmt(k.relative_drop));
    if (s.number("absolute_tolerance", k.absolute_tolerance, "N m/m") && !(k.absolute_tolerance >= 0))
      s.fail("absolute_tolerance", "must be >= 0 [N m/m], got " + fmt(k.absolute_tolerance));
    if (s.integer("max_subiterations", k.max_subiterations) && k.max_subiterations < 2)
      s.fail("max_subiterations", "must be >= 2, got " + std::to_string(k.max_subiterations));
  }
  if (c.body.present && c.body.integrator == BodyConfig::Integrator::Family && c.body.alpha == 0 &&
      k.mode == CouplingConfig::Mode::Monolithic)
    top.fail("body", "integrator with alpha = 0 (the explicit scheme) has no implicit form: it needs a partitioned "
                     "[coupling] mode (\"explicit\", \"relaxed\" or \"derivative\")");
}

void read_beam(const Scope& top, CaseConfig& c) {
  auto bs = top.sub("beam");
  if (!bs) return;
  const Scope& s = *bs;
  if (!c.body.present || c.mesh.source != MeshSource::ValveChannel)
    s.fail("segments", "[beam] needs a [body] leaflet on a valve_channel mesh (its URDF gives hinge, length, mass)");
  s.only({"segments", "bending_stiffness", "hinge_stiffness", "rest_angle"});
  BeamConfig& b = c.beam;
  b.present = true;
  if (!s.integer("segments", b.segments)) s.fail("segments", "required key is missing (the number of segments N)");
  if (b.segments < 1 || b.segments > 200) s.fail("segments", "must be in [1, 200], got " + std::to_string(b.segments));
  if (!s.number("bending_stiffness", b.bending_stiffness, "N m2"))
    s.fail("bending_stiffness", "required key is missing (EI per metre of depth, N m^2)");
  require_positive(s, "bending_stiffness", b.bending_stiffness);
  if (!s.number("hinge_stiffness", b.hinge_stiffness, "N m/rad"))
    s.fail("hinge_stiffness", "required key is missing (k_s,hinge per metre of depth, N m/rad)");
  require_positive(s, "hinge_stiffness", b.hinge_stiffness);
  if (double a; s.number("rest_angle", a, "rad")) {
    if (!(std::abs(a) <= 3.2)) s.fail("rest_angle", "must be an angle in radians within [-3.2, 3.2], got " + fmt(a));
    b.rest_angle = a;
  }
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
  if (!c.beam.present && !bileaflet)
    s.fail("min_gap", "[contact] is for [beam] leaflets and the bileaflet valve; a rigid leaflet stops at its URDF "
                      "joint limits");
  s.only({"min_gap", "search_distance", "restitution"});
  ContactConfig& k = c.contact;
  k.present = true;
  if (!s.number("min_gap", k.min_gap, "m")) s.fail("min_gap", "required key is missing (the fluid gap kept open, m)");
  require_positive(s, "min_gap", k.min_gap);
  const double mesh_gap = bileaflet ? c.mesh.bileaflet_channel.min_gap : c.mesh.valve_channel.min_gap;
  const std::string table = bileaflet ? "bileaflet_channel" : "valve_channel";
  if (k.min_gap < mesh_gap)
    s.fail("min_gap", "must be at least mesh." + table + ".min_gap = " + fmt(mesh_gap) +
                          " m (a remesh needs that gap), got " + fmt(k.min_gap));
  positive(s, "search_distance", k.search_distance, "m");
  if (k.search_distance <= 2 * k.min_gap)
    s.fail("search_distance", "must exceed 2 min_gap = " + fmt(2 * k.min_gap) + " m, got " + fmt(k.search_distance));
  if (s.number("restitution", k.restitution, "") && !(k.restitution >= 0 && k.restitution <= 1))
    s.fail("restitution", "must be in [0, 1] (0: inelastic impacts), got " + fmt(k.restitution));
}

namespace {
void num(std::ostream& o, std::string_view key, double v, std::string_view comment = "") {
  o << key << " = " << toml_float(v);
  if (!comment.empty()) o << "  # " << comment;
  o << "\n";
}
}  // namespace

void write_valve_channel(std::ostream& o, const ValveChannelParams& g) {
  o << "\n[mesh.valve_channel]\n";
  num(o, "channel_height", g.channel_height, "m");
  num(o, "inflow_length", g.inflow_length, "m");
  num(o, "outflow_length", g.outflow_length, "m");
  num(o, "sinus_radius", g.sinus_radius, "m");
  num(o, "transition_radius", g.transition_radius, "m");
  num(o, "min_gap", g.min_gap, "m");
  num(o, "h_far", g.h_far, "m");
  num(o, "h_leaflet", g.h_leaflet, "m");
  num(o, "h_gap", g.h_gap, "m");
  num(o, "h_sinus", g.h_sinus, "m");
  num(o, "refine_distance", g.refine_distance, "m");
  o << "# from [body]: leaflet_length = " << fmt(g.leaflet_length) << ", leaflet_thickness = "
    << fmt(g.leaflet_thickness) << ", hinge_x = " << fmt(g.hinge_x.value_or(g.inflow_length))
    << ", hinge_offset = " << fmt(g.hinge_offset) << ", initial theta = " << fmt(g.theta) << "\n";
}

void write_body_sections(std::ostream& o, const CaseConfig& c) {
  if (!c.body.present) return;
  o << "\n[body]\nurdf = " << quote(c.body.urdf.string()) << "\n";
  if (!c.body.joints.empty()) {
    o << "joints = [" << quote(c.body.joints[0]) << ", " << quote(c.body.joints[1]) << "]\n";
  } else {
    o << "joint = " << quote(c.body.joint) << "\nsurface = " << quote(c.body.surface) << "\n";
  }
  if (c.body.geometric_length > 0) num(o, "geometric_length", c.body.geometric_length, "m");
  if (!c.body.joints.empty()) {
    // the leaflets follow the fluid's time scheme
  } else if (c.body.integrator == BodyConfig::Integrator::Family) {
    o << "integrator = \"family\"\n";
    num(o, "alpha", c.body.alpha);
    num(o, "beta", c.body.beta);
    num(o, "gamma", c.body.gamma);
  } else {
    o << "integrator = \"time_scheme\"\n";
  }
  o << "\n[mesh_motion]\nmodel = " << quote(name_of(c.mesh_motion.model, kMotionModels)) << "\n";
  num(o, "stiffening", c.mesh_motion.stiffening);
  num(o, "poisson_ratio", c.mesh_motion.poisson_ratio);
  num(o, "remesh_quality", c.mesh_motion.remesh_quality);
  if (c.beam.present) {
    o << "\n[beam]\nsegments = " << c.beam.segments << "\n";
    num(o, "bending_stiffness", c.beam.bending_stiffness, "N m2");
    num(o, "hinge_stiffness", c.beam.hinge_stiffness, "N m/rad");
    if (c.beam.rest_angle) num(o, "rest_angle", *c.beam.rest_angle, "rad");
  }
  if (c.contact.present) {
    o << "\n[contact]\n";
    num(o, "min_gap", c.contact.min_gap, "m");
    num(o, "search_distance", c.contact.search_distance, "m");
    num(o, "restitution", c.contact.restitution);
  }
  const auto& k = c.coupling;
  o << "\n[coupling]\nmode = " << quote(name_of(k.mode, kCouplingModes)) << "\n";
  if (k.mode == CouplingConfig::Mode::Relaxed) num(o, "omega", k.omega);
  if (k.mode == CouplingConfig::Mode::Derivative) num(o, "delta", k.delta, "rad/s2");
  if (k.mode == CouplingConfig::Mode::Relaxed || k.mode == CouplingConfig::Mode::Derivative) {
    num(o, "relative_drop", k.relative_drop);
    num(o, "absolute_tolerance", k.absolute_tolerance, "N m/m");
    o << "max_subiterations = " << k.max_subiterations << "\n";
  }
}

}  // namespace valvefsi::cases::detail
