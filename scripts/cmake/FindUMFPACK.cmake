# FindUMFPACK: SuiteSparse 5.12 (Debian 12) ships no CMake config, so locate the header and
# the libraries UMFPACK links against (amd, cholmod, suitesparseconfig) by hand.
# Defines the imported target UMFPACK::UMFPACK.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse)
find_library(UMFPACK_LIBRARY umfpack)
find_library(AMD_LIBRARY amd)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(UMFPACK
  REQUIRED_VARS UMFPACK_LIBRARY UMFPACK_INCLUDE_DIR AMD_LIBRARY SUITESPARSECONFIG_LIBRARY
  REASON_FAILURE_MESSAGE "install the Debian package libsuitesparse-dev (scripts/install-deps.sh)")

if(UMFPACK_FOUND AND NOT TARGET UMFPACK::UMFPACK)
  add_library(UMFPACK::UMFPACK UNKNOWN IMPORTED)
  set_target_properties(UMFPACK::UMFPACK PROPERTIES
    IMPORTED_LOCATION "${UMFPACK_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${UMFPACK_INCLUDE_DIR}")
  set(_umf_deps ${AMD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
  if(CHOLMOD_LIBRARY)
    list(APPEND _umf_deps ${CHOLMOD_LIBRARY})
  endif()
  set_property(TARGET UMFPACK::UMFPACK PROPERTY INTERFACE_LINK_LIBRARIES "${_umf_deps}")
endif()
mark_as_advanced(UMFPACK_INCLUDE_DIR UMFPACK_LIBRARY AMD_LIBRARY CHOLMOD_LIBRARY SUITESPARSECONFIG_LIBRARY)
