# fem: quadrature, shape functions, sparse matrices, UMFPACK, Newton, time formulas.
# Knows nothing of physics.
add_library(valvefsi_fem
  quadrature.cpp tetrahedron_quadrature.cpp
  csc_matrix.cpp
  umfpack_lu.cpp
  newton.cpp
  lcp_ipopt.cpp
  slaved_rows.cpp
  threads.cpp
  cell_partition.cpp
  differenced_columns.cpp
  mpi_ranks.cpp
)
target_include_directories(valvefsi_fem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_fem PUBLIC Eigen3::Eigen Threads::Threads PRIVATE UMFPACK::UMFPACK valvefsi_warnings)
# Ipopt (lcp_ipopt.cpp), except in a program marked VALVEFSI_WITHOUT_IPOPT (valvefsi-mpi: its
# solve_lcp is fem/lcp_none.cpp, which says why).
target_link_libraries(valvefsi_fem PRIVATE $<$<NOT:$<BOOL:$<TARGET_PROPERTY:VALVEFSI_WITHOUT_IPOPT>>>:PkgConfig::IPOPT>)

# PETSc (Debian libpetsc-real-dev, with MUMPS and hypre), where the machine has it: the
# Jacobian solved by any KSP/PC (fem/petsc_solver). Without it the build is UMFPACK's alone.
pkg_check_modules(PETSC IMPORTED_TARGET petsc)
if(PETSC_FOUND)
  find_package(MPI COMPONENTS CXX)  # petsc.h includes mpi.h
  target_sources(valvefsi_fem PRIVATE petsc_solver.cpp)
  target_compile_definitions(valvefsi_fem PUBLIC VALVEFSI_HAVE_PETSC=1)
  target_link_libraries(valvefsi_fem PRIVATE PkgConfig::PETSC)
  if(MPI_CXX_FOUND)
    target_link_libraries(valvefsi_fem PRIVATE MPI::MPI_CXX)
  endif()
  message(STATUS "PETSc ${PETSC_VERSION}: the petsc linear solver is built")
  set(VALVEFSI_PETSC_FOUND TRUE PARENT_SCOPE)  # apps/: valvefsi-mpi
else()
  message(STATUS "PETSc not found: UMFPACK only")
endif()
