# solver: the one time stepper of every run (time state, step control, remeshing,
# checkpoints, observers) and the problems it steps: a flow, rigid bodies, a flexible leaflet.
add_library(valvefsi_solver
  checkpoint.cpp
  interruption.cpp
  mesh_section.cpp
  step_checks.cpp
  transient_problem.cpp
  time_stepper.cpp
  periodic_state.cpp
  flow_problem.cpp
  flow_problem_3d.cpp
  rigid_bodies_problem.cpp
  rigid_bodies_output.cpp
  partitioned_step.cpp
  flexible_leaflet_problem.cpp
  flexible_leaflet_output.cpp
)
target_include_directories(valvefsi_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_solver PUBLIC valvefsi_physics PRIVATE valvefsi_warnings)
