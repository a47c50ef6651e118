#pragma once
// Internal to the case reader: the tables whose rules between keys need more than their
// declarations (case_keys.hpp), read by case_reader.cpp in dependency order. Each reads its
// table with read_table (key_table.hpp), then checks what no single key can.

#include "apps/case/toml_scope.hpp"

namespace valvefsi::physics {
struct RigidJoint;
}

namespace valvefsi::cases::detail {

// [boundary.NAME], at least one: the generated meshes' boundaries, each type's keys, the
// waveforms' timing and the closed phase (boundary_sections.cpp). Needs the mesh.
void read_boundaries(const Scope& top, CaseConfig& c);

// [body]: reads and checks the URDF joint, then fills the body's part of the mesh (the
// leaflet of mesh.valve_channel: length, thickness, hinge point, initial angle) and checks
// that it fits. Required with a mesh that has a moving body, rejected otherwise.
void read_body(const Scope& top, CaseConfig& c);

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

// [contact]: only with a [beam] leaflet or the bileaflet valve; read after them and the mesh.
void read_contact(const Scope& top, CaseConfig& c);

// The generated mesh's channel (not its body) checked by its generator, as given and with the
// sizes times mesh.size_scale (geometry_sections.cpp); `table` is the generator's table, or
// nullptr when the case gives none. Fails on the key, or on mesh.size_scale.
void check_generated_geometry(const Scope& mesh_scope, const Scope* table, const CaseConfig& c);

// mesh.max_cells against the generated mesh's estimated cell count (cell_limit.cpp), once the
// whole case is read (the valve's leaflet comes from [body]). Fails on the key that makes most
// of the cells, or on mesh.size_scale.
void check_cell_limit(const Scope& top, const CaseConfig& c);

// The leaflets' geometry and initial angles from the two joints (θ_lower = π − φ_lower).
void fill_bileaflet_from_joints(const Scope& s, const physics::RigidJoint& upper, const physics::RigidJoint& lower,
                                const std::filesystem::path& urdf, BileafletChannelParams& g);

}  // namespace valvefsi::cases::detail
