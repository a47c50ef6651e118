// [mesh.bileaflet_channel] and the [body] of a bileaflet case: the planar ATS Open Pivot
// valve (REFERENCE.md §5) with two rigid leaflets on URDF revolute joints (cases/KEYS.md).
#include "apps/case/valve_sections.hpp"

#include "physics/rigid_joint.hpp"

#include <cmath>
#include <numbers>

namespace valvefsi::cases::detail {

void read_bileaflet_channel(const Scope& s, BileafletChannelParams& g) {
  const std::string from_body = "comes from the [body] joints' URDF (collision boxes, joint origins, "
                                "valvefsi_initial), not from [mesh.bileaflet_channel]";
  s.only({"inlet_diameter", "outlet_diameter", "upstream_length", "downstream_length", "expansion_length",
          "orifice_diameter", "housing_length", "housing_chamfer", "min_gap", "h_far", "h_leaflet", "h_gap",
          "h_housing", "refine_distance"},
         {},
         {{"leaflet_chord", from_body}, {"leaflet_thickness", from_body}, {"pivot_offset", from_body},
          {"pivot_y", from_body}, {"phi_upper", from_body}, {"phi_lower", from_body}});
  positive(s, "inlet_diameter", g.inlet_diameter, "m");
  positive(s, "outlet_diameter", g.outlet_diameter, "m");
  positive(s, "upstream_length", g.upstream_length, "m");
  positive(s, "downstream_length", g.downstream_length, "m");
  positive(s, "expansion_length", g.expansion_length, "m");
  positive(s, "orifice_diameter", g.orifice_diameter, "m");
  positive(s, "housing_length", g.housing_length, "m");
  if (s.number("housing_chamfer", g.housing_chamfer, "m") && g.housing_chamfer < 0)
    s.fail("housing_chamfer", "must be >= 0, got " + fmt(g.housing_chamfer));
  positive(s, "min_gap", g.min_gap, "m");
  positive(s, "h_far", g.h_far, "m");
  positive(s, "h_leaflet", g.h_leaflet, "m");
  positive(s, "h_gap", g.h_gap, "m");
  positive(s, "h_housing", g.h_housing, "m");
  positive(s, "refine_distance", g.refine_distance, "m");
  if (g.outlet_diameter < g.inlet_diameter)
    s.fail("outlet_diameter", "must be >= inlet_diameter (straight or expanding), got " + fmt(g.outlet_diameter));
}

void write_bileaflet_channel(std::ostream& o, const BileafletChannelParams& g) {
  o << "\n[mesh.bileaflet_channel]\n";
  auto num = [&](const char* k, double v) { o << k << " = " << toml_float(v) << "  # m\n"; };
  num("inlet_diameter", g.inlet_diameter), num("outlet_diameter", g.outlet_diameter);
  num("upstream_length", g.upstream_length), num("downstream_length", g.downstream_length);
  num("expansion_length", g.expansion_length), num("orifice_diameter", g.orifice_diameter);
  num("housing_length", g.housing_length), num("housing_chamfer", g.housing_chamfer), num("min_gap", g.min_gap);
  num("h_far", g.h_far), num("h_leaflet", g.h_leaflet), num("h_gap", g.h_gap), num("h_housing", g.h_housing);
  num("refine_distance", g.refine_distance);
  o << "# from [body]: leaflet_chord = " << fmt(g.leaflet_chord) << ", leaflet_thickness = " << fmt(g.leaflet_thickness)
    << ", pivot_offset = " << fmt(g.pivot_offset) << ", pivot_y = " << fmt(g.pivot_y)
    << ", initial phi = " << fmt(g.phi_upper) << " / " << fmt(g.phi_lower) << " rad\n";
}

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
