cmake_minimum_required(VERSION 3.20)
project(ValveFSI VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/scripts/cmake")

# Every dependency the solver will ever use is found here, so later work only links them.
# A missing one stops configuration with the Debian package to install.
macro(valvefsi_require found package)
  if(NOT ${found})
    message(FATAL_ERROR "ValveFSI: missing dependency; install the Debian package '${package}' "
                        "(or run scripts/install-deps.sh)")
  endif()
endmacro()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 QUIET NO_MODULE)
valvefsi_require(Eigen3_FOUND libeigen3-dev)
find_package(UMFPACK QUIET)
valvefsi_require(UMFPACK_FOUND libsuitesparse-dev)
find_package(PkgConfig QUIET)
valvefsi_require(PKG_CONFIG_FOUND pkg-config)
# Ipopt's pkg-config flags carry -DHAVE_CSTDDEF, without which its headers do not compile.
pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
valvefsi_require(IPOPT_FOUND coinor-libipopt-dev)
find_package(urdfdom QUIET)
valvefsi_require(urdfdom_FOUND liburdfdom-dev)
find_package(GmshApi QUIET)
valvefsi_require(GmshApi_FOUND libgmsh-dev)
find_package(tomlplusplus QUIET)
valvefsi_require(tomlplusplus_FOUND libtomlplusplus-dev)
find_package(CLI11 QUIET)
valvefsi_require(CLI11_FOUND libcli11-dev)
find_package(GTest QUIET)
valvefsi_require(GTest_FOUND libgtest-dev)

add_library(valvefsi_warnings INTERFACE)
target_compile_options(valvefsi_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)

add_library(urdfdom_iface INTERFACE)
target_include_directories(urdfdom_iface INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(urdfdom_iface INTERFACE ${urdfdom_LIBRARIES})

add_subdirectory(fem)
add_subdirectory(mesh)
add_subdirectory(physics)
add_subdirectory(solver)
add_subdirectory(apps)

enable_testing()
add_subdirectory(tests)
