include(GoogleTest)
# valvefsi_test(NAME SOURCES... LIBS ...): one gtest executable registered with ctest.
function(valvefsi_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main valvefsi_warnings)
  target_compile_definitions(${name} PRIVATE
    VALVEFSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VALVEFSI_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

# One fragment per area, so each can grow without touching the others.
include(${CMAKE_CURRENT_SOURCE_DIR}/fem.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/mesh.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/case.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/io.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/physics.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/app.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/valve_mesh.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/bileaflet_mesh.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/mesh_motion.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/urdf.cmake OPTIONAL)
