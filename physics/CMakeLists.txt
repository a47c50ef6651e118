# physics: the residual models (Navier–Stokes now; ALE, bodies, beams, contact later).
add_library(valvefsi_physics
  taylor_hood_space.cpp
  navier_stokes.cpp
  field_errors.cpp
  flow_functionals.cpp
  solution_transfer.cpp
  body_time_integrator.cpp
)
target_include_directories(valvefsi_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_physics PUBLIC valvefsi_fem valvefsi_mesh PRIVATE valvefsi_warnings)
