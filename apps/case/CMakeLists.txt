# Case files: TOML reading, validation, --set overrides and the resolved case, all from one
# declaration per key (*_keys.cpp).
add_library(valvefsi_case
  key.cpp
  flow_keys.cpp mesh_keys.cpp boundary_keys.cpp body_keys.cpp coupling_keys.cpp
  case_reader.cpp boundary_sections.cpp valve_sections.cpp block_sections.cpp bileaflet_sections.cpp
  case_writer.cpp)
target_include_directories(valvefsi_case PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_case PUBLIC tomlplusplus::tomlplusplus Eigen3::Eigen valvefsi_mesh valvefsi_physics PRIVATE valvefsi_warnings)
