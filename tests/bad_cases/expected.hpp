// The message each broken case file in this folder must give: read by tests/test_case.cpp
// (through the C++ API) and tests/test_valvefsi_cli.cpp (through the valvefsi program), so
// both check the same expectations. Each file is a valid shipped case (cylinder_2d1, tue_validation, gap_block,
// flexible_leaflet_ch11 or bileaflet_2d_straight) with one defect.
// Needs VALVEFSI_SOURCE_DIR (set by valvefsi_test).
#pragma once

namespace valvefsi::test {

struct BadCase {
  const char* file;    // in tests/bad_cases/
  const char* key;     // the key the message must name
  const char* reason;  // a fragment of the reason
};

inline constexpr BadCase kBadCases[] = {
    {"syntax_error.toml", "syntax_error.toml:25:19:", "TOML syntax error: Error while parsing"},
    {"unknown_key.toml", "key 'time.cfl'", "unknown key"},
    {"adaptive_steady.toml", "key 'time.adaptive'", "only for time stepping"},
    {"adaptive_dt_min_above_dt.toml", "key 'time.dt_min'", "must be <= time.dt (0.00245 s), got 0.01 s"},
    {"event_grading_without_events.toml", "key 'time.event_grading'", "only with time.locate_impacts or time.land_on_kinks"},
    {"unknown_table.toml", "key 'solver'", "unknown table [solver]"},
    {"misspelt_key.toml", "key 'fluid.viscosty'", "unknown key (did you mean 'viscosity'?)"},
    {"negative_viscosity.toml", "key 'fluid.viscosity'", "must be in [1e-07, 10], got -0.001"},
    {"huge_viscosity.toml", "key 'fluid.viscosity'", "must be in [1e-07, 10], got 1e+300"},
    {"huge_density.toml", "key 'fluid.density'", "must be in [0.1, 1e+05], got 1e+300"},
    {"huge_velocity.toml", "key 'boundary.inlet.peak_velocity'", "must be in [-100, 100], got 1e+300"},
    {"huge_atol.toml", "key 'newton.atol'", "must be in (0, 1e-06], got 1e+300"},
    {"unknown_stabilisation.toml", "key 'fluid.stabilisation'", "must be \"none\" or \"supg\", got \"streamline\""},
    {"zero_density.toml", "key 'fluid.density'", "must be in [0.1, 1e+05], got 0"},
    {"string_for_number.toml", "key 'boundary.inlet.peak_velocity'",
     "expected a number, got a string \"fast\""},
    {"units_in_string.toml", "key 'fluid.viscosity'",
     "expected a number in SI units (Pa s), got the string \"1e-3 Pa s\""},
    {"unknown_scheme.toml", "key 'time.scheme'",
     "unknown value \"crank_nicolson\"; allowed: \"steady\", \"backward_euler\", \"bdf2\""},
    {"missing_fluid.toml", "key 'fluid'", "required table [fluid] is missing"},
    {"fluid_not_table.toml", "key 'fluid'", "expected a table [fluid], got a string"},
    {"velocity_without_peak.toml", "key 'boundary.inlet.peak_velocity'", "required key is missing"},
    {"missing_mesh_file.toml", "key 'mesh.file'",
     "mesh file not found: " VALVEFSI_SOURCE_DIR "/tests/bad_cases/no_such_mesh.msh"},
    {"mesh_file_dev_null.toml", "key 'mesh.file'", "mesh file is not a regular file: /dev/null (a device or other special file)"},
    {"mesh_file_folder.toml", "key 'mesh.file'",
     "mesh file is not a regular file: " VALVEFSI_SOURCE_DIR "/tests/bad_cases (a folder)"},
    {"zero_dt.toml", "key 'time.dt'", "must be > 0, got 0"},
    {"end_before_dt.toml", "key 'time.end'", "must be >= time.dt (0.01), got 0.001"},
    {"h_cylinder_too_large.toml", "key 'mesh.channel_cylinder.h_cylinder'",
     "must be <= radius (0.05), got 0.06"},
    {"center_outside.toml", "key 'mesh.channel_cylinder.center'",
     "must lie inside the channel"},
    {"cylinder_leaves_channel.toml", "key 'mesh.channel_cylinder.radius'", "leaves the channel"},
    {"misspelt_boundary.toml", "key 'boundary.inlte'", "unknown boundary"},
    {"unknown_boundary_type.toml", "key 'boundary.walls.type'", "unknown value \"wall\""},
    {"missing_scheme.toml", "key 'time.scheme'", "required key is missing"},
    {"velocity_key_on_no_slip.toml", "key 'boundary.walls.peak_velocity'",
     "only allowed on a velocity boundary"},
    {"float_for_integer.toml", "key 'newton.max_iterations'",
     "expected an integer, got a floating-point number 2.5"},
    {"forces_unknown_boundary.toml", "key 'forces.boundary'", "(did you mean 'cylinder'?)"},
    {"mesh_order_3.toml", "key 'mesh.order'", "must be 1 or 2, got 3"},
    {"zero_direction.toml", "key 'boundary.inlet.direction'", "must be a nonzero vector"},
    {"cylinder_huge_size_scale.toml", "key 'mesh.size_scale'",
     "size_scale x channel_cylinder.h_cylinder must be <= radius (0.05), got 1.5e+297 (size_scale = 1e+300)"},
    {"cylinder_tiny_h_cylinder.toml", "key 'mesh.channel_cylinder.h_cylinder'",
     "asks for about 2.91e+06 cells (estimated from the element sizes; about 2.9e+06 from "
     "mesh.channel_cylinder.h_cylinder with refine_distance), more than mesh.max_cells = 300000 (about 50 KB of memory "
     "each in a run), got 1e-06"},
    // Generated geometry Gmsh would abort on, or cannot mesh.
    {"valve_huge_sinus_radius.toml", "key 'mesh.valve_channel.sinus_radius'", "must be in [1e-06, 100], got 1e+300"},
    {"valve_huge_transition_radius.toml", "key 'mesh.valve_channel.transition_radius'",
     "must be in [1e-06, 100], got 1e+300"},
    {"valve_transition_past_outlet.toml", "key 'mesh.valve_channel.transition_radius'",
     "must let the rounded transition end before the outlet: it meets the top wall sqrt(r1^2 + 2 r1 r2) - r1 = "
     "0.180998 m past the sinus (r1 = sinus_radius = 0.02 m), beyond outflow_length = 0.04 m"},
    {"valve_h_far_above_channel.toml", "key 'mesh.valve_channel.h_far'",
     "must be <= channel_height (0.02 m: one cell across the channel at least), got 0.05"},
    {"bileaflet_orifice_wider_than_inlet.toml", "key 'mesh.bileaflet_channel.orifice_diameter'",
     "must be below inlet_diameter (0.0219 m: the housing steps in), got 0.03"},
    // Valve cases (the valid tue_validation case with one defect).
    {"valve_leaflet_through_floor.toml", "key 'body.geometric_length'",
     "a leaflet of length 0.022 m at 0.384 rad (22 deg) leaves a gap of -0.000585 m to the walls"},
    {"valve_missing_urdf.toml", "key 'body.urdf'", "URDF file not found"},
    {"valve_urdf_nan_mass.toml", "key 'body.urdf'",
     VALVEFSI_SOURCE_DIR "/tests/urdf/nan_mass.urdf: link 'leaflet' (child of joint 'hinge'): mass = nan kg/m is not finite"},
    {"valve_urdf_two_parents.toml", "key 'body.urdf'",
     "/tests/urdf/two_parent_joints.urdf: link 'leaflet' is the child of two joints, 'hinge' and 'hinge2'"},
    {"valve_unknown_joint.toml", "key 'body.joint'", "no joint named 'hinje' (joints: hinge)"},
    {"valve_leaflet_boundary.toml", "key 'boundary.leaflet'", "is the body's surface"},
    {"valve_steady.toml", "key 'time.scheme'", "a case with a moving [body] needs"},
    {"valve_pulse_with_peak.toml", "key 'boundary.inlet.peak_velocity'", "not used with time_function = \"aortic_pulse\""},
    {"valve_pulse_with_mitral_key.toml", "key 'boundary.inlet.e_duration'",
     "only allowed with time_function = \"mitral_pulse\""},
    {"valve_leaflet_length_key.toml", "key 'mesh.valve_channel.leaflet_length'", "comes from the [body] URDF"},
    {"valve_coupling_unknown_mode.toml", "key 'coupling.mode'",
     "unknown value \"strong\"; allowed: \"monolithic\", \"explicit\", \"relaxed\", \"derivative\""},
    {"valve_coupling_omega_with_derivative.toml", "key 'coupling.omega'", "not used with mode = \"derivative\""},
    {"valve_explicit_monolithic.toml", "key 'body'", "needs a partitioned [coupling] mode"},
    {"block_revolute_joint.toml", "key 'body.joint'", "is revolute; a block_channel block slides on a prismatic joint"},
    {"block_off_centre.toml", "key 'body.urdf'", "the block must sit on the channel's centre line"},
    {"valve_beam_zero_segments.toml", "key 'beam.segments'", "must be in [1, 200], got 0"},
    {"valve_beam_partitioned.toml", "key 'coupling'", "a [beam] leaflet is solved monolithically only"},
    {"valve_contact_gap_below_mesh.toml", "key 'contact.min_gap'", "must be at least mesh.valve_channel.min_gap = 2e-04 m (a remesh needs that gap), got 1e-04"},
    {"valve_contact_restitution.toml", "key 'contact.restitution'", "must be in [0, 1] (0: inelastic impacts), got 1.5"},
    {"valve_contact_rigid.toml", "key 'contact.min_gap'", "[contact] is for [beam] leaflets"},
    {"pressure_aortic_pulse.toml", "key 'boundary.inlet.time_function'", "\"aortic_pulse\" is a velocity waveform"},
    {"pressure_with_peak_velocity.toml", "key 'boundary.inlet.peak_velocity'", "not used on a pressure boundary"},
    {"pressure_rigid_leaflet.toml", "key 'boundary.inlet.type'", "a pressure boundary is for [beam] leaflets and the bileaflet valve so far"},
    {"bileaflet_without_contact.toml", "key 'contact'", "required: the bileaflet valve closes on contact"},
    {"bileaflet_one_joint.toml", "key 'body.joints'", "the upper and the lower leaflet's joint names"},
    {"bileaflet_chord_key.toml", "key 'mesh.bileaflet_channel.leaflet_chord'", "comes from the [body] joints' URDF"},
    {"bileaflet_partitioned.toml", "key 'coupling.mode'", "the bileaflet valve is solved monolithically only"},
    {"mitral_a_wave_early.toml", "key 'boundary.inlet.a_start'", "the A wave must start after the E wave ends"},
    {"closed_phase_early.toml", "key 'boundary.inlet.closed_phase.start'", "where the velocity waveform has ended"},
    {"closed_phase_unknown_key.toml", "key 'boundary.inlet.closed_phase.back_presure'", "did you mean"},
    {"geometry_bodies_without_contact.toml", "key 'contact'", "required: bodies given as joints = [...] close on contact"},
    {"systolic_pulse_without_period.toml", "key 'boundary.inlet.period'", "required key is missing with time_function = \"systolic_pulse\""},
};

}  // namespace valvefsi::test
