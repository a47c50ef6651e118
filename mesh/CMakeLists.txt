# mesh: geometry and meshing with Gmsh, .msh reading, quality checks.
add_library(valvefsi_mesh
  mesh.cpp tet_mesh.cpp tet_mesh_gmsh.cpp
  gmsh_session.cpp
  gmsh_fields.cpp
  msh_reader.cpp
  mesh_validation.cpp
  msh_preflight.cpp
  channel_cylinder.cpp
  valve_channel.cpp
  block_channel.cpp
  bileaflet_channel.cpp
  conduit_with_bodies.cpp
  quality.cpp
  cell_estimate.cpp
  point_locator.cpp
  triangle_intersection.cpp
  galerkin_transfer.cpp
  measure.cpp
  mesh_motion.cpp
  mesh_snapshot.cpp
)
target_include_directories(valvefsi_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_mesh PUBLIC Eigen3::Eigen valvefsi_fem PRIVATE Gmsh::Gmsh valvefsi_warnings)
