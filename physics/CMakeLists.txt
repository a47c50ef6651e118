# physics: the residual models (ALE Navier–Stokes, hinged rigid bodies; beams and contact
# later), joints from URDF, flow functionals.
add_library(valvefsi_physics
  taylor_hood_space.cpp taylor_hood_space_3d.cpp
  navier_stokes.cpp navier_stokes_3d.cpp flow_functionals_3d.cpp boundary_facets_3d.cpp boundary_pressure_3d.cpp backflow_stabilisation_3d.cpp
  field_errors.cpp
  flow_functionals.cpp
  solution_transfer.cpp
  divergence_free_projection.cpp
  body_time_integrator.cpp
  hinged_flow.cpp
  hinged_discretisation.cpp
  rigid_joint.cpp
  urdf_numbers.cpp
  gap_coupling_model.cpp
  backflow_stabilisation.cpp
  boundary_facets.cpp
  boundary_pressure.cpp
  beam_segment_leaflet.cpp
  flexible_leaflet_flow.cpp
  flexible_discretisation.cpp
  wall_shear_stress.cpp
  haemodynamic_indices.cpp
  contact_gap.cpp
  contact_surface.cpp
  contact_set.cpp
  contact_walls.cpp
  rigid_hinge_body.cpp
  rigid_body_set.cpp
  leaflet_seats.cpp
  valve_probes.cpp
  partitioned_coupling.cpp
  inflow_waveforms.cpp
)
target_include_directories(valvefsi_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_physics PUBLIC valvefsi_fem valvefsi_mesh PRIVATE valvefsi_warnings)
# tinyxml (a dependency of liburdfdom-dev) gives XML syntax errors with line and column.
target_link_libraries(valvefsi_physics PRIVATE urdfdom_iface tinyxml)
