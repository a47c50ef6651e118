#pragma once
// Internal to the case reader: the sections of a valve case — [mesh.valve_channel], [body]
// (a URDF joint) and [mesh_motion] — read and written (see cases/KEYS.md).

#include "apps/case/toml_scope.hpp"

#include <filesystem>

namespace valvefsi::physics {
struct RigidJoint;
}
#include <ostream>

namespace valvefsi::cases::detail {

// The channel keys of [mesh.valve_channel] (the leaflet comes from [body]).
void read_valve_channel(const Scope& s, ValveChannelParams& g);

// [body]: reads and checks the URDF joint, then fills the leaflet of c.mesh.valve_channel
// (length, thickness, hinge point, initial angle) and checks that it fits in the channel.
// Required with mesh.source = "valve_channel", rejected otherwise.
void read_body(const Scope& top, const std::filesystem::path& case_file, CaseConfig& c);

// [mesh.block_channel]: the channel keys (the block comes from [body]).
void read_block_channel(const Scope& s, BlockChannelParams& g);
void write_block_channel(std::ostream& o, const BlockChannelParams& g);
// The block of a block_channel case from its prismatic joint: size, gap and centre; checks
// that it fits (failing on `s`'s keys).
void fill_block_from_joint(const Scope& s, const physics::RigidJoint& j, const std::filesystem::path& urdf,
                           BlockChannelParams& g);

// [mesh_motion]: only with a [body].
void read_mesh_motion(const Scope& top, CaseConfig& c);

// [coupling]: only with a [body]; read after it (the explicit body integrator needs a
// partitioned mode).
void read_coupling(const Scope& top, CaseConfig& c);

// [beam]: only with a [body] on a valve_channel mesh, monolithic coupling and the time
// scheme's body integrator.
void read_beam(const Scope& top, CaseConfig& c);

// [contact]: only with a [beam] leaflet; read after it and after the mesh.
void read_contact(const Scope& top, CaseConfig& c);

void write_valve_channel(std::ostream& o, const ValveChannelParams& g);

// [mesh.bileaflet_channel]: the conduit and housing (the leaflets come from [body]).
void read_bileaflet_channel(const Scope& s, BileafletChannelParams& g);
void write_bileaflet_channel(std::ostream& o, const BileafletChannelParams& g);
// The leaflets' geometry and initial angles from the two joints (θ_lower = π − φ_lower).
void fill_bileaflet_from_joints(const Scope& s, const physics::RigidJoint& upper, const physics::RigidJoint& lower,
                                const std::filesystem::path& urdf, BileafletChannelParams& g);
void write_body_sections(std::ostream& o, const CaseConfig& c);

}  // namespace valvefsi::cases::detail
