# apps: the valvefsi program, which wires a case file to the physics.
add_subdirectory(case)
add_subdirectory(io)
include(${CMAKE_CURRENT_SOURCE_DIR}/valvefsi.cmake OPTIONAL)
