# Case files: TOML reading, validation, --set overrides, the resolved case, and cases/KEYS.md,
# all from one declaration per key (*_keys.cpp).
add_library(valvefsi_case
  key.cpp
  flow_keys.cpp mesh_keys.cpp boundary_keys.cpp body_keys.cpp coupling_keys.cpp
  case_reader.cpp boundary_sections.cpp valve_sections.cpp block_sections.cpp bileaflet_sections.cpp
  case_writer.cpp keys_doc.cpp keys_schema.cpp scaled_geometry.cpp geometry_sections.cpp cell_limit.cpp)
target_include_directories(valvefsi_case PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_case PUBLIC tomlplusplus::tomlplusplus Eigen3::Eigen valvefsi_mesh valvefsi_physics PRIVATE valvefsi_warnings)

# Prints cases/KEYS.md (build/apps/case/valvefsi_keys > cases/KEYS.md) or, with --schema, the
# JSON Schema cases/valvefsi-case.schema.json.
add_executable(valvefsi_keys keys_main.cpp)
target_link_libraries(valvefsi_keys PRIVATE valvefsi_case valvefsi_warnings)
