# Case files: TOML reading, validation, --set overrides.
add_library(valvefsi_case case_reader.cpp valve_sections.cpp block_sections.cpp bileaflet_sections.cpp)
target_include_directories(valvefsi_case PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_case PUBLIC tomlplusplus::tomlplusplus Eigen3::Eigen valvefsi_mesh valvefsi_physics PRIVATE valvefsi_warnings)
