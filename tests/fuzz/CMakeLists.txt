# libFuzzer harnesses for the four readers of outside input (issue 18): a case file with --set
# overrides, a URDF joint, a .msh mesh, a checkpoint. Their own build, with clang, compiling
# only the sources each reader needs:
#
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build build-fuzz
#
# scripts/fuzz.sh builds and runs them; its header says how.
cmake_minimum_required(VERSION 3.20)
project(ValveFSIFuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
get_filename_component(VALVEFSI_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
list(APPEND CMAKE_MODULE_PATH "${VALVEFSI_ROOT}/scripts/cmake")

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ValveFSI fuzzing: libFuzzer needs clang; install the Debian packages 'clang-14 "
                      "libclang-rt-14-dev' and configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

macro(valvefsi_require found package)
  if(NOT ${found})
    message(FATAL_ERROR "ValveFSI fuzzing: missing dependency; install the Debian package '${package}' "
                        "(or run scripts/install-deps.sh)")
  endif()
endmacro()
find_package(Eigen3 3.4 QUIET NO_MODULE)
valvefsi_require(Eigen3_FOUND libeigen3-dev)
find_package(urdfdom QUIET)
valvefsi_require(urdfdom_FOUND liburdfdom-dev)
find_package(GmshApi QUIET)
valvefsi_require(GmshApi_FOUND libgmsh-dev)
find_path(TOMLPP_INCLUDE_DIR toml++/toml.h)
valvefsi_require(TOMLPP_INCLUDE_DIR libtomlplusplus-dev)

# Every source compiled here carries libFuzzer's coverage and the sanitizers (-fsanitize=fuzzer
# itself, which brings libFuzzer's main, only on the harness executables). UBSan aborts (no
# recovery), so undefined behaviour is a finding and not a line in a log.
#
# FUZZ_COVERAGE=ON builds the same harnesses for a line-coverage report instead: clang's
# source-based coverage, no sanitizers; `fuzz_X -runs=0 DIR` then runs each file of DIR once and
# writes the profile (scripts/fuzz.sh coverage).
option(FUZZ_COVERAGE "instrument for llvm-cov line coverage instead of the sanitizers" OFF)
add_library(fuzz_flags INTERFACE)
if(FUZZ_COVERAGE)
  target_compile_options(fuzz_flags INTERFACE -fsanitize=fuzzer-no-link -fprofile-instr-generate -fcoverage-mapping -O1 -g)
  target_link_options(fuzz_flags INTERFACE -fprofile-instr-generate)
else()
  target_compile_options(fuzz_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                                              -O1 -gline-tables-only -fno-omit-frame-pointer)
  target_link_options(fuzz_flags INTERFACE -fsanitize=address,undefined)
endif()
target_compile_options(fuzz_flags INTERFACE -Wall -Wextra -Wno-unused-parameter)
target_include_directories(fuzz_flags INTERFACE ${VALVEFSI_ROOT})
target_compile_definitions(fuzz_flags INTERFACE VALVEFSI_SOURCE_DIR="${VALVEFSI_ROOT}")

# toml++ compiled here (not its shared library), so that its parser is instrumented too, with its
# assertions off as in Debian's build (toml_config.hpp). UBSan's check of __builtin_unreachable is
# off for it: toml++ 3.3.0 reaches one in is_non_ascii_horizontal_whitespace on e.g. a document
# "\xc3\xa4" (upstream's issues 190 and 295, fixed after 3.3.0; Debian's build returns a syntax
# error there: tests/fuzz/corpus/case/syntax_non_ascii.toml).
add_library(fuzz_toml STATIC toml_impl.cpp)
set_source_files_properties(toml_impl.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=unreachable)
target_include_directories(fuzz_toml PUBLIC ${TOMLPP_INCLUDE_DIR})
target_compile_definitions(fuzz_toml PUBLIC TOML_HEADER_ONLY=0)
target_compile_options(fuzz_toml PUBLIC -include ${CMAKE_CURRENT_SOURCE_DIR}/toml_config.hpp)
target_link_libraries(fuzz_toml PRIVATE fuzz_flags)

add_library(fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(fuzz_support PUBLIC fuzz_flags)

# 2. URDF joints: physics/rigid_joint.cpp on urdfdom and tinyxml (Debian's, not instrumented).
add_library(fuzz_urdf_reader STATIC ${VALVEFSI_ROOT}/physics/rigid_joint.cpp ${VALVEFSI_ROOT}/physics/urdf_numbers.cpp)
target_include_directories(fuzz_urdf_reader PUBLIC ${urdfdom_INCLUDE_DIRS})
target_link_libraries(fuzz_urdf_reader PUBLIC fuzz_flags Eigen3::Eigen ${urdfdom_LIBRARIES} tinyxml)

# 3. .msh files through Gmsh (Debian's libgmsh, not instrumented).
add_library(fuzz_msh_reader STATIC
  ${VALVEFSI_ROOT}/mesh/msh_reader.cpp ${VALVEFSI_ROOT}/mesh/msh_preflight.cpp ${VALVEFSI_ROOT}/mesh/gmsh_session.cpp
  ${VALVEFSI_ROOT}/mesh/mesh.cpp ${VALVEFSI_ROOT}/mesh/mesh_validation.cpp)
target_link_libraries(fuzz_msh_reader PUBLIC fuzz_flags Eigen3::Eigen PRIVATE Gmsh::Gmsh)

# 1. Case files: apps/case, the URDF reader for [body], and the generated geometries' checks
# (mesh/*_channel.cpp, channel_cylinder.cpp and conduit_with_bodies.cpp, which also hold the Gmsh
# meshers: linked, never called).
set(case_dir ${VALVEFSI_ROOT}/apps/case)
add_library(fuzz_case_reader STATIC
  ${case_dir}/key.cpp ${case_dir}/flow_keys.cpp ${case_dir}/mesh_keys.cpp ${case_dir}/boundary_keys.cpp
  ${case_dir}/body_keys.cpp ${case_dir}/coupling_keys.cpp ${case_dir}/case_reader.cpp
  ${case_dir}/boundary_sections.cpp ${case_dir}/valve_sections.cpp ${case_dir}/block_sections.cpp
  ${case_dir}/bileaflet_sections.cpp ${case_dir}/case_writer.cpp ${case_dir}/scaled_geometry.cpp
  ${case_dir}/geometry_sections.cpp ${case_dir}/cell_limit.cpp ${VALVEFSI_ROOT}/mesh/cell_estimate.cpp
  ${VALVEFSI_ROOT}/mesh/valve_channel.cpp ${VALVEFSI_ROOT}/mesh/bileaflet_channel.cpp
  ${VALVEFSI_ROOT}/mesh/channel_cylinder.cpp ${VALVEFSI_ROOT}/mesh/block_channel.cpp
  ${VALVEFSI_ROOT}/mesh/conduit_with_bodies.cpp
  ${VALVEFSI_ROOT}/mesh/gmsh_fields.cpp ${VALVEFSI_ROOT}/mesh/quality.cpp)
target_link_libraries(fuzz_case_reader PUBLIC fuzz_flags fuzz_toml fuzz_urdf_reader fuzz_msh_reader Eigen3::Eigen
                                       PRIVATE Gmsh::Gmsh)

# 4. Checkpoints: solver/checkpoint.cpp and the mesh section (mesh/mesh_snapshot.cpp).
add_library(fuzz_checkpoint_reader STATIC
  ${VALVEFSI_ROOT}/solver/checkpoint.cpp ${VALVEFSI_ROOT}/solver/mesh_section.cpp
  ${VALVEFSI_ROOT}/mesh/mesh_snapshot.cpp ${VALVEFSI_ROOT}/mesh/mesh.cpp)
target_link_libraries(fuzz_checkpoint_reader PUBLIC fuzz_flags Eigen3::Eigen)

foreach(harness case urdf msh checkpoint)
  add_executable(fuzz_${harness} fuzz_${harness}.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE fuzz_${harness}_reader fuzz_support)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
